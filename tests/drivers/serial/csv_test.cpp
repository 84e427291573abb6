// The CSV decoder on exact byte streams, and the serial URI options.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "triaxcal/drivers/uri.hpp"
#include "triaxcal/serial/decoders.hpp"
#include "triaxcal/serial/options.hpp"

namespace {

using namespace triaxcal::serial;

std::vector<stream_sample> feed_text(sample_decoder& d, const std::string& text) {
    std::vector<stream_sample> out;
    d.feed({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}, out);
    return out;
}

TEST(SerialCsv, DefaultLayoutExactValues) {
    csv_decoder d;
    const auto got = feed_text(d, "0.001,1.5,-2.25,9.80665\r\n+0.002, 1e-3 ,0,-9.80665\n");
    ASSERT_EQ(got.size(), 2u);
    // Decimal text parsed correctly rounded (from_chars): equal to the same literals.
    EXPECT_EQ(got[0].t, 0.001);
    EXPECT_EQ(got[0].xyz, (std::array<double, 3>{1.5, -2.25, 9.80665}));
    EXPECT_EQ(got[1].t, 0.002);
    EXPECT_EQ(got[1].xyz, (std::array<double, 3>{1e-3, 0, -9.80665}));
    EXPECT_EQ(d.statistics().malformed_lines, 0u);
    EXPECT_EQ(d.statistics().skipped_bytes, 0u);
}

TEST(SerialCsv, ConfiguredColumnsAndDelimiter) {
    csv_decoder d({{"index", "t", "az", "ay", "ax", "temp_c"}, ';'});
    const auto got = feed_text(d, "17;0.5;3;2;1;23.4\n");
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].t, 0.5);
    EXPECT_EQ(got[0].xyz, (std::array<double, 3>{1, 2, 3}));
}

TEST(SerialCsv, GarbageIsSkippedAndCounted) {
    csv_decoder d;
    const std::string text =
        "5,0.1,0.2\n"         // the tail of a line the port opened in the middle of: malformed
        "t,ax,ay,az\n"        // header: passed over, not malformed
        "# sensor v2.1\n"     // comment
        "\n"                  // blank
        "\x01\x02\xff\xfe\n"  // binary noise
        "1,2,3\n"             // a field short
        "1,2,x,4\n"           // not a number
        "1,2,inf,4\n"         // not finite
        "0.25,1,2,3\n";       // good
    const auto got = feed_text(d, text);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].t, 0.25);
    const auto st = d.statistics();
    EXPECT_EQ(st.malformed_lines, 5u);
    EXPECT_EQ(st.samples, 1u);
    EXPECT_EQ(st.skipped_bytes, text.size() - std::string("0.25,1,2,3\n").size());
}

TEST(SerialCsv, RunawayLineIsDroppedWhole) {
    csv_decoder d;
    const std::string text = std::string(5000, '7') + "\n1,2,3,4\n";
    const auto got = feed_text(d, text);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].xyz[2], 4.0);
    EXPECT_EQ(d.statistics().malformed_lines, 1u);
    EXPECT_EQ(d.statistics().skipped_bytes, 5001u);
}

TEST(SerialCsv, AnyChunkingAndRoundTripFormatting) {
    const stream_sample s{123.456789012345678, {-9.80665, 1.0 / 3.0, 6.02214076e23}};
    const std::string text = format_csv_line(s) + format_csv_line(s);
    csv_decoder d;
    std::vector<stream_sample> got;
    for (const char c : text) d.feed({reinterpret_cast<const std::uint8_t*>(&c), 1}, got);
    ASSERT_EQ(got.size(), 2u);
    // Shortest round-trip formatting: parsed back bit for bit.
    EXPECT_EQ(got[1].t, s.t);
    EXPECT_EQ(got[1].xyz, s.xyz);
    EXPECT_EQ(format_csv_line({1, {2, 3, 4}}, {{"t", "ax", "id", "ay", "az"}, ';'}), "1;2;0;3;4\n");
}

TEST(SerialCsv, LayoutMustNameEveryAxisOnce) {
    EXPECT_THROW(csv_decoder({{"t", "ax", "ay"}, ','}), std::invalid_argument);
    EXPECT_THROW(csv_decoder({{"t", "ax", "ax", "ay", "az"}, ','}), std::invalid_argument);
}

TEST(SerialOptions, DefaultsKeysAndErrors) {
    const auto o = parse_options("serial:///dev/ttyUSB0");
    EXPECT_EQ(o.device, "/dev/ttyUSB0");
    EXPECT_EQ(o.baud, 115200);
    EXPECT_EQ(o.format, stream_format::csv);
    EXPECT_EQ(o.csv.columns, (std::vector<std::string>{"t", "ax", "ay", "az"}));
    EXPECT_EQ(o.timeout.count(), 1000);
    const auto p = parse_options(
        "serial:///dev/"
        "ttyACM1?baud=921600&format=framed&parity=E&stop_bits=2&data_bits=7&flow=hardware"
        "&timeout_ms=250&columns=n,t,ax,ay,az&delimiter=semicolon");
    EXPECT_EQ(p.baud, 921600);
    EXPECT_EQ(p.format, stream_format::framed);
    EXPECT_EQ(p.parity, 'E');
    EXPECT_EQ(p.stop_bits, 2);
    EXPECT_EQ(p.data_bits, 7);
    EXPECT_EQ(p.flow, flow_control::hardware);
    EXPECT_EQ(p.timeout.count(), 250);
    EXPECT_EQ(p.csv.columns.size(), 5u);
    EXPECT_EQ(p.csv.delimiter, ';');
    auto part_of = [](const std::string& uri) {
        try {
            parse_options(uri);
        } catch (const triaxcal::drivers::uri_error& e) {
            return e.part();
        }
        return std::string("accepted");
    };
    EXPECT_EQ(part_of("serial://host/dev/ttyS0"), "host");
    EXPECT_EQ(part_of("serial://"), "path");
    EXPECT_EQ(part_of("serial:///dev/ttyS0?format=json"), "query parameter 'format'");
    EXPECT_EQ(part_of("serial:///dev/ttyS0?columns=t,ax,ay"), "query parameter 'columns'");
    EXPECT_EQ(part_of("serial:///dev/ttyS0?columns=t,ax,,ay,az"), "query parameter 'columns'");
    EXPECT_EQ(part_of("serial:///dev/ttyS0?baud=12"), "query parameter 'baud'");
    EXPECT_EQ(part_of("serial:///dev/ttyS0?speed=9600"), "query parameter 'speed'");
}

}  // namespace
