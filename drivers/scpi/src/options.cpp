#include "triaxcal/scpi/options.hpp"

#include "triaxcal/drivers/uri.hpp"

namespace triaxcal::scpi {

options parse_options(std::string_view text) {
    const auto u = drivers::connection_uri::parse(text);
    u.require_scheme({"scpi+tcp"});
    u.allow_keys({"timeout_ms", "terminator", "max_block_bytes"});
    u.require_host();
    u.forbid_path();
    options o;
    o.uri = u.text();
    o.host = u.host();
    o.port = u.port_or(5025);
    o.timeout = std::chrono::milliseconds(u.integer_or("timeout_ms", 2000, 1, 600000));
    o.terminator = u.choice_or("terminator", "lf", {"lf", "crlf"}) == "lf" ? "\n" : "\r\n";
    o.max_block_bytes =
        static_cast<std::size_t>(u.integer_or("max_block_bytes", 64ll << 20, 1, 999'999'999));
    return o;
}

}  // namespace triaxcal::scpi
