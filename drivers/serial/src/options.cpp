#include "triaxcal/serial/options.hpp"

#include <algorithm>

#include "triaxcal/drivers/uri.hpp"

namespace triaxcal::serial {

namespace {
std::vector<std::string> split_columns(std::string_view text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (true) {
        const auto comma = text.find(',', start);
        out.emplace_back(text.substr(start, comma - start));
        if (comma == std::string_view::npos) return out;
        start = comma + 1;
    }
}
}  // namespace

options parse_options(std::string_view text) {
    const auto u = drivers::connection_uri::parse(text);
    u.require_scheme({"serial"});
    u.allow_keys({"baud", "parity", "data_bits", "stop_bits", "flow", "format", "columns",
                  "delimiter", "timeout_ms"});
    u.forbid_authority();
    u.require_path();
    options o;
    o.uri = u.text();
    o.device = u.path();
    o.baud = static_cast<int>(u.integer_or("baud", 115200, 50, 4000000));
    o.parity = u.choice_or("parity", "N", {"N", "E", "O"}).front();
    o.data_bits = static_cast<int>(u.integer_or("data_bits", 8, 5, 8));
    o.stop_bits = static_cast<int>(u.integer_or("stop_bits", 1, 1, 2));
    const auto flow = u.choice_or("flow", "none", {"none", "hardware", "software"});
    o.flow = flow == "none"       ? flow_control::none
             : flow == "hardware" ? flow_control::hardware
                                  : flow_control::software;
    o.format = u.choice_or("format", "csv", {"csv", "framed"}) == "csv" ? stream_format::csv
                                                                        : stream_format::framed;
    o.timeout = std::chrono::milliseconds(u.integer_or("timeout_ms", 1000, 1, 600000));
    if (const auto columns = u.value("columns")) {
        o.csv.columns = split_columns(*columns);
        for (const char* role : {"t", "ax", "ay", "az"})
            if (std::count(o.csv.columns.begin(), o.csv.columns.end(), role) != 1)
                throw u.fail("query parameter 'columns'",
                             std::string("'") + role + "' must name exactly one column, got \"" +
                                 *columns + "\"");
        if (std::count(o.csv.columns.begin(), o.csv.columns.end(), "") != 0)
            throw u.fail("query parameter 'columns'", "empty column name in \"" + *columns + "\"");
    }
    const auto delimiter =
        u.choice_or("delimiter", "comma", {"comma", "semicolon", "tab", "space"});
    o.csv.delimiter = delimiter == "comma"       ? ','
                      : delimiter == "semicolon" ? ';'
                      : delimiter == "tab"       ? '\t'
                                                 : ' ';
    return o;
}

}  // namespace triaxcal::serial
