#include "triaxcal/drivers/uri.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using triaxcal::drivers::connection_uri;
using triaxcal::drivers::uri_error;

/// Parses `text` expecting a uri_error; returns it so the test can check the part and message.
uri_error parse_error(const std::string& text) {
    try {
        connection_uri::parse(text);
    } catch (const uri_error& e) {
        return e;
    }
    ADD_FAILURE() << "no uri_error for " << text;
    return uri_error(text, "none", "none");
}

TEST(ConnectionUri, ModbusTcpWithPortAndUnit) {
    const auto u = connection_uri::parse("modbus+tcp://bench-ctl.lab:1502?unit=1");
    EXPECT_EQ(u.scheme(), "modbus+tcp");
    EXPECT_EQ(u.host(), "bench-ctl.lab");
    ASSERT_TRUE(u.port().has_value());
    EXPECT_EQ(*u.port(), 1502);
    EXPECT_EQ(u.path(), "");
    ASSERT_EQ(u.query().size(), 1u);
    EXPECT_EQ(u.integer_or("unit", 9, 0, 255), 1);
}

TEST(ConnectionUri, DevicePathWithOrderedQuery) {
    const auto u = connection_uri::parse("MODBUS+RTU:///dev/ttyUSB0?baud=19200&parity=n&unit=3");
    EXPECT_EQ(u.scheme(), "modbus+rtu");  // schemes compare lower-cased
    EXPECT_EQ(u.host(), "");
    EXPECT_FALSE(u.port().has_value());
    EXPECT_EQ(u.path(), "/dev/ttyUSB0");
    ASSERT_EQ(u.query().size(), 3u);
    EXPECT_EQ(u.query()[0].first, "baud");
    EXPECT_EQ(u.query()[2].second, "3");
    EXPECT_EQ(u.choice_or("parity", "N", {"N", "E", "O"}), "N");  // spelled as in the choices
    EXPECT_NO_THROW(u.forbid_authority());
    EXPECT_NO_THROW(u.require_path());
}

TEST(ConnectionUri, PercentEscapesAndIpv6) {
    const auto u = connection_uri::parse("serial:///dev/serial/by-id/usb%20mems?columns=t%2Cax");
    EXPECT_EQ(u.path(), "/dev/serial/by-id/usb mems");
    EXPECT_EQ(u.text_or("columns", ""), "t,ax");
    const auto v6 = connection_uri::parse("scpi+tcp://[::1]:5025");
    EXPECT_EQ(v6.host(), "::1");
    EXPECT_EQ(v6.port_or(1), 5025);
}

TEST(ConnectionUri, DefaultsWhenAbsent) {
    const auto u = connection_uri::parse("scpi+tcp://10.0.0.7");
    EXPECT_EQ(u.port_or(5025), 5025);
    EXPECT_EQ(u.integer_or("timeout_ms", 2000, 1, 60000), 2000);
    EXPECT_DOUBLE_EQ(u.number_or("scale", 0.5, 0, 1), 0.5);  // returned unchanged: exact
    EXPECT_EQ(u.choice_or("format", "csv", {"csv", "framed"}), "csv");
    EXPECT_FALSE(u.value("unit").has_value());
}

TEST(ConnectionUri, NumbersAreParsedExactly) {
    const auto u = connection_uri::parse("x://h?gain=2.5e-3&n=-7");
    EXPECT_DOUBLE_EQ(u.number_or("gain", 0, -1, 1), 2.5e-3);
    EXPECT_EQ(u.integer_or("n", 0, -10, 10), -7);
}

