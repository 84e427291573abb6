#pragma once
/// `triaxcal run`: load and validate everything, expand the plan, drive the bench, write the
/// record set as it grows, analyse it, apply limits and hand the result to the reports.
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

struct run_settings {
    std::filesystem::path out_dir;     ///< created; must not already hold a record set
    unsigned long long seed = 1;
    console_options console;
    bool monte_carlo = false;          ///< validate each point's uncertainty by Monte Carlo
    /// Continue the interrupted run whose record set is in out_dir (docs/cli.md, --resume).
    bool resume = false;
};

/// Exit codes, documented in docs/cli.md.
enum exit_code : int {
    exit_pass = 0,       ///< completed; pass, or no limits given
    exit_fail = 1,       ///< completed; the DUT is out of the procedure's limits
    exit_invalid = 2,    ///< bad input: nothing moved
    exit_aborted = 3,    ///< interrupted by the operator or a signal; bench safe, records kept
    exit_error = 4,      ///< a bench, plugin or analysis fault; bench safe, records kept
};

struct run_outcome {
    int code = exit_error;
    std::optional<calibration_result> result;
    std::size_t records = 0;
    std::string message;               ///< why the run stopped, when it did not complete
};

class procedure_session;
/// Drive the bench steps of the plan (everything before its analyze step) through `session`:
/// what execute_run does between opening the bench and analysing the records.
void walk_plan(procedure_session& session, const run_inputs& in);

run_outcome execute_run(registry::plugin_registry& plugins, const run_inputs& in,
                        const run_settings& s, std::istream& operator_in, std::ostream& out,
                        std::ostream& err);

/// Default output directory: runs/<dut id>-<UTC yyyymmddThhmmss>.
std::filesystem::path default_out_dir(const std::string& dut_id);
std::string utc_now_iso();

}  // namespace triaxcal::sequencer
