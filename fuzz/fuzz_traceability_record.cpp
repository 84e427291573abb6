// libFuzzer target: the readers of a run's traceability record (inputs/traceability.json,
// triaxcal-traceability/1) — the certificates' (plugins/reports/support/traceability_statement)
// and the lab store's (lab::read_override) — must refuse any bytes with triaxcal::error, never
// crash or let another exception out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lab/traceability.hpp"
#include "traceability_statement.hpp"
#include "triaxcal/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        (void)triaxcal::report_support::parse_traceability_record(text, "fuzz.json");
    } catch (const triaxcal::error&) {
    }
    try {
        (void)triaxcal::lab::read_override(text, "fuzz.json");
    } catch (const triaxcal::error&) {
    }
    return 0;
}