TEST(ConnectionUri, SyntaxErrorsNameThePart) {
    EXPECT_EQ(parse_error("modbus+tcp:/host").part(), "scheme");
    EXPECT_EQ(parse_error("1modbus://host").part(), "scheme");
    EXPECT_EQ(parse_error("scpi+tcp://host:50x2").part(), "port");
    EXPECT_EQ(parse_error("scpi+tcp://host:0").part(), "port");
    EXPECT_EQ(parse_error("scpi+tcp://host:65536").part(), "port");
    EXPECT_EQ(parse_error("scpi+tcp://host:").part(), "port");
    EXPECT_EQ(parse_error("scpi+tcp://:5025").part(), "host");
    EXPECT_EQ(parse_error("scpi+tcp://user@host").part(), "host");
    EXPECT_EQ(parse_error("scpi+tcp://ho$t").part(), "host");
    EXPECT_EQ(parse_error("scpi+tcp://[::1").part(), "host");
    EXPECT_EQ(parse_error("serial:///dev/tty%G1").part(), "path");
    EXPECT_EQ(parse_error("scpi+tcp://host#frag").part(), "fragment");
    EXPECT_EQ(parse_error("scpi+tcp://host?timeout_ms").part(), "query");
    EXPECT_EQ(parse_error("scpi+tcp://host?a=1&&b=2").part(), "query");
    EXPECT_EQ(parse_error("scpi+tcp://host?a=1&").part(), "query");
    EXPECT_EQ(parse_error("scpi+tcp://host?=1").part(), "query");
    EXPECT_EQ(parse_error("scpi+tcp://host?").part(), "query");
    EXPECT_EQ(parse_error("scpi+tcp://host?a=1&a=2").part(), "query parameter 'a'");
    EXPECT_EQ(parse_error("scpi+tcp://ho st").part(), "syntax");
}

TEST(ConnectionUri, MessageQuotesUriPartAndValue) {
    const auto e = parse_error("modbus+tcp://bench:50x2");
    EXPECT_STREQ(e.what(),
                 "connection URI \"modbus+tcp://bench:50x2\": port: expected an integer in "
                 "[1, 65535], got \"50x2\"");
    EXPECT_EQ(e.uri(), "modbus+tcp://bench:50x2");
}

TEST(ConnectionUri, DriverChecksNameTheKey) {
    const auto u = connection_uri::parse("serial:///dev/ttyS0?baud=fast&format=xml&bod=9600");
    try {
        u.integer_or("baud", 115200, 50, 4000000);
        FAIL() << "baud=fast accepted";
    } catch (const uri_error& e) {
        EXPECT_EQ(e.part(), "query parameter 'baud'");
        EXPECT_NE(std::string(e.what()).find("got \"fast\""), std::string::npos) << e.what();
    }
    try {
        u.choice_or("format", "csv", {"csv", "framed"});
        FAIL() << "format=xml accepted";
    } catch (const uri_error& e) {
        EXPECT_NE(std::string(e.what()).find("expected one of csv, framed"), std::string::npos)
            << e.what();
    }
    try {
        u.allow_keys({"baud", "format"});
        FAIL() << "bod accepted";
    } catch (const uri_error& e) {
        EXPECT_EQ(e.part(), "query parameter 'bod'");
        EXPECT_NE(std::string(e.what()).find("accepted: baud, format"), std::string::npos)
            << e.what();
    }
}

TEST(ConnectionUri, StructuralChecks) {
    const auto tcp = connection_uri::parse("modbus+tcp://h:502/x");
    EXPECT_THROW(tcp.forbid_path(), uri_error);
    EXPECT_THROW(tcp.forbid_authority(), uri_error);
    EXPECT_THROW(tcp.require_scheme({"scpi+tcp"}), uri_error);
    EXPECT_NO_THROW(tcp.require_scheme({"modbus+rtu", "modbus+tcp"}));
    EXPECT_NO_THROW(connection_uri::parse("modbus+tcp://h/").forbid_path());
    EXPECT_THROW(connection_uri::parse("serial://").require_path(), uri_error);
    EXPECT_THROW(connection_uri::parse("scpi+tcp:///dev/x").require_host(), uri_error);
    EXPECT_THROW(connection_uri::parse("x://h?n=1.5").integer_or("n", 0, 0, 9), uri_error);
    EXPECT_THROW(connection_uri::parse("x://h?g=nan").number_or("g", 0, -1, 1), uri_error);
    EXPECT_THROW(connection_uri::parse("x://h?g=2").number_or("g", 0, -1, 1), uri_error);
}

}  // namespace
