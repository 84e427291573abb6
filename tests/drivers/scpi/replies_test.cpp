#include <gtest/gtest.h>

#include "triaxcal/drivers/uri.hpp"
#include "triaxcal/scpi/client.hpp"
#include "triaxcal/scpi/options.hpp"

namespace {

using namespace triaxcal::scpi;

TEST(ScpiReplies, IdentityHasFourTrimmedFields) {
    const auto id =
        parse_identity("Keysight Technologies, 33522B,MY52800123, 4.00-1.19-2.00-58-00\n");
    ASSERT_TRUE(id.has_value());
    EXPECT_EQ(id->manufacturer, "Keysight Technologies");
    EXPECT_EQ(id->model, "33522B");
    EXPECT_EQ(id->serial, "MY52800123");
    EXPECT_EQ(id->firmware, "4.00-1.19-2.00-58-00");
    EXPECT_TRUE(parse_identity("ACME,X1,,1.0").has_value());  // an empty serial is allowed
    EXPECT_FALSE(parse_identity("ACME,X1,123").has_value());
    EXPECT_FALSE(parse_identity("ACME,X1,123,1.0,extra").has_value());
    EXPECT_FALSE(parse_identity(",X1,123,1.0").has_value());
    EXPECT_FALSE(parse_identity("").has_value());
}

TEST(ScpiReplies, ErrorQueueEntries) {
    auto e = parse_error_entry("-222,\"Data out of range\"\r\n");
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->code, -222);
    EXPECT_EQ(e->message, "Data out of range");
    e = parse_error_entry("+0,\"No error\"");
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->code, 0);
    e = parse_error_entry("0");
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->code, 0);
    e = parse_error_entry("-113, \"Undefined header; \"\"FRQ\"\"\"");
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->message, "Undefined header; \"FRQ\"");
    e = parse_error_entry("201,Device specific");
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->code, 201);
    EXPECT_EQ(e->message, "Device specific");
    EXPECT_FALSE(parse_error_entry("No error").has_value());
    EXPECT_FALSE(parse_error_entry("-1a,\"x\"").has_value());
    EXPECT_FALSE(parse_error_entry("-100,\"unterminated").has_value());
    EXPECT_FALSE(parse_error_entry("-100,\"x\" tail").has_value());
}

TEST(ScpiReplies, DefiniteLengthBlockEncoding) {
    EXPECT_EQ(encode_block("ABC"), "#13ABC");
    EXPECT_EQ(encode_block(""), "#10");
    EXPECT_EQ(encode_block(std::string(1234, 'x')).substr(0, 6), "#41234");
    EXPECT_EQ(encode_block(std::string(1234, 'x')).size(), 6u + 1234u);
}

TEST(ScpiOptions, DefaultsKeysAndErrors) {
    const auto o = parse_options("scpi+tcp://gen.lab");
    EXPECT_EQ(o.host, "gen.lab");
    EXPECT_EQ(o.port, 5025);
    EXPECT_EQ(o.timeout.count(), 2000);
    EXPECT_EQ(o.terminator, "\n");
    const auto p = parse_options(
        "scpi+tcp://10.0.0.5:5024?timeout_ms=250&terminator=crlf&max_block_bytes=4096");
    EXPECT_EQ(p.port, 5024);
    EXPECT_EQ(p.timeout.count(), 250);
    EXPECT_EQ(p.terminator, "\r\n");
    EXPECT_EQ(p.max_block_bytes, 4096u);
    EXPECT_THROW(parse_options("scpi+tcp://gen?timeout=5"), triaxcal::drivers::uri_error);
    EXPECT_THROW(parse_options("scpi+tcp:///dev/x"), triaxcal::drivers::uri_error);
    EXPECT_THROW(parse_options("modbus+tcp://gen"), triaxcal::drivers::uri_error);
    EXPECT_THROW(parse_options("scpi+tcp://gen?max_block_bytes=1000000000"),
                 triaxcal::drivers::uri_error);
}

}  // namespace
