// Faults injected by triaxcal-benchsim during a Method-3 run. A transient fault (one dropped
// connection, one late answer, one "busy") is retried and the run completes; a persistent fault,
// a trip mid-sweep or a refused request stops the run safely: excitation ramped down, the bench
// closed in reverse order, every record taken kept, exit code 4 and the instrument and the fault
// named. Corrupted serial frames are resynchronised and reported.
#include <gtest/gtest.h>

#include <regex>

#include "run_support.hpp"

namespace triaxcal::emulated {
namespace {

/// Roles in the reverse of the host's opening order (exciter, reference, daq, dut, positioner,
/// environment).
const std::vector<std::string> reverse_order{"environment", "positioner", "dut",
                                             "daq",         "reference",  "exciter"};

struct transient_case {
    const char* name;
    std::vector<std::string> args;
    const char* retried;  ///< what the host's warning about the retry says
};

class TransientFault : public ::testing::TestWithParam<transient_case> {};

TEST_P(TransientFault, IsRetriedAndTheRunCompletes) {
    const emulated_run r = run_method3(GetParam().args);
    EXPECT_EQ(r.host.code, 0) << r.host.out << r.host.err;
    EXPECT_NE(r.host.err.find("retrying"), std::string::npos) << r.host.err;
    EXPECT_NE(r.host.err.find(GetParam().retried), std::string::npos) << r.host.err;
    EXPECT_NE(r.emulator_err.find("1 faults injected"), std::string::npos) << r.emulator_err;
    EXPECT_EQ(records_on_disk(r.out), 20);  // 4 mountings x 5 frequencies
}

INSTANTIATE_TEST_SUITE_P(
    EmulatedBench, TransientFault,
    ::testing::Values(
        // Modbus request 30 falls in the first mounting's sweep; the client's timeout is 1 s.
        transient_case{"ModbusDrop", {"--fault", "modbus-drop@30"}, "connection lost"},
        transient_case{"ModbusLate",
                       {"--fault", "modbus-late@30", "--late-ms", "1500"},
                       "no reply within 1000 ms"},
        transient_case{"ModbusBusy",
                       {"--fault", "modbus-exception=6@30"},
                       "Modbus exception 0x06 (server device busy)"},
        // SCPI query 10 is an acquisition's SYST:ERR?; the digitizer's timeout is 2 s.
        transient_case{
            "ScpiDrop", {"--fault", "scpi-drop@10"}, "connection closed by the instrument"},
        transient_case{"ScpiLate",
                       {"--fault", "scpi-late@10", "--late-ms", "2500"},
                       "no complete reply within 2000 ms"}),
    [](const auto& info) { return std::string(info.param.name); });

/// The run stopped safely: exit 4, the excitation ramped down, the bench closed in reverse,
/// the records taken before the fault on disk.
void expect_safe_stop(const emulated_run& r, int records) {
    EXPECT_EQ(r.host.code, 4) << r.host.out << r.host.err;
    const std::string journal = read_text(r.out / "journal.log");
    EXPECT_NE(journal.find("safe state: ramp down"), std::string::npos) << journal;
    EXPECT_NE(journal.find("safe state: at rest"), std::string::npos) << journal;
    EXPECT_EQ(closed_roles(r.out), reverse_order) << journal;
    EXPECT_EQ(records_on_disk(r.out), records);
    EXPECT_NE(r.host.err.find(std::to_string(records) + " record(s) kept"), std::string::npos)
        << r.host.err;
}

TEST(EmulatedBench, PersistentDigitizerFaultStopsTheRunSafely) {
    // The digitizer asks 4 queries at open (*IDN? and a SYST:ERR? after each setting) and 4 per
    // acquisition (SYST:ERR? after ACQ:TIME and INIT, *OPC?, FETC:WAV?): query 40 is the last of
    // the ninth acquisition. From then on every query drops the connection, the digitizer's
    // three attempts fail, and eight acquisitions were taken.
    const emulated_run r = run_method3({"--fault", "scpi-drop:always@40"});
    expect_safe_stop(r, 8);
    EXPECT_NE(r.host.err.find("error: daq (scpi-digitizer, scpi+tcp://127.0.0.1:"),
              std::string::npos)
        << r.host.err;
    EXPECT_NE(r.host.err.find("connection closed by the instrument"), std::string::npos);
}

TEST(EmulatedBench, InterlockTripMidSweepStopsTheRunSafely) {
    // The third excitation (1 Hz, first mounting) trips the interlock once at level: two
    // acquisitions were taken.
    const emulated_run r = run_method3({"--trip", "interlock", "--trip-after-starts", "3"});
    expect_safe_stop(r, 2);
    EXPECT_NE(r.host.err.find("error: exciter (modbus-exciter, modbus+tcp://127.0.0.1:"),
              std::string::npos)
        << r.host.err;
    EXPECT_NE(r.host.err.find("start 1 Hz at 1 m/s^2: interlock open: fault 1 (interlock open"),
              std::string::npos)
        << r.host.err;
}

TEST(EmulatedBench, AmplifierFaultAtABenchTimeStopsTheRunSafely) {
    // At emulator time 60 s the 0.5 Hz acquisition of the first mounting is under way (emulator
    // clock: the stage turns 45 deg in 1.5 s, 0.2 Hz at level at 3.5 s and acquired to 53.5 s,
    // 0.5 Hz ramped down and up to 57.5 s and acquired to 77.5 s). The amplifier trips then,
    // the acquisition still completes, and the next start reports the latched fault.
    const emulated_run r = run_method3({"--trip", "overcurrent", "--trip-at-s", "60"});
    expect_safe_stop(r, 2);
    EXPECT_NE(r.host.err.find("fault 2 (amplifier fault, overcurrent)"), std::string::npos)
        << r.host.err;
}

TEST(EmulatedBench, ModbusExceptionIsTheDevicesAnswer) {
    // "Illegal data address" is not transient: no retry, the run stops at once.
    const emulated_run r = run_method3({"--fault", "modbus-exception=2@60"});
    EXPECT_EQ(r.host.code, 4);
    EXPECT_EQ(closed_roles(r.out), reverse_order);
    EXPECT_NE(r.host.err.find("Modbus exception 0x02 (illegal data address)"), std::string::npos)
        << r.host.err;
    EXPECT_EQ(r.host.err.find("retrying"), std::string::npos) << r.host.err;
}

/// The sum of "N of M frames dropped" over the host's warnings.
long dropped_frames(const std::string& log) {
    long sum = 0;
    const std::regex dropped(R"(([0-9]+) of [0-9]+ frames dropped)");
    for (std::sregex_iterator it(log.begin(), log.end(), dropped), end; it != end; ++it)
        sum += std::stol((*it)[1]);
    return sum;
}

TEST(EmulatedBench, CorruptedFramesAreResynchronisedAndReported) {
    // 0.1 % of the 138668 frames corrupted: about 140, each refused by its CRC and counted as
    // dropped, well under max_dropped_percent = 1 in every acquisition, so the run completes.
    const emulated_run r = run_method3({"--corrupt-frames", "0.001"});
    EXPECT_EQ(r.host.code, 0) << r.host.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.emulator_err, m, std::regex(R"(([0-9]+) corrupted)")));
    const long corrupted = std::stol(m[1]);
    EXPECT_GT(corrupted, 50);
    // Every corrupted frame and no other is reported dropped: the decoder resynchronised on
    // the next frame each time.
    EXPECT_EQ(dropped_frames(r.host.err), corrupted) << r.host.err;
}

TEST(EmulatedBench, TooManyCorruptedFramesFailTheAcquisition) {
    // 5 % corrupted is far above max_dropped_percent = 1: the first acquisition fails.
    const emulated_run r = run_method3({"--corrupt-frames", "0.05"});
    expect_safe_stop(r, 0);
    EXPECT_NE(r.host.err.find("error: dut (serial-mems, serial://"), std::string::npos)
        << r.host.err;
    EXPECT_NE(r.host.err.find("above max_dropped_percent"), std::string::npos);
}

}  // namespace
}  // namespace triaxcal::emulated
