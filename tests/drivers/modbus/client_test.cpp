// The Modbus client against an in-process libmodbus TCP server on a loopback port the system
// picks: data round trips, exception replies, timeouts, dropped connections, exhausted retries.
#include "triaxcal/modbus/client.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <string>

#include "triaxcal/modbus/server.hpp"
#include "triaxcal/modbus/words.hpp"

namespace {

using namespace triaxcal::modbus;
using namespace std::chrono_literals;
using steady = std::chrono::steady_clock;

constexpr register_map_size map_size{64, 64, 200, 200};

double elapsed_ms(steady::time_point since) {
    return std::chrono::duration<double, std::milli>(steady::now() - since).count();
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(ModbusClient, RegistersAndCoilsRoundTrip) {
    tcp_server server(map_size);
    server.set_input_register(10, 0xBEEF);
    server.set_discrete_input(3, true);
    client c(server.uri());
    c.write_register(5, 0x1234);
    const std::array<std::uint16_t, 3> block{1, 65535, 42};
    c.write_registers(100, block);
    EXPECT_EQ(server.holding_register(5), 0x1234);
    EXPECT_EQ(c.read_holding_registers(100, 3), (std::vector<std::uint16_t>{1, 65535, 42}));
    EXPECT_EQ(c.read_input_registers(10, 1), (std::vector<std::uint16_t>{0xBEEF}));
    c.write_coil(7, true);
    c.write_coils(8, {false, true, true});
    EXPECT_TRUE(server.coil(7));
    EXPECT_EQ(c.read_coils(7, 4), (std::vector<bool>{true, false, true, true}));
    EXPECT_EQ(c.read_discrete_inputs(2, 2), (std::vector<bool>{false, true}));
    EXPECT_EQ(c.statistics().requests, 8u);
    EXPECT_EQ(c.statistics().retries, 0u);
}

TEST(ModbusClient, ThirtyTwoBitValuesInBothWordOrders) {
    tcp_server server(map_size);
    client big(server.uri());
    client little(server.uri("word_order=little"));
    big.write_float(20, -9.80665f);
    // The wire layout is the IEEE-754 pattern 0xC11CE80A, high word first: exact.
    EXPECT_EQ(server.holding_register(20), 0xC11C);
    EXPECT_EQ(server.holding_register(21), 0xE80A);
    EXPECT_EQ(big.read_float(register_table::holding, 20), -9.80665f);
    little.write_int32(30, -123456789);
    EXPECT_EQ(
        uint32_from({server.holding_register(30), server.holding_register(31)}, word_order::little),
        static_cast<std::uint32_t>(-123456789));
    EXPECT_EQ(little.read_int32(register_table::holding, 30), -123456789);
    const auto regs = to_registers(std::uint32_t{3000000000u}, word_order::big);
    server.set_input_register(40, regs[0]);
    server.set_input_register(41, regs[1]);
    EXPECT_EQ(big.read_uint32(register_table::input, 40), 3000000000u);
    big.write_uint32(50, 77u);
    EXPECT_EQ(little.read_uint32(register_table::holding, 50), 77u << 16);  // words swapped
}

TEST(ModbusClient, ExceptionReplyIsTypedAndNotRetried) {
    tcp_server server(map_size);
    client c(server.uri("retries=3"));
    try {
        c.read_holding_registers(199, 2);  // 200 exists only up to 199: illegal data address
        FAIL() << "read past the map succeeded";
    } catch (const exception_error& e) {
        EXPECT_EQ(e.exception_code(), 2);
        EXPECT_EQ(e.attempts(), 1);
        EXPECT_EQ(e.instrument(), server.uri("retries=3"));
        EXPECT_EQ(e.failed_request().address, 199);
        EXPECT_EQ(std::string(e.what()),
                  server.uri("retries=3") +
                      ": unit 1, read holding registers (0x03) at address 199, count 2: "
                      "Modbus exception 0x02 (illegal data address)");
    }
    EXPECT_EQ(server.requests(), 1u);  // the device's answer is final: no retry was sent
}

TEST(ModbusClient, InjectedDeviceFailureNamesRegister) {
    tcp_server server(map_size);
    server.set_filter([](const server_request& r) {
        server_action a;
        if (r.function == 0x06 && r.address == 12) a.exception_code = 4;
        return a;
    });
    client c(server.uri());
    c.write_register(11, 1);
    try {
        c.write_register(12, 1);
        FAIL() << "no exception";
    } catch (const exception_error& e) {
        EXPECT_EQ(e.exception_code(), 4);
        EXPECT_TRUE(contains(e.what(),
                             "write single register (0x06) at address 12, count 1: "
                             "Modbus exception 0x04 (server device failure)"))
            << e.what();
    }
}

TEST(ModbusClient, BusyDeviceIsRetried) {
    tcp_server server(map_size);
    std::atomic<int> seen{0};
    server.set_filter([&](const server_request&) {
        server_action a;
        if (seen++ == 0) a.exception_code = 6;  // server device busy, once
        return a;
    });
    server.set_holding_register(0, 99);
    client c(server.uri("backoff_ms=1"));
    EXPECT_EQ(c.read_holding_registers(0, 1).at(0), 99);
    EXPECT_EQ(c.statistics().retries, 1u);
    EXPECT_EQ(c.statistics().reconnects, 0u);  // busy is an answer: the link is kept
}

TEST(ModbusClient, SilentServerTimesOut) {
    tcp_server server(map_size);
    server.set_filter([](const server_request&) { return server_action{0, 0ms, false, true}; });
    client c(server.uri("timeout_ms=100&retries=0"));
    const auto t0 = steady::now();
    try {
        c.read_input_registers(0, 1);
        FAIL() << "no timeout";
    } catch (const timeout_error& e) {
        EXPECT_EQ(e.system_error(), ETIMEDOUT);
        EXPECT_TRUE(contains(
            e.what(), "read input registers (0x04) at address 0, count 1: no reply within 100 ms"))
            << e.what();
    }
    // One attempt of 100 ms; the upper bound leaves room for a loaded 2-core machine.
    const double ms = elapsed_ms(t0);
    EXPECT_GE(ms, 95.0);
    EXPECT_LT(ms, 600.0);
}

TEST(ModbusClient, LateAnswerIsRetriedOnAFreshConnection) {
    tcp_server server(map_size);
    std::atomic<int> seen{0};
    server.set_filter([&](const server_request&) {
        server_action a;
        // Past the 100 ms timeout, then answered anyway. The server has one thread, so the retry
        // is answered once this delay is over: 150 ms leaves the retry 50 ms of its own 100.
        if (seen++ == 0) a.delay = 150ms;
        return a;
    });
    server.set_holding_register(3, 7);
    client c(server.uri("timeout_ms=100&backoff_ms=1"));
    EXPECT_EQ(c.read_holding_registers(3, 1).at(0), 7);
    EXPECT_EQ(c.statistics().retries, 1u);
    EXPECT_EQ(c.statistics().reconnects, 1u);
    // The retry went out on a second connection, so the stale answer could not be mistaken.
    EXPECT_EQ(server.connections(), 2u);
}

TEST(ModbusClient, DroppedConnectionIsReconnected) {
    tcp_server server(map_size);
    std::atomic<int> seen{0};
    server.set_filter([&](const server_request&) {
        server_action a;
        a.drop_connection = seen++ == 1;  // the second request loses the connection
        return a;
    });
    client c(server.uri("backoff_ms=1"));
    c.write_register(1, 10);
    c.write_register(2, 20);  // dropped, reconnected, resent
    EXPECT_EQ(server.holding_register(2), 20);
    EXPECT_EQ(c.statistics().reconnects, 1u);
    EXPECT_EQ(c.statistics().requests, 2u);
    EXPECT_EQ(server.connections(), 2u);
    EXPECT_EQ(server.requests(), 3u);
}

TEST(ModbusClient, RetriesExhaustedGiveTheTypedError) {
    tcp_server server(map_size);
    server.set_filter([](const server_request&) { return server_action{0, 0ms, true, false}; });
    client c(server.uri("retries=2&backoff_ms=20&backoff_max_ms=30"));
    std::vector<int> observed;
    c.set_retry_observer([&](const modbus_error& e, int attempt) {
        EXPECT_NE(dynamic_cast<const connection_error*>(&e), nullptr);
        observed.push_back(attempt);
    });
    const auto t0 = steady::now();
    try {
        c.read_coils(0, 8);
        FAIL() << "no error";
    } catch (const connection_error& e) {
        EXPECT_EQ(e.attempts(), 3);
        EXPECT_TRUE(
            contains(e.what(), "unit 1, read coils (0x01) at address 0, count 8: connection lost"))
            << e.what();
        EXPECT_TRUE(contains(e.what(), "(after 3 attempts)")) << e.what();
    }
    EXPECT_EQ(observed, (std::vector<int>{1, 2}));
    EXPECT_EQ(server.requests(), 3u);
    // Back-off 20 ms then 30 ms (doubled, capped): at least 50 ms before giving up.
    EXPECT_GE(elapsed_ms(t0), 48.0);
    EXPECT_EQ(c.statistics().retries, 2u);
}

TEST(ModbusClient, TimeoutsExhaustedWithinTheirBound) {
    tcp_server server(map_size);
    server.set_filter([](const server_request&) { return server_action{0, 0ms, false, true}; });
    client c(server.uri("timeout_ms=60&retries=2&backoff_ms=10"));
    const auto t0 = steady::now();
    try {
        c.write_float(0, 1.0f);
        FAIL() << "no timeout";
    } catch (const timeout_error& e) {
        EXPECT_EQ(e.attempts(), 3);
        EXPECT_EQ(e.failed_request().code, function::write_multiple_registers);
        EXPECT_EQ(e.failed_request().count, 2);
    }
    // Three 60 ms attempts and pauses of 10 + 20 ms: 210 ms at least; well under a second.
    const double ms = elapsed_ms(t0);
    EXPECT_GE(ms, 205.0);
    EXPECT_LT(ms, 1000.0);
}

TEST(ModbusClient, RefusedConnectionNamesTheEndpoint) {
    int port = 0;
    {
        tcp_server gone(map_size);
        port = gone.port();
    }  // closed: nothing listens there any more
    client c("modbus+tcp://127.0.0.1:" + std::to_string(port) + "?retries=1&backoff_ms=1");
    try {
        c.connect();
        FAIL() << "connected to a closed port";
    } catch (const connection_error& e) {
        EXPECT_EQ(e.system_error(), ECONNREFUSED);
        EXPECT_TRUE(contains(
            e.what(), "unit 1, connect: cannot connect to 127.0.0.1:" + std::to_string(port)))
            << e.what();
        EXPECT_EQ(e.attempts(), 2);
    }
    EXPECT_FALSE(c.connected());
}

TEST(ModbusClient, RtuDeviceThatDoesNotExist) {
    client c("modbus+rtu:///dev/triaxcal-no-such-tty?retries=0&unit=3");
    try {
        c.read_holding_registers(0, 1);
        FAIL() << "opened a missing device";
    } catch (const connection_error& e) {
        EXPECT_TRUE(contains(e.what(),
                             "unit 3, read holding registers (0x03) at address 0, count 1: "
                             "cannot connect to /dev/triaxcal-no-such-tty"))
            << e.what();
    }
}

TEST(ModbusClient, RequestsTheProtocolCannotCarryAreRefusedLocally) {
    tcp_server server(map_size);
    client c(server.uri());
    EXPECT_THROW(c.read_holding_registers(0, 126), modbus_error);  // at most 125 registers
    EXPECT_THROW(c.read_holding_registers(65535, 2), modbus_error);
    EXPECT_THROW(c.write_registers(0, std::vector<std::uint16_t>{}), modbus_error);
    EXPECT_THROW(c.read_coils(-1, 1), modbus_error);
    EXPECT_EQ(server.requests(), 0u);
}

TEST(ModbusClient, OptionsBuiltInCodeAreChecked) {
    options o = parse_options("modbus+tcp://127.0.0.1:1502");
    o.response_timeout = std::chrono::milliseconds(0);  // would let libmodbus keep its default
    EXPECT_THROW(client{o}, modbus_error);
    o = parse_options("modbus+tcp://127.0.0.1:1502");
    o.retries = -1;
    EXPECT_THROW(client{o}, modbus_error);
}

TEST(ModbusServer, ObserverReactsToWritesLikeAnEmulator) {
    tcp_server server(map_size);
    // Writing the "enable" coil 0 sets the "status" input register 0, as an exciter would.
    server.set_observer([](const server_request& r, register_access& map) {
        if (r.function == 0x05 && r.address == 0) map.set_input_register(0, map.coil(0) ? 1 : 0);
    });
    client c(server.uri());
    EXPECT_EQ(c.read_input_registers(0, 1).at(0), 0);
    c.write_coil(0, true);
    EXPECT_EQ(c.read_input_registers(0, 1).at(0), 1);
    EXPECT_THROW(server.holding_register(200), std::out_of_range);
}

TEST(ModbusServer, ThrowingFilterAnswersDeviceFailure) {
    tcp_server server(map_size);
    server.set_filter(
        [](const server_request&) -> server_action { throw std::runtime_error("emulator bug"); });
    client c(server.uri());
    try {
        c.read_holding_registers(0, 1);
        FAIL() << "no exception reply";
    } catch (const exception_error& e) {
        EXPECT_EQ(e.exception_code(), 4);  // and the server thread is still serving:
    }
    server.set_filter({});
    EXPECT_EQ(c.read_holding_registers(0, 1).at(0), 0);
}

}  // namespace
