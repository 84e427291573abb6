#include <gtest/gtest.h>

#include <limits>

#include "triaxcal/drivers/uri.hpp"
#include "triaxcal/modbus/options.hpp"
#include "triaxcal/modbus/words.hpp"

namespace {

using namespace triaxcal::modbus;

TEST(ModbusWords, FloatLayoutInBothWordOrders) {
    // 1.5f is 0x3FC00000 in IEEE-754: exact bit patterns, so exact comparisons.
    EXPECT_EQ(to_registers(1.5f, word_order::big), (register_pair{0x3FC0, 0x0000}));
    EXPECT_EQ(to_registers(1.5f, word_order::little), (register_pair{0x0000, 0x3FC0}));
    // -9.80665f is 0xC11CE80A.
    EXPECT_EQ(to_registers(-9.80665f, word_order::big), (register_pair{0xC11C, 0xE80A}));
    EXPECT_EQ(float_from({0xC11C, 0xE80A}, word_order::big), -9.80665f);
    EXPECT_EQ(float_from({0xE80A, 0xC11C}, word_order::little), -9.80665f);
}

TEST(ModbusWords, IntegersRoundTrip) {
    EXPECT_EQ(to_registers(std::int32_t{-2}, word_order::big), (register_pair{0xFFFF, 0xFFFE}));
    EXPECT_EQ(to_registers(std::uint32_t{0x12345678}, word_order::little),
              (register_pair{0x5678, 0x1234}));
    for (const auto order : {word_order::big, word_order::little}) {
        for (const std::int32_t v :
             {0, 1, -1, 70000, -70000, std::numeric_limits<std::int32_t>::min(),
              std::numeric_limits<std::int32_t>::max()})
            EXPECT_EQ(int32_from(to_registers(v, order), order), v);
        EXPECT_EQ(uint32_from(to_registers(std::uint32_t{4000000000u}, order), order), 4000000000u);
    }
}

TEST(ModbusOptions, TcpDefaultsAndKeys) {
    const auto o = parse_options(
        "modbus+tcp://127.0.0.1?unit=7&timeout_ms=250&retries=4&backoff_ms=10"
        "&backoff_max_ms=80&word_order=little");
    const auto& tcp = std::get<tcp_endpoint>(o.endpoint);
    EXPECT_EQ(tcp.host, "127.0.0.1");
    EXPECT_EQ(tcp.port, 502);
    EXPECT_EQ(o.unit, 7);
    EXPECT_EQ(o.response_timeout.count(), 250);
    EXPECT_EQ(o.retries, 4);
    EXPECT_EQ(o.backoff.count(), 10);
    EXPECT_EQ(o.backoff_max.count(), 80);
    EXPECT_EQ(o.words, word_order::little);
    const auto d = parse_options("modbus+tcp://plc:1502");
    EXPECT_EQ(std::get<tcp_endpoint>(d.endpoint).port, 1502);
    EXPECT_EQ(d.unit, 1);
    EXPECT_EQ(d.response_timeout.count(), 1000);
    EXPECT_EQ(d.retries, 2);
    EXPECT_EQ(d.words, word_order::big);
}

TEST(ModbusOptions, RtuLine) {
    const auto o = parse_options("modbus+rtu:///dev/ttyUSB0?baud=9600&parity=e&stop_bits=2&unit=3");
    const auto& rtu = std::get<rtu_endpoint>(o.endpoint);
    EXPECT_EQ(rtu.device, "/dev/ttyUSB0");
    EXPECT_EQ(rtu.baud, 9600);
    EXPECT_EQ(rtu.parity, 'E');
    EXPECT_EQ(rtu.data_bits, 8);
    EXPECT_EQ(rtu.stop_bits, 2);
    EXPECT_EQ(o.unit, 3);
}

TEST(ModbusOptions, ErrorsNameThePart) {
    auto part_of = [](const char* uri) {
        try {
            parse_options(uri);
        } catch (const triaxcal::drivers::uri_error& e) {
            return e.part();
        }
        return std::string("accepted");
    };
    EXPECT_EQ(part_of("scpi+tcp://h"), "scheme");
    EXPECT_EQ(part_of("modbus+tcp:///dev/ttyS0"), "host");
    EXPECT_EQ(part_of("modbus+tcp://h/x"), "path");
    EXPECT_EQ(part_of("modbus+tcp://h?baud=9600"), "query parameter 'baud'");  // RTU-only key
    EXPECT_EQ(part_of("modbus+tcp://h?unit=250"), "query parameter 'unit'");
    EXPECT_EQ(part_of("modbus+rtu://h/dev/ttyS0"), "host");
    EXPECT_EQ(part_of("modbus+rtu:///dev/ttyS0?unit=0"), "query parameter 'unit'");  // broadcast
    EXPECT_EQ(part_of("modbus+rtu:///dev/ttyS0?parity=X"), "query parameter 'parity'");
    EXPECT_EQ(part_of("modbus+tcp://h?timeout_ms=0"), "query parameter 'timeout_ms'");
    EXPECT_EQ(part_of("modbus+tcp://h?backoff_ms=100&backoff_max_ms=50"),
              "query parameter 'backoff_max_ms'");
    EXPECT_EQ(part_of("modbus+tcp://h?word_order=middle"), "query parameter 'word_order'");
    EXPECT_EQ(part_of("modbus+tcp://h?unit=255"), "accepted");
}

}  // namespace
