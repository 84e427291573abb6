#include "triaxcal/modbus/options.hpp"

#include "triaxcal/drivers/uri.hpp"

namespace triaxcal::modbus {

options parse_options(std::string_view text) {
    const auto u = drivers::connection_uri::parse(text);
    u.require_scheme({"modbus+tcp", "modbus+rtu"});
    options o;
    o.uri = u.text();
    const bool tcp = u.scheme() == "modbus+tcp";
    if (tcp) {
        u.allow_keys(
            {"unit", "timeout_ms", "retries", "backoff_ms", "backoff_max_ms", "word_order"});
        u.require_host();
        u.forbid_path();
        o.endpoint = tcp_endpoint{u.host(), u.port_or(502)};
    } else {
        u.allow_keys({"unit", "timeout_ms", "retries", "backoff_ms", "backoff_max_ms", "word_order",
                      "baud", "parity", "data_bits", "stop_bits"});
        u.forbid_authority();
        u.require_path();
        rtu_endpoint rtu;
        rtu.device = u.path();
        rtu.baud = static_cast<int>(u.integer_or("baud", 19200, 50, 4000000));
        rtu.parity = u.choice_or("parity", "N", {"N", "E", "O"}).front();
        rtu.data_bits = static_cast<int>(u.integer_or("data_bits", 8, 7, 8));
        rtu.stop_bits = static_cast<int>(u.integer_or("stop_bits", 1, 1, 2));
        o.endpoint = rtu;
    }
    // RTU addresses 1..247 (0 is broadcast, which gets no reply); a TCP unit id is one byte.
    o.unit = static_cast<int>(u.integer_or("unit", 1, tcp ? 0 : 1, tcp ? 255 : 247));
    if (tcp && o.unit > 247 && o.unit < 255)
        throw u.fail("query parameter 'unit'",
                     "expected 0..247, or 255 (\"no unit\" on TCP), got " + std::to_string(o.unit));
    o.response_timeout = std::chrono::milliseconds(u.integer_or("timeout_ms", 1000, 1, 60000));
    o.retries = static_cast<int>(u.integer_or("retries", 2, 0, 10));
    o.backoff = std::chrono::milliseconds(u.integer_or("backoff_ms", 50, 0, 10000));
    o.backoff_max = std::chrono::milliseconds(u.integer_or("backoff_max_ms", 2000, 0, 60000));
    if (o.backoff_max < o.backoff)
        throw u.fail("query parameter 'backoff_max_ms'", "must not be below backoff_ms");
    o.words = u.choice_or("word_order", "big", {"big", "little"}) == "big" ? word_order::big
                                                                           : word_order::little;
    return o;
}

}  // namespace triaxcal::modbus
