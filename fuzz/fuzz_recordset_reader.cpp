// libFuzzer target: the record-set reader (index and CSV) must refuse any input with a
// triaxcal::error, never crash. The first byte picks which part the rest of the input feeds.
#include <cstddef>
#include <cstdint>
#include <string>

#include "recordset/csv.hpp"
#include "recordset/recordset_io.hpp"
#include "triaxcal/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
    try {
        if (data[0] & 1) {
            triaxcal::recordset::parse_csv(text, "fuzz.csv", {"t_s", "ref", "x", "y", "z"});
        } else {
            // CSV files named by the index resolve under a directory that does not exist, so
            // the reader stops at "cannot open" after validating the whole index.
            triaxcal::recordset::read_text(text, "fuzz.yaml", "/nonexistent/triaxcal-fuzz");
        }
    } catch (const triaxcal::error&) {
    }
    return 0;
}
