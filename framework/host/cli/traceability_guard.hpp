#pragma once
/// The traceability guard on the command line (docs/lab-store.md, "Traceability guard"): before
/// anything moves, `run` and `validate` check the reference instruments a bench names by asset id
/// in the lab store in use; `run --override "reason"` runs anyway and records who and why.
#include <string>
#include <vector>

#include "cli/arguments.hpp"
#include "procedure/model.hpp"

namespace triaxcal::cli {

/// The locator of the lab store in use, by the rule a run's recording follows
/// (record_finished_run): --db given, $TRIAXCAL_DB set, or the default store file exists; ""
/// when no store is in use.
std::string store_in_use(const std::string& db_option);

/// The --override REASON of `a` ("" when not given). Throws usage_error for an empty reason.
std::string override_reason(const arguments& a);

struct traceability_outcome {
    /// The text of the run's inputs/traceability.json; "" when the bench names no reference
    /// instrument (asset or certificate) and nothing was checked.
    std::string record;
    std::string override_note;       ///< the note every result carries; "" when none
    std::vector<std::string> notes;  ///< said before the run ("note: …")
};

enum class guard_mode {
    run,       ///< a store that cannot be read stops the run (error)
    validate,  ///< a store that cannot be read is a note: the references are not checked
};

/// Checks every asset the bench names in the store in use. Throws validation_error (exit 2),
/// one diagnostic per refused instrument at its `asset:` in the bench file, unless
/// `override_reason` is given: then the run goes ahead and the outcome records the override.
traceability_outcome guard_references(const procedure::bench_description& bench,
                                      const std::string& db_option,
                                      const std::string& override_reason, guard_mode mode);

}  // namespace triaxcal::cli
