#pragma once
/// The run session: what a procedure asks of the bench, whoever asks — the YAML plan walker
/// (execute_run) or a Lua script (lua/procedure_api). Both drive the same operations, so they
/// print the same progress lines, write the same journal and record set, reach the same safe
/// state on every exit path and analyze alike. live_session does it on the bench;
/// plan_session (plan_session.hpp) records the steps for plan mode without opening anything.
#include <chrono>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "procedure/model.hpp"
#include "recordset/recordset_io.hpp"
#include "registry/registry.hpp"
#include "sequencer/analysis.hpp"
#include "sequencer/bench_session.hpp"
#include "sequencer/console_host.hpp"
#include "sequencer/journal.hpp"
#include "sequencer/plan.hpp"
#include "sequencer/report_bus.hpp"
#include "sequencer/run_directory.hpp"
#include "triaxcal/report.hpp"
#include "triaxcal/result.hpp"
#include "triaxcal/signal.hpp"

namespace triaxcal::sequencer {

/// One acquisition as a procedure asks for it: at the running point, in the nominal mounting
/// `mount` (index `mounting_index` in the procedure's order), the `repeat`-th at that point.
struct acquisition_request {
    const procedure::excitation_point& point;
    const mounting& mount;
    int mounting_index = 0;
    int repeat = 0;
};

/// The operations of one DUT's run, in the order a procedure asks for them. Each prints its
/// progress line first. Errors are triaxcal errors; an operator abort or a signal is aborted.
class procedure_session {
public:
    virtual ~procedure_session() = default;
    /// Put the DUT in `m` (the table must be at rest: the caller ramps down first).
    virtual void mount(const step& st, const mounting& m, const std::string& instruction) = 0;
    /// Start the excitation of `pt` and let its settle time pass. At the point already running
    /// nothing is commanded: only the settle time passes.
    virtual void excite(const step& st, const procedure::excitation_point& pt) = 0;
    /// Take one record and keep it (raw data first); with `fit`, also return its amplitudes,
    /// fitted with the estimator the method uses.
    virtual std::optional<record_amplitudes> acquire(const step& st, const acquisition_request& a,
                                                     bool fit) = 0;
    virtual void ramp_down(const step& st) = 0;
    /// An operator prompt (answered at once with --yes); aborted if the operator declines.
    virtual void prompt(const step& st, const std::string& text) = 0;
    virtual void log(bool warning, const std::string& text) = 0;
    /// Bench time since the run started, s (estimated in plan mode).
    virtual double bench_time() const = 0;
    /// True while the table moves.
    virtual bool exciting() const = 0;
};

/// The console, signal handlers, progress count and clocks of a whole run (one DUT or a batch).
class run_context {
public:
    run_context(const console_options& o, std::istream& operator_in, std::ostream& out,
                std::ostream& err);
    console_host& host() { return host_; }
    std::ostream& out() { return out_; }
    std::ostream& err() { return err_; }
    /// The plan's size, for the progress lines' [i/N] and the bench time remaining.
    void set_estimate(int steps, double bench_time_s);
    /// Prints the progress line of the next step and returns its event for the reports.
    step_event begin_step(const step& st);
    /// Counts the step's estimated bench time as done.
    void end_step(const step& st) { bench_done_ += st.bench_time_s; }
    /// "bench time h:mm:ss, wall time s" since the context was made.
    void print_times();

private:
    console_host host_;
    signal_guard signals_;
    std::ostream& out_;
    std::ostream& err_;
    int index_ = 0;
    int total_ = 0;
    double bench_total_ = 0;
    double bench_done_ = 0;
    std::chrono::steady_clock::time_point wall_start_;
};

/// What one DUT's run needs to know of its procedure, bench and DUT.
struct session_spec {
    std::string procedure_file;
    std::string method;
    parameter_map method_parameters;  ///< for the estimator of acquire(..., fit)
    std::vector<procedure::report_spec> reports;
    const procedure::bench_description* bench = nullptr;
    const dut_description* dut = nullptr;
    std::filesystem::path out_dir;
    unsigned long long seed = 1;
    std::string dut_file;             ///< recorded in the record set, for --resume
    /// Continue the record set already in out_dir (triaxcal run --resume): an acquisition it
    /// already holds is not taken again, and mounting and excitation are deferred until an
    /// acquisition needs the bench.
    bool resume = false;
    /// The run's traceability record (run_settings::traceability): written into a new record
    /// set as inputs/traceability.json; "" none.
    std::string traceability;
};

/// The analysis phase of a run: the record set read back from `record_dir` (raw data first, so
/// a run and a later `triaxcal analyze` agree exactly), the method's estimates, the notes of the
/// preflight, the limits' verdict. Defined in run.cpp; one function for YAML and Lua runs, so
/// that a further stage of analysis is added in one place.
struct analysis_request {
    std::filesystem::path record_dir;
    std::string method;
    parameter_map method_parameters;
    procedure::limits_spec limits;
    double nominal_sensitivity = 1;
    std::vector<std::string> notes;    ///< each becomes "note: <text>" in the result
    uncertainty_settings uncertainty;  ///< the bench's budget, Monte Carlo (bench_uncertainty)
};
calibration_result analyze_run(registry::plugin_registry& plugins, const analysis_request& r);

/// `r` with the bench's `lab:` as its `lab` setting (absolute) when the report takes one and the
/// procedure left it empty; otherwise `r` as it is.
procedure::report_spec with_bench_lab(procedure::report_spec r,
                                      const procedure::bench_description& bench);

/// Throws validation_error when `dir` already holds a record set (a run must not mix into one).
void require_fresh_output(const std::filesystem::path& dir);

/// One DUT's run on the bench: reports, output directory and journal on construction; the
/// instruments and the record set on open(); the safe state on close() and destruction.
class live_session final : public procedure_session {
public:
    /// Makes the report plugins first (one that cannot load stops the run before even the output
    /// directory exists), then claims the directory (run_directory: created and locked for the
    /// session's life; validation_error if it is not free), opens its journal and starts the
    /// reports.
    live_session(registry::plugin_registry& plugins, run_context& ctx, session_spec spec);
    ~live_session() override;
    live_session(const live_session&) = delete;
    live_session& operator=(const live_session&) = delete;

