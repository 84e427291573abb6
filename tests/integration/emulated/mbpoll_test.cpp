// An independent Modbus master against the emulator: mbpoll (Debian package mbpoll) reads and
// writes triaxcal-benchsim's registers, and the values must be those docs/benchsim.md
// documents — so the emulator is not only tested against triaxcal's own Modbus driver.
#include <gtest/gtest.h>

#include <map>
#include <regex>

#include "processes.hpp"

namespace triaxcal::emulated {
namespace {

std::string mbpoll_program() {
    for (const char* p : {"/usr/bin/mbpoll", "/usr/local/bin/mbpoll"})
        if (fs::exists(p)) return p;
    return "";
}

class MbpollPeer : public ::testing::Test {
protected:
    void SetUp() override {
        // Not skipped: tools/setup.sh installs mbpoll, and a peer test that silently does not
        // run proves nothing.
        ASSERT_FALSE(mbpoll_program().empty()) << "mbpoll is not installed (tools/setup.sh)";
    }

    /// mbpoll once (-1) in PDU addressing (-0) against unit 1; `type` as mbpoll's -t.
    finished run(const std::string& type, int address, int count,
                 const std::vector<std::string>& values = {}) {
        std::vector<std::string> argv{mbpoll_program(),
                                      "-m",
                                      "tcp",
                                      "-a",
                                      "1",
                                      "-p",
                                      std::to_string(bench.modbus_port()),
                                      "-0",
                                      "-1",
                                      "-t",
                                      type,
                                      "-r",
                                      std::to_string(address)};
        if (type.find(":int") != std::string::npos || type.find(":float") != std::string::npos)
            argv.push_back("-B");  // 32-bit values high word first, as the map says
        if (values.empty()) {
            argv.insert(argv.end(), {"-c", std::to_string(count)});
        }
        argv.push_back("127.0.0.1");
        argv.insert(argv.end(), values.begin(), values.end());
        return run_program(argv, 20);
    }

    /// Reads `count` values from `address`: address → the value as mbpoll prints it.
    std::map<int, double> read(const std::string& type, int address, int count) {
        const finished f = run(type, address, count);
        EXPECT_EQ(f.code, 0) << f.out << f.err;
        std::map<int, double> values;
        const std::regex line(R"(\[([0-9]+)\]:\s+(-?[0-9.eE+-]+))");
        for (std::sregex_iterator it(f.out.begin(), f.out.end(), line), end; it != end; ++it)
            values[std::stoi((*it)[1])] = std::stod((*it)[2]);
        EXPECT_EQ(values.size(), static_cast<std::size_t>(count)) << f.out;
        return values;
    }
    double read_one(const std::string& type, int address) {
        return read(type, address, 1)[address];
    }

    void write(const std::string& type, int address, const std::string& value) {
        const finished f = run(type, address, 1, {value});
        ASSERT_EQ(f.code, 0) << f.out << f.err;
        ASSERT_NE(f.out.find("Written 1 references"), std::string::npos) << f.out;
    }

    emulator bench{{}};
};

TEST_F(MbpollPeer, ReadsTheDocumentedIdentityAndState) {
    // Shaker controller: status, interlock, fault code all 0 at power-up (at rest, closed, none).
    const auto state = read("3", 0, 3);
    EXPECT_EQ(state.at(0), 0);
    EXPECT_EQ(state.at(1), 0);
    EXPECT_EQ(state.at(2), 0);
    // Model "benchsim SC-100" in input registers 8..15, two characters each, high byte first.
    const auto model = read("3", 8, 8);
    std::string text;
    for (const auto& [address, word] : model) {
        text += static_cast<char>(static_cast<int>(word) >> 8);
        text += static_cast<char>(static_cast<int>(word) & 0xFF);
    }
    EXPECT_EQ(text.substr(0, 15), "benchsim SC-100");
    EXPECT_EQ(read_one("3:int", 16), 100231);  // serial, u32
    EXPECT_EQ(read_one("3", 18), 103);         // firmware 1.03 (scale 100)
    // Transmitter: 23 degC in 0.01 degC, noise 0.02 degC rms, so 2300 +- 10 (5 sigma); 45 %RH
    // in 0.01 %, noise 0.3 %, so 4500 +- 150.
    const auto env = read("3", 100, 2);
    EXPECT_NEAR(env.at(100), 2300, 10);
    EXPECT_NEAR(env.at(101), 4500, 150);
    // Stage: the clamp's theta, 35 deg as f32 at input register 203.
    EXPECT_DOUBLE_EQ(read_one("3:float", 203), 35.0);
}

TEST_F(MbpollPeer, WritesASetPointAndTheControllerRunsIt) {
    write("4:int", 2, "2000");   // frequency 2 Hz in mHz
    write("4:float", 4, "1.5");  // amplitude 1.5 m/s^2
    write("4", 6, "20");         // ramp 2.0 s
    EXPECT_EQ(read_one("4:int", 2), 2000);
    EXPECT_DOUBLE_EQ(read_one("4:float", 4), 1.5);  // 1.5 is exact in binary32
    write("4", 0, "1");                             // enable
    // Reading the status waits out the ramp (the emulator's clock): at level, one start.
    EXPECT_EQ(read_one("3", 0), 2);
    EXPECT_EQ(read_one("3", 3), 1);
    write("4", 0, "0");
    EXPECT_EQ(read_one("3", 0), 0);  // ramped down to rest
}

TEST_F(MbpollPeer, TurnsTheStage) {
    write("4:float", 200, "135");
    write("4", 202, "1");
    EXPECT_EQ(read_one("3", 200), 0);                   // in position once the move is waited out
    EXPECT_DOUBLE_EQ(read_one("3:float", 201), 135.0);  // actual alpha
}

TEST_F(MbpollPeer, AddressOutsideTheMapIsAnException) {
    const finished f = run("3", 300, 1);
    EXPECT_NE(f.code, 0);
    EXPECT_NE((f.out + f.err).find("Illegal data address"), std::string::npos) << f.out << f.err;
}

}  // namespace
}  // namespace triaxcal::emulated
