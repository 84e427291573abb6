#pragma once
/// `triaxcal run`: load and validate everything, expand the plan, drive the bench, write the
/// record set as it grows, analyze it, apply limits and hand the result to the reports.
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "procedure/model.hpp"
#include "registry/registry.hpp"
#include "sequencer/console_host.hpp"
#include "sequencer/plan.hpp"
#include "triaxcal/result.hpp"

namespace triaxcal::sequencer {

/// The three files of a run, loaded and checked, and the plan they give.
struct run_inputs {
    procedure::procedure proc;
    procedure::bench_description bench;
    dut_description dut;
    plan steps;
    std::vector<std::string> notes;   ///< clipping notes from the preflight
    std::string dut_file;             ///< the DUT file loaded (override or the procedure's)
};

/// Load the procedure, the bench and the DUT (the overrides win over the procedure's own
/// `bench:`/`dut:`), run the preflight and expand the plan. Every diagnostic of every file is
/// collected and thrown as one validation_error. No library is loaded.
run_inputs load_run_inputs(const registry::plugin_registry& plugins, const std::string& procedure_file,
                           const std::string& bench_override, const std::string& dut_override);

/// The inputs a run kept in its record set `dir` (format /3 `inputs/`), each checked against its
/// SHA-256, loaded as load_run_inputs does: the run's own procedure, bench, DUT and budget,
/// wherever the originals are now and whatever the working directory. A `bench_override` or
/// `dut_override` replaces the copy (a repaired bench); when its content differs from the copy,
/// a line saying so is added to `differences`. Throws error when `dir` kept no inputs.
run_inputs load_recorded_inputs(const registry::plugin_registry& plugins,
                                const std::filesystem::path& dir, const std::string& bench_override,
                                const std::string& dut_override,
                                std::vector<std::string>& differences);

struct run_settings {
    std::filesystem::path out_dir;     ///< created; must not already hold a record set
    unsigned long long seed = 1;
    console_options console;
    bool monte_carlo = false;          ///< validate each point's uncertainty by Monte Carlo
    /// Continue the interrupted run whose record set is in out_dir (docs/cli.md, --resume).
    bool resume = false;
    /// The run's traceability record (inputs/traceability.json, lab/traceability.hpp): written
    /// into each new record set and given to the reports that take a `traceability` setting;
    /// "" when the bench names no reference instrument.
    std::string traceability;
    /// The note of an overridden traceability guard, carried by every result; "" when none.
    std::string override_note;
};

/// Exit codes, documented in docs/cli.md.
enum exit_code : int {
    exit_pass = 0,     ///< completed; pass, conditional pass, inconclusive, or no limits given
    exit_fail = 1,     ///< completed; fail or conditional fail against the procedure's limits
    exit_invalid = 2,  ///< bad input: nothing moved
    exit_aborted = 3,  ///< interrupted by the operator or a signal; bench safe, records kept
    exit_error = 4,    ///< a bench, plugin, analysis or report fault; bench safe, records kept
    /// The run stopped and the bench's safe state could not be confirmed (ramp down and
    /// emergency stop both failed, e.g. a dead exciter link): the bench may NOT be safe.
    exit_unsafe = 5,
};

struct run_outcome {
    int code = exit_error;
    std::optional<calibration_result> result;
    std::size_t records = 0;
    std::string message;               ///< why the run stopped, when it did not complete
    /// False when the safe state could not be confirmed; `unsafe_reason` names the instrument.
    bool bench_safe = true;
    std::string unsafe_reason;
    /// Every report wrote its file (so "results: FILE" may be said).
    bool reports_written = false;
    /// For a run that did not complete: what the reports were given (a partial result or none).
    std::string end_note;
};

/// The exit code of a completed run with verdict `v` (docs/cli.md): fail and conditional fail
/// are 1 (conformity not shown and, for a conditional fail, the value itself outside), every
/// other verdict 0 (a conditional pass is stated as such in the summary and the results).
int exit_code_of(verdict v);

/// "aborted" for exit_aborted, "failed" for any other code of a run that did not complete.
const char* end_status(int code);

/// A report that takes a lab file (pdf, dcc) needs one before anything moves: its own `lab`
/// setting or the bench's `lab:`; one diagnostic per report without one (at `at` when given,
/// else at the report's place in the procedure).
void check_report_labs(const registry::plugin_registry& plugins,
                       const std::vector<procedure::report_spec>& reports,
                       const procedure::bench_description& bench, std::vector<diagnostic>& diags,
                       const source_location* at = nullptr);

class procedure_session;
/// Drive the bench steps of the plan (everything before its analyze step) through `session`:
/// what execute_run does between opening the bench and analyzing the records.
void walk_plan(procedure_session& session, const run_inputs& in);

run_outcome execute_run(registry::plugin_registry& plugins, const run_inputs& in,
                        const run_settings& s, std::istream& operator_in, std::ostream& out,
                        std::ostream& err);

/// Default output directory: runs/<sanitised dut id>-<UTC yyyymmddThhmmss>, always inside runs/
/// (sanitised_dir_name), with -2, -3… appended when that directory exists already.
std::filesystem::path default_out_dir(const std::string& dut_id);
std::string utc_now_iso();

}  // namespace triaxcal::sequencer
