// The SCPI client against an in-process Asio server playing a function generator.
#include "triaxcal/scpi/client.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <deque>
#include <mutex>
#include <sstream>
#include <string>

#include "triaxcal/scpi/server.hpp"

namespace {

using namespace triaxcal::scpi;
using namespace std::chrono_literals;
using steady = std::chrono::steady_clock;

double elapsed_ms(steady::time_point since) {
    return std::chrono::duration<double, std::milli>(steady::now() - since).count();
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

/// Every byte value once, and SCPI's own delimiters: a block must carry them untouched.
std::string waveform_bytes() {
    std::string bytes;
    for (int i = 0; i < 256; ++i) bytes += static_cast<char>(i);
    return bytes + "\n#9;\"\r\n";
}

/// A function generator: frequency setting, error queue, waveform block and fault queries.
class fake_generator {
public:
    server_response operator()(const std::string& line) {
        std::lock_guard lock(mutex_);
        if (line == "*IDN?") return reply("Triaxcal,Emulated 33522B,SN0042,1.2.3");
        if (line == "*OPC?") return reply("1");
        if (line == "*CLS") return {};
        if (line == "SYST:ERR?") {
            if (errors_.empty()) return reply("+0,\"No error\"");
            auto e = errors_.front();
            errors_.pop_front();
            return reply(e);
        }
        if (line.rfind("SOUR:FREQ ", 0) == 0) {
            const double f = std::stod(line.substr(10));
            if (f > 30e6) {
                errors_.push_back("-222,\"Data out of range\"");
            } else {
                frequency_ = f;
            }
            return {};
        }
        if (line == "SOUR:FREQ?") {
            std::ostringstream out;
            out.precision(15);
            out << std::scientific << '+' << frequency_;
            return reply(out.str());
        }
        if (line == "WAV:DATA?") return reply(encode_block(waveform_bytes()));
        if (line == "WAV:CRLF?") return reply(encode_block("xyz") + "\r");
        if (line == "WAV:HUGE?") return reply("#9999999999");
        if (line == "WAV:TEXT?") return reply("hello");
        if (line == "SLOW?") return {};  // a query the instrument never answers
        if (line == "LATE?") return {"late", 300ms, false};
        if (line == "DROP?") return {std::nullopt, 0ms, true};
        if (line == "BUSY:OPC?") return {"1", 300ms, false};
        errors_.push_back("-113,\"Undefined header\"");
        return {};
    }

private:
    static server_response reply(std::string text) { return {std::move(text), 0ms, false}; }
    std::mutex mutex_;
    double frequency_ = 1000.0;
    std::deque<std::string> errors_;
};

struct ScpiClient : ::testing::Test {
    fake_generator generator;
    server instrument{[this](const std::string& line) { return generator(line); }};
};

TEST_F(ScpiClient, IdentifyAndOperationComplete) {
    client c(instrument.uri());
    const identity id = c.identify();
    EXPECT_EQ(id.manufacturer, "Triaxcal");
    EXPECT_EQ(id.model, "Emulated 33522B");
    EXPECT_EQ(id.serial, "SN0042");
    EXPECT_EQ(id.firmware, "1.2.3");
    EXPECT_NO_THROW(c.wait_complete());
    EXPECT_TRUE(c.connected());
}

TEST_F(ScpiClient, CheckedCommandAndNumber) {
    client c(instrument.uri());
    c.send_checked("SOUR:FREQ 12.5");
    // 12.5 is exact in binary and printed with 15 digits: read back exactly.
    EXPECT_EQ(c.query_number("SOUR:FREQ?"), 12.5);
    EXPECT_EQ(instrument.lines(), 3u);  // the command, one SYST:ERR?, the query
}

TEST_F(ScpiClient, CheckedCommandThrowsTheInstrumentsErrorText) {
    client c(instrument.uri());
    try {
        c.send_checked("SOUR:FREQ 1e9");
        FAIL() << "out-of-range frequency accepted";
    } catch (const command_error& e) {
        ASSERT_EQ(e.errors().size(), 1u);
        EXPECT_EQ(e.errors()[0].code, -222);
        EXPECT_EQ(e.command(), "SOUR:FREQ 1e9");
        EXPECT_EQ(
            std::string(e.what()),
            instrument.uri() + ": \"SOUR:FREQ 1e9\": instrument error -222,\"Data out of range\"");
    }
    EXPECT_EQ(c.query_number("SOUR:FREQ?"), 1000.0);  // unchanged, and the link still in step
}

TEST_F(ScpiClient, EveryQueuedErrorIsReported) {
    client c(instrument.uri());
    c.write("FRQ 1");
    c.write("VOLTS 2");
    try {
        c.send_checked("SOUR:FREQ 5e7");
        FAIL() << "errors not reported";
    } catch (const command_error& e) {
        ASSERT_EQ(e.errors().size(), 3u);
        EXPECT_EQ(e.errors()[0].code, -113);
        EXPECT_EQ(e.errors()[2].code, -222);
    }
    EXPECT_TRUE(c.read_errors().empty());
}

TEST_F(ScpiClient, DefiniteLengthBlockIsBinaryExact) {
    client c(instrument.uri());
    const auto data = c.query_block("WAV:DATA?");
    const std::string expected = waveform_bytes();
    ASSERT_EQ(data.size(), expected.size());
    EXPECT_TRUE(std::equal(data.begin(), data.end(), expected.begin(), [](std::uint8_t a, char b) {
        return a == static_cast<std::uint8_t>(b);
    }));
    const auto crlf = c.query_block("WAV:CRLF?");
    EXPECT_EQ(std::string(crlf.begin(), crlf.end()), "xyz");
    EXPECT_EQ(c.identify().serial, "SN0042");  // each terminator consumed: still in step
}

TEST_F(ScpiClient, MalformedOrOversizedBlocksAreRefused) {
    client c(instrument.uri("max_block_bytes=1000000"));
    try {
        c.query_block("WAV:HUGE?");
        FAIL() << "block of 999999999 bytes accepted";
    } catch (const protocol_error& e) {
        EXPECT_TRUE(
            contains(e.what(), "block of 999999999 bytes exceeds max_block_bytes = 1000000"))
            << e.what();
    }
    try {
        c.query_block("WAV:TEXT?");
        FAIL() << "text accepted as a block";
    } catch (const protocol_error& e) {
        EXPECT_TRUE(contains(e.what(), "\"WAV:TEXT?\": expected a definite-length block"))
            << e.what();
    }
    EXPECT_EQ(c.identify().model, "Emulated 33522B");  // reconnected after each refusal
}

TEST_F(ScpiClient, SilentInstrumentTimesOutAndTheNextCallReconnects) {
    client c(instrument.uri("timeout_ms=150"));
    c.identify();
    const auto t0 = steady::now();
    try {
        c.query("SLOW?");
        FAIL() << "no timeout";
    } catch (const timeout_error& e) {
        EXPECT_EQ(std::string(e.what()), instrument.uri("timeout_ms=150") +
                                             ": \"SLOW?\": no complete reply within 150 ms");
    }
    // One 150 ms deadline; the upper bound leaves room for a loaded 2-core machine.
    const double ms = elapsed_ms(t0);
    EXPECT_GE(ms, 145.0);
    EXPECT_LT(ms, 700.0);
    EXPECT_FALSE(c.connected());
    EXPECT_EQ(c.identify().serial, "SN0042");
    EXPECT_EQ(instrument.connections(), 2u);
}

TEST_F(ScpiClient, LateReplyIsNeverTakenForTheNextOne) {
    client c(instrument.uri("timeout_ms=100"));
    EXPECT_THROW(c.query("LATE?"), timeout_error);
    // "late" arrives on the closed connection; the fresh one answers *IDN? itself.
    EXPECT_EQ(c.query("*IDN?"), "Triaxcal,Emulated 33522B,SN0042,1.2.3");
}

TEST_F(ScpiClient, PerCallDeadlineOverridesTheDefault) {
    client c(instrument.uri("timeout_ms=100"));
    EXPECT_NO_THROW(c.wait_complete());
    EXPECT_THROW(c.query("BUSY:OPC?"), timeout_error);  // answered after 300 ms > 100 ms
    EXPECT_EQ(c.query("BUSY:OPC?", 1000ms), "1");
}

TEST_F(ScpiClient, DroppedConnectionIsAConnectionError) {
    client c(instrument.uri());
    try {
        c.query("DROP?");
        FAIL() << "no error";
    } catch (const connection_error& e) {
        EXPECT_TRUE(contains(e.what(), "\"DROP?\": connection closed by the instrument"))
            << e.what();
    }
    EXPECT_EQ(c.identify().firmware, "1.2.3");
}

TEST(ScpiConnect, RefusedConnectionNamesTheEndpoint) {
    int port = 0;
    {
        server gone([](const std::string&) { return server_response{}; });
        port = gone.port();
    }
    client c("scpi+tcp://127.0.0.1:" + std::to_string(port) + "?timeout_ms=500");
    try {
        c.identify();
        FAIL() << "connected to a closed port";
    } catch (const connection_error& e) {
        EXPECT_EQ(e.command(), "connect");
        EXPECT_TRUE(contains(e.what(), "cannot connect to 127.0.0.1:" + std::to_string(port)))
            << e.what();
    }
}

}  // namespace
