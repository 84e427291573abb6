#pragma once
/// The traceability statement of a certificate (pdf, dcc): the reference instruments of the run's
/// bench and their own calibration certificates. Its source is the run's traceability record,
/// inputs/traceability.json (format triaxcal-traceability/1, written by the host when the run
/// starts from the bench file and the lab store: docs/lab-store.md), which the host gives a
/// report as its `traceability` setting, at the run's end and for `triaxcal report DIR` alike.
/// A run without one (older runs, benches that name no reference instrument) falls back to the
/// lab file's `reference_standards` of the run's bench.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lab_info.hpp"

namespace triaxcal::report_support {

/// One reference instrument as a certificate cites it.
struct cited_standard {
    std::string role;            ///< the bench role ("reference", "daq", …); "" from a lab file
    std::string name;            ///< what it is: the asset's model, the plugin, the lab file's name
    std::string identification;  ///< asset id and serial, or the lab file's identification
    std::string certificate;     ///< its certificate's number; "" when none is stated
    std::string issued_by;       ///< who issued it
    std::string date;            ///< yyyy-mm-dd; "" when not stated
    std::string traceable_to;    ///< "" when not stated
    std::string due;             ///< its due date (yyyy-mm-dd); "" when not known
    std::string status;          ///< the guard's: "in calibration", "overridden", "not checked", …
};

struct guard_override {
    std::string reason, operator_name, utc;
    std::vector<std::string> assets;
};

struct traceability_statement {
    /// "bench file" (from the run's traceability record), "lab file" (reference_standards) or ""
    /// (none stated).
    std::string source;
    std::vector<cited_standard> standards;
    std::optional<guard_override> override_;
};

/// Parses a traceability record's text; `source` names it in messages. Throws triaxcal::error
/// naming the file and the key when it is not a triaxcal-traceability/1 record.
traceability_statement parse_traceability_record(std::string_view text, const std::string& source);

/// The statement of a run on bench `bench_id`: from `record_file` (the `traceability` setting; ""
/// when the run kept none) when it lists a reference instrument, else from the lab file's
/// reference standards of that bench. Throws triaxcal::error when `record_file` cannot be read or
/// parsed.
traceability_statement load_traceability(const std::string& record_file, const lab::lab_info& lab,
                                         const std::string& bench_id);

}  // namespace triaxcal::report_support