    /// Make and open every instrument, start the record set (a new run first copies its
    /// procedure, bench, DUT and budget files into it, recordset::copy_inputs).
    void open();
    /// Ramp down and close the instruments in reverse (noexcept, idempotent).
    void close() noexcept;
    /// The analysis phase (analyze_run) with its progress lines (`steps`: the analyze step,
    /// then one per report), then every report's on_result and the verdict in the journal.
    /// The run's finished_utc is the time the analysis starts (the measurement has ended).
    /// A report that fails does not stop the others; report_failures() then says which and why.
    calibration_result analyze(const analysis_request& r, std::span<const step> steps);
    /// What end_run analyses a partial result with when the run does not complete (the
    /// procedure's method, parameters and budget; its limits are not applied to a partial result).
    void set_partial_analysis(analysis_request r) { partial_request_ = std::move(r); }
    /// Every report's on_run_end, once, after the bench is safe: `status` "completed" (after
    /// analyze), "aborted" or "failed" with `reason`; for the last two a partial result is
    /// analysed from the records on disk when possible. end_note() then says what the reports
    /// were given. A report failing here is a report failure like one in on_result.
    void end_run(const std::string& status, const std::string& reason) noexcept;
    const std::string& end_note() const { return end_note_; }
    /// "report <id>: <file>: <cause>" for each report that could not write its file.
    const std::vector<std::string>& report_failures() const { return report_failures_; }
    /// False when the bench's safe state could not be confirmed (bench_session::safe()).
    bool bench_safe() const { return !bench_ || bench_->safe(); }
    std::string unsafe_reason() const { return bench_ ? bench_->unsafe_reason() : std::string(); }
    /// Adds a report (before or after the analysis: then it is written at once).
    void add_report(const procedure::report_spec& r);

    void mount(const step& st, const mounting& m, const std::string& instruction) override;
    void excite(const step& st, const procedure::excitation_point& pt) override;
    std::optional<record_amplitudes> acquire(const step& st, const acquisition_request& a,
                                             bool fit) override;
    void ramp_down(const step& st) override;
    void prompt(const step& st, const std::string& text) override;
    void log(bool warning, const std::string& text) override;
    double bench_time() const override;
    bool exciting() const override;

    std::size_t records() const { return records_ ? records_->size() : 0; }
    journal& events() { return journal_; }
    const std::filesystem::path& out_dir() const { return spec_.out_dir; }
    const std::optional<calibration_result>& result() const { return result_; }

private:
    void begin(const step& st);
    bench_session& bench();

    registry::plugin_registry& plugins_;
    run_context& ctx_;
    session_spec spec_;
    amplitude_estimator estimator_;
    report_bus bus_;
    std::optional<run_directory> dir_;
    journal journal_;
    record_set_header header_;
    std::unique_ptr<bench_session> bench_;
    std::unique_ptr<recordset::writer> records_;
    std::optional<procedure::excitation_point> running_;  ///< the point the table runs at
    // --resume: the records kept from the interrupted run, which of them were matched, and the
    // mounting and excitation deferred until an acquisition needs the bench.
    record_set kept_;
    std::vector<bool> kept_used_;
    struct deferred_mount {
        mounting m;
        std::string instruction;
    };
    std::optional<deferred_mount> pending_mount_;
    std::optional<procedure::excitation_point> pending_point_;
    const record* kept_record(const acquisition_request& a);
    void bring_bench_to(const acquisition_request& a);
    std::optional<calibration_result> result_;
    std::vector<std::string> report_failures_;
    std::optional<analysis_request> partial_request_;
    bool analysis_failed_ = false;
    std::string end_note_;
    std::optional<calibration_result> partial_result(const std::string& status);
    void take_report_failures(std::size_t from);
};

}  // namespace triaxcal::sequencer
