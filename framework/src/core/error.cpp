#include "triaxcal/error.hpp"

#include <sstream>

namespace triaxcal {

std::string source_location::str() const {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (line > 0) {
        s += ':' + std::to_string(line);
        if (column > 0) s += ':' + std::to_string(column);
    }
    return s;
}

std::string diagnostic::str() const {
    std::string s = where.str() + ": ";
    if (!path.empty()) s += path + ": ";
    return s + message;
}

namespace {
std::string join(const std::vector<diagnostic>& ds) {
    std::ostringstream out;
    for (std::size_t i = 0; i < ds.size(); ++i) out << (i ? "\n" : "") << ds[i].str();
    return out.str();
}
}  // namespace

validation_error::validation_error(std::vector<diagnostic> diagnostics)
    : error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

instrument_error::instrument_error(std::string instrument, const std::string& message)
    : error(instrument + ": " + message), instrument_(std::move(instrument)) {}

}  // namespace triaxcal
