// Method 3 end to end over the protocols: the shipped procedure on examples/benches/emulated.yaml
// against triaxcal-benchsim agrees with the same procedure on the in-process simulated bench
// (same seed, same DUT) within its uncertainty, and the record set names the real devices.
#include <gtest/gtest.h>

#include <cmath>

#include "run_support.hpp"

namespace triaxcal::emulated {
namespace {

/// Every main sensitivity of `b` agrees with `a`'s within their uncertainty, frequency by
/// frequency, and the environment was read through the registers.
void expect_compatible(const nlohmann::json& a, const nlohmann::json& b) {
    ASSERT_FALSE(a["points"].empty());
    ASSERT_EQ(b["points"].size(), a["points"].size());
    const char* axes[] = {"x", "y", "z"};
    for (std::size_t p = 0; p < a["points"].size(); ++p) {
        const auto& pa = a["points"][p];
        const auto& pb = b["points"][p];
        ASSERT_DOUBLE_EQ(pa["frequency_hz"].get<double>(), pb["frequency_hz"].get<double>());
        ASSERT_TRUE(pa["uncertainty"].is_object()) << "in-process run has no uncertainty";
        ASSERT_TRUE(pb["uncertainty"].is_object()) << "emulated run has no uncertainty";
        for (int i = 0; i < 3; ++i) {
            const double x1 = pa["sensitivity"][i][i], x2 = pb["sensitivity"][i][i];
            const double u1 =
                pa["uncertainty"]["main"][axes[i]]["relative_standard"].get<double>() *
                std::abs(x1);
            const double u2 =
                pb["uncertainty"]["main"][axes[i]]["relative_standard"].get<double>() *
                std::abs(x2);
            // E_n with expanded uncertainties U = 2u (k = 2): compatible when |E_n| <= 1. The
            // two benches draw the same noise; they differ in the phase the acquisitions start
            // at (the emulator's clock skips the host's settle waits) and in the transport
            // (float32 set points, 0.01 degC environment registers).
            const double en = std::abs(x1 - x2) / (2 * std::hypot(u1, u2));
            EXPECT_LE(en, 1.0) << pa["frequency_hz"] << " Hz, S_" << axes[i] << axes[i] << ": "
                               << x1 << " vs " << x2;
        }
        // The environment over Modbus is the in-process room read at other instants: 23 degC
        // drifting 0.5 degC/h, noise 0.02 degC rms; agreeing within 0.2 degC (10 sigma plus a
        // few minutes of drift) says the readings went through the registers with their scale.
        ASSERT_TRUE(pb["environment"].is_object());
        EXPECT_NEAR(pb["environment"]["temperature_c"]["mean"].get<double>(),
                    pa["environment"]["temperature_c"]["mean"].get<double>(), 0.2);
    }
}

/// `triaxcal compare` of the two results: exit 0 (every |E_n| <= 1) over `comparisons` main
/// sensitivities (3 per shared frequency).
void expect_compare(const fs::path& a, const fs::path& b, std::size_t comparisons) {
    const finished f = run_program({program("triaxcal"), "compare", (a / "results.json").string(),
                                    (b / "results.json").string(), "--format", "json"},
                                   60);
    ASSERT_EQ(f.code, 0) << f.out << f.err;
    const auto j = nlohmann::json::parse(f.out);
    EXPECT_TRUE(j["compatible"].get<bool>());
    EXPECT_EQ(j["comparisons"].size(), comparisons);
}

TEST(EmulatedBench, MethodThreeAgreesWithTheInProcessSimulator) {
    const fs::path dir = fresh_dir("compare");
    const finished in_process = run_program(
        {program("triaxcal"), "run", source("procedures/method3-matrix.yaml"), "--dut",
         source(own_clock_dut), "--out", (dir / "sim").string(), "--seed", "1", "--yes", "--quiet"},
        120);
    ASSERT_EQ(in_process.code, 0) << in_process.err;
    const auto reference = results(dir / "sim");

    // The Modbus shaker controller.
    const emulated_run emu = run_method3({"--seed", "1"});
    ASSERT_EQ(emu.host.code, 0) << emu.host.out << emu.host.err << emu.emulator_err;
    // The whole run over Modbus, SCPI and the pty in seconds (the emulator's event-driven
    // clock): 530 s of bench time must not take even a tenth of that in wall time.
    EXPECT_LT(emu.host.seconds, 53.0);
    expect_compatible(reference, results(emu.out));
    expect_compare(dir / "sim", emu.out, 15);
    const std::string recordset = read_text(emu.out / "recordset.yaml");
    for (const char* device : {"benchsim SC-100", "benchsim RS-360", "benchsim TH-20", "DIG-4",
                               "LDV-0001", "framed with CRC-16"})
        EXPECT_NE(recordset.find(device), std::string::npos) << device;

    // The function generator driving the amplifier, the other exciter of the emulator.
    const emulated_run gen = run_method3({"--seed", "1"}, 120, "emulated-generator.yaml");
    ASSERT_EQ(gen.host.code, 0) << gen.host.out << gen.host.err << gen.emulator_err;
    expect_compatible(reference, results(gen.out));
    expect_compare(dir / "sim", gen.out, 15);
    EXPECT_NE(read_text(gen.out / "recordset.yaml").find("33500-style generator"),
              std::string::npos);
}

TEST(EmulatedBench, AnalogDutThroughTheDigitizerAgreesWithTheInProcessSimulator) {
    // A piezoelectric DUT (analog, mV) read by scpi-digitizer in the dut role from channels 2-4
    // of the acquisition its daq role armed: Method 2 (tilted clamp, one position) both ways.
    const fs::path dir = fresh_dir("analog");
    const std::string dut = "examples/duts/piezo-sim.yaml";
    const finished in_process = run_program(
        {program("triaxcal"), "run", source("procedures/method2-clamp.yaml"), "--dut", source(dut),
         "--out", (dir / "sim").string(), "--seed", "1", "--yes", "--quiet"},
        120);
    ASSERT_EQ(in_process.code, 0) << in_process.err;
    const emulated_run emu = run_procedure({"--seed", "1"}, source("procedures/method2-clamp.yaml"),
                                           "emulated-analog.yaml", dut);
    ASSERT_EQ(emu.host.code, 0) << emu.host.out << emu.host.err << emu.emulator_err;
    expect_compatible(results(dir / "sim"), results(emu.out));
    expect_compare(dir / "sim", emu.out, 12);  // 4 frequencies
    EXPECT_NE(read_text(emu.out / "recordset.yaml").find("channels 2,3,4"), std::string::npos);
}

}  // namespace
}  // namespace triaxcal::emulated
