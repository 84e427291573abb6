#pragma once
/// The procedure API a Lua procedure sees (docs/lua-procedures.md): procedure{...}, use_dut(i),
/// mount{...}, excite{...}, acquire{...}, ramp_down(), prompt(text), analyze([method]),
/// report(format), limits{...}, bench_time(), log.info/log.warn, and the read-only tables
/// bench, dut, batch and params. Each call is checked with the YAML procedure's rules, located
/// at its script line, and turned into a step of a sequencer::procedure_session: a
/// live_session on the bench, or a plan_session in plan mode. The same script drives both.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lua/sandbox.hpp"
#include "procedure/model.hpp"
#include "registry/registry.hpp"
#include "sequencer/plan_session.hpp"
#include "sequencer/run.hpp"
#include "sequencer/run_directory.hpp"
#include "sequencer/session.hpp"

namespace triaxcal::lua {

/// What runs a Lua procedure, from the command line.
struct procedure_request {
    std::filesystem::path script;
    std::string bench_override;              ///< --bench (wins over procedure{bench=})
    std::vector<std::string> dut_overrides;  ///< --dut, repeatable (a batch)
    std::vector<std::pair<std::string, std::string>> settings;  ///< --set NAME=VALUE → params
    limits resource_limits;                   ///< instruction budget and memory cap
    std::filesystem::path library_directory;  ///< include() looks here after the script's dir
    /// A campaign's acceptance limits and reports (docs/campaigns.md): when set, they replace
    /// whatever the script declares (procedure{limits=, reports=}, limits{}, report()).
    std::optional<procedure::limits_spec> limits_override;
    std::optional<std::vector<procedure::report_spec>> reports_override;
};

/// How one DUT of a run ended.
struct dut_outcome {
    std::string dut_id;
    std::filesystem::path out_dir;
    std::size_t records = 0;
    std::optional<calibration_result> result;
    std::vector<std::string> report_failures;  ///< reports that could not write their file
};

/// One DUT of a plan: its steps and what plan mode found.
struct dut_plan {
    dut_description dut;
    sequencer::plan steps;
    std::size_t mountings = 0;
};

class procedure_api {
public:
    /// Plan mode: nothing is opened, steps are recorded, limits collected as diagnostics.
    procedure_api(registry::plugin_registry& plugins, const procedure_request& request);
    /// Bench mode: steps run in live sessions under `ctx`, output in settings.out_dir.
    procedure_api(registry::plugin_registry& plugins, const procedure_request& request,
                  sequencer::run_context& ctx, const sequencer::run_settings& settings);
    ~procedure_api();
    procedure_api(const procedure_api&) = delete;
    procedure_api& operator=(const procedure_api&) = delete;

    /// Runs the script, then ends the current DUT (ramp down, close, analyze if not analyzed).
    /// Throws script_error (a script or callback error), validation_error (plan mode: every
    /// limit violation and mounting problem found).
    void run();
    /// The safe state at once (after a failure): the current DUT's bench closed. noexcept.
    void close() noexcept;

    bool plan_mode() const { return live_ == nullptr; }
    const procedure::procedure& meta() const { return meta_; }
    const procedure::bench_description& bench() const { return bench_; }
    /// Plan mode, after run(): the steps of each DUT in order (moved out), the clipping notes
    /// and the script's warnings.
    std::vector<dut_plan> take_plans() { return std::move(plans_); }
    const std::vector<std::string>& notes() const { return all_notes_; }
    const std::vector<std::string>& warnings() const { return warnings_; }
    /// Bench mode: each DUT's outcome, in order.
    const std::vector<dut_outcome>& outcomes() const { return outcomes_; }
    /// The live session of the current DUT (nullptr in plan mode or between DUTs).
    sequencer::live_session* current_session();

    struct dut_state;  ///< per-DUT bookkeeping (procedure_state.hpp)

private:
    void register_api();
    // The API functions (procedure_api.cpp, dut_api.cpp, step_api.cpp).
    std::vector<value> declare(const arguments& a);
    std::vector<value> use_dut(const arguments& a);
    std::vector<value> mount(const arguments& a);
    std::vector<value> excite(const arguments& a);
    std::vector<value> acquire(const arguments& a);
    std::vector<value> ramp_down(const arguments& a);
    std::vector<value> prompt(const arguments& a);
    std::vector<value> analyze(const arguments& a);
    std::vector<value> report(const arguments& a);
    std::vector<value> set_limits(const arguments& a);
    std::vector<value> log(const arguments& a, bool warning);

    /// The script line a call came from: the innermost frame in the script itself (a call made
    /// by a library function is located at the script line that called the library).
    source_location where(const arguments& a) const;
    void require_declared(const char* function, const source_location& at) const;
    dut_state& current(const char* function, const source_location& at);
    /// current(), refusing a bench step once the DUT's records were analyzed.
    dut_state& stepping(const char* function, const source_location& at);
    void begin_dut(std::size_t index, const source_location& at);
    void end_dut();
    calibration_result analyze_dut(dut_state& d, const std::string& method, const source_location& at);
    void ramp_down_if_moving(dut_state& d, const source_location& at, bool before_remounting);
    /// A limit violation: collected in plan mode, thrown on the bench.
    void refuse(diagnostic d);

    registry::plugin_registry& plugins_;
    procedure_request request_;
    std::string script_;  ///< the script's chunk name
    sequencer::run_context* live_ = nullptr;
    sequencer::run_settings settings_;
    sandbox box_;

    bool declared_ = false;
    source_location declared_at_;
    procedure::procedure meta_;
    const registry::manifest* method_ = nullptr;
    procedure::bench_description bench_;
    std::vector<dut_description> duts_;
    /// A batch's parent directory (its DUTs' record sets go in NN-<id>/ below it), held for the
    /// run's life like a single run's own directory: one batch per directory.
    std::optional<sequencer::run_directory> batch_dir_;
    std::vector<std::string> dut_files_;
    bool clip_by_default_ = false;

    std::unique_ptr<dut_state> current_;
    std::vector<dut_plan> plans_;
    std::vector<dut_outcome> outcomes_;
    std::vector<diagnostic> diagnostics_;
    std::vector<std::string> all_notes_;
    std::vector<std::string> warnings_;
};

}  // namespace triaxcal::lua
