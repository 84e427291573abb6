#include "triaxcal/scpi/errors.hpp"

namespace triaxcal::scpi {

namespace {
std::string describe(const std::vector<error_entry>& errors) {
    std::string s = errors.size() == 1 ? "instrument error " : "instrument errors ";
    for (std::size_t i = 0; i < errors.size(); ++i)
        s += (i ? "; " : "") + std::to_string(errors[i].code) + ",\"" + errors[i].message + "\"";
    return s;
}
}  // namespace

scpi_error::scpi_error(std::string uri, std::string command, const std::string& reason)
    : instrument_error(std::move(uri), "\"" + command + "\": " + reason),
      command_(std::move(command)) {}

command_error::command_error(std::string uri, std::string command, std::vector<error_entry> errors)
    : scpi_error(std::move(uri), std::move(command), describe(errors)),
      errors_(std::move(errors)) {}

scpi_error::~scpi_error() = default;
timeout_error::~timeout_error() = default;
connection_error::~connection_error() = default;
protocol_error::~protocol_error() = default;
command_error::~command_error() = default;

}  // namespace triaxcal::scpi
