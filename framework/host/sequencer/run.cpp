#include "sequencer/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <functional>
#include <ostream>

#include "procedure/loader.hpp"
#include "recordset/input_copies.hpp"
#include "recordset/recordset_io.hpp"
#include "sequencer/analysis.hpp"
#include "sequencer/run_directory.hpp"
#include "sequencer/session.hpp"
#include "triaxcal/error.hpp"
#include "triaxcal/method_support.hpp"

namespace triaxcal::sequencer {

namespace fs = std::filesystem;

std::string utc_now_iso() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

fs::path default_out_dir(const std::string& dut_id) {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%S", &tm);
    const std::string base = sanitised_dir_name(dut_id) + "-" + buf;
    fs::path dir = fs::path("runs") / base;
    for (int n = 2; fs::exists(fs::symlink_status(dir)); ++n)
        dir = fs::path("runs") / (base + "-" + std::to_string(n));
    return dir;
}

namespace {

/// load_run_inputs, or with `copies` the copies a run directory kept (load_recorded_inputs).
/// A DFT estimator is biased on a record that is not a whole number of periods (docs/methods.md):
/// said before anything moves, once per frequency, with the periods the plan acquires. The
/// analysis then states the bias it expects from the records themselves.
void add_dft_period_notes(const procedure::procedure& p,
                          const std::vector<procedure::excitation_point>& points,
                          std::vector<std::string>& notes) {
    amplitude_estimator e = amplitude_estimator::sine_fit;
    try {
        e = estimator_parameter(p.method_parameters);
    } catch (const error&) {
        return;  // not an estimator this host knows: the method's manifest check reports it
    }
    if (e == amplitude_estimator::sine_fit) return;
    const std::string name = p.method_parameters.string("estimator");
    std::vector<double> said;
    for (const procedure::excitation_point& x : points) {
        const double periods = x.acquire_s * x.frequency_hz;
        if (std::abs(periods - std::round(periods)) < 1e-6) continue;
        if (std::find(said.begin(), said.end(), x.frequency_hz) != said.end()) continue;
        said.push_back(x.frequency_hz);
        char buf[240];
        std::snprintf(buf, sizeof buf,
                      "%g Hz: %g s is %.4g periods, not a whole number: the %s estimator will be "
                      "biased (the analysis states by how much); whole periods or sine-fit avoid it",
                      x.frequency_hz, x.acquire_s, periods, name.c_str());
        notes.emplace_back(buf);
    }
}

}  // namespace

void check_report_labs(const registry::plugin_registry& plugins,
                       const std::vector<procedure::report_spec>& reports,
                       const procedure::bench_description& bench, std::vector<diagnostic>& diags,
                       const source_location* at) {
    if (!bench.lab_file.empty()) return;
    for (const auto& r : reports) {
        const auto& v = r.settings.values();
        const auto lab = v.find("lab");
        if (lab == v.end() || !std::holds_alternative<std::string>(lab->second) ||
            !std::get<std::string>(lab->second).empty() || !plugins.find(r.format, "report"))
            continue;
        diags.push_back({at ? *at : r.where, "reports",
                         "the " + r.format + " report needs a lab file: give it a `lab` setting, "
                         "or `lab:` in the bench file (" + bench.file + ")"});
    }
}

namespace {

run_inputs load_inputs(const registry::plugin_registry& plugins, const std::string& procedure_file,
                       const std::string& bench_override, const std::string& dut_override,
                       const procedure::copied_files* copies) {
    std::vector<diagnostic> diags;
    run_inputs in;
    bool have_proc = false, have_bench = false;
    try {
        in.proc = copies ? procedure::load_procedure(procedure_file, plugins, *copies)
                         : procedure::load_procedure(procedure_file, plugins);
        have_proc = true;
    } catch (const validation_error& e) {
        diags.insert(diags.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
    // Without a parsed procedure its bench:/dut: keys are unknown; overrides still get checked.
    const std::string bench_file = !bench_override.empty() ? bench_override : in.proc.bench_file;
    const std::string dut_file = !dut_override.empty() ? dut_override : in.proc.dut_file;
    if (bench_file.empty()) {
        if (have_proc)
            diags.push_back({{procedure_file, 0, 0}, "bench",
                             "no bench file: name one with `bench:` or --bench"});
    } else {
        try {
            in.bench = copies && bench_file == copies->bench
                           ? procedure::load_bench(bench_file, plugins, *copies)
                           : procedure::load_bench(bench_file, plugins);
            have_bench = true;
        } catch (const validation_error& e) {
            diags.insert(diags.end(), e.diagnostics().begin(), e.diagnostics().end());
        }
    }
    if (dut_file.empty()) {
        if (have_proc)
            diags.push_back({{procedure_file, 0, 0}, "dut", "no DUT file: name one with `dut:` or --dut"});
    } else {
        try {
            in.dut = procedure::load_dut(dut_file);
            in.dut_file = dut_file;
        } catch (const validation_error& e) {
            diags.insert(diags.end(), e.diagnostics().begin(), e.diagnostics().end());
        }
    }
    if (have_proc && have_bench &&
        procedure::check_plan_size(in.proc, in.bench, in.dut_file.empty() ? nullptr : &in.dut,
                                   diags)) {
        auto points = procedure::preflight(in.proc, in.bench, diags);
        for (const auto& p : points)
            if (p.clipped && !p.note.empty()) {
                bool seen = false;
                for (const auto& n : in.notes) seen = seen || n == p.note;
                if (!seen) in.notes.push_back(p.note);
            }
        add_dft_period_notes(in.proc, points, in.notes);
        in.steps = make_plan(in.proc, std::move(points), in.bench.ramp_s);
    }
    if (have_proc && have_bench) check_report_labs(plugins, in.proc.reports, in.bench, diags);
    if (!diags.empty()) throw validation_error(diags);
    return in;
}

}  // namespace

run_inputs load_run_inputs(const registry::plugin_registry& plugins,
                           const std::string& procedure_file, const std::string& bench_override,
                           const std::string& dut_override) {
    return load_inputs(plugins, procedure_file, bench_override, dut_override, nullptr);
}

run_inputs load_recorded_inputs(const registry::plugin_registry& plugins, const fs::path& dir,
                                const std::string& bench_override, const std::string& dut_override,
                                std::vector<std::string>& differences) {
    const recordset::run_metadata meta = recordset::read_metadata(dir);
    const auto* proc = meta.input("procedure");
    const auto* bench = meta.input("bench");
    const auto* dut = meta.input("dut");
    if (!proc || !bench || !dut)
        throw error((dir / "recordset.yaml").string() +
                    ": keeps no copies of the run's procedure, bench and DUT (a record set older "
                    "than " +
                    std::string(recordset::format_string) + ", or not written by a run)");
    recordset::verify_inputs(dir, meta);
    const auto copy = [&](const recordset::input_copy* c) {
        return c ? (dir / c->file).string() : std::string();
    };
    procedure::copied_files copies{copy(bench), copy(dut), copy(meta.input("budget")),
                                   copy(meta.input("lab"))};
    const auto replace = [&](const std::string& given, const recordset::input_copy& kept,
                             std::string& used) {
        if (given.empty()) return;
        const recordset::input_copy now = recordset::fingerprint(kept.role, given);
        if (now.sha256 != kept.sha256)
            differences.push_back("--" + kept.role + " " + given + " differs from the " +
                                  kept.role + " file the run used (" + (dir / kept.file).string() +
                                  "); the run continues with " + given);
        used = given;
    };
    replace(bench_override, *bench, copies.bench);
    replace(dut_override, *dut, copies.dut);
    return load_inputs(plugins, copy(proc), copies.bench, copies.dut, &copies);
}

calibration_result analyze_run(registry::plugin_registry& plugins, const analysis_request& r) {
    const record_set rs = recordset::read(r.record_dir);
    calibration_result result = analyze(plugins, rs, r.method, r.method_parameters, r.uncertainty);
    for (const auto& n : r.notes) result.notes.push_back("note: " + n);
    apply_limits(result, r.limits, r.nominal_sensitivity);
    return result;
}

void walk_plan(procedure_session& session, const run_inputs& in) {
    for (const auto& st : in.steps.steps) {
        if (st.kind == step_kind::analyze) break;
        switch (st.kind) {
            case step_kind::mount: {
                const auto mi = static_cast<std::size_t>(st.mounting_index);
                const auto& m = in.proc.mountings.at(mi);
                const std::string text = mi < in.proc.mounting_instructions.size() &&
                                                 !in.proc.mounting_instructions[mi].empty()
                                             ? in.proc.mounting_instructions[mi]
                                             : "Mount the DUT: " + m.label;
                session.mount(st, m, text);
                break;
            }
            case step_kind::excite:
                session.excite(st, in.steps.points.at(static_cast<std::size_t>(st.point_index)));
                break;
            case step_kind::acquire: {
                const auto& pt = in.steps.points.at(static_cast<std::size_t>(st.point_index));
                const auto& m = in.proc.mountings.at(static_cast<std::size_t>(pt.mounting_index));
                session.acquire(st, {pt, m, pt.mounting_index, st.repeat}, false);
                break;
            }
            case step_kind::ramp_down: session.ramp_down(st); break;
            default: break;
        }
    }
}

const char* end_status(int code) { return code == exit_aborted ? "aborted" : "failed"; }

int exit_code_of(verdict v) {
    return v == verdict::fail || v == verdict::conditional_fail ? exit_fail : exit_pass;
}

namespace {

session_spec yaml_session_spec(const run_inputs& in, const run_settings& s) {
    session_spec spec;
    spec.procedure_file = in.proc.file;
    spec.method = in.proc.method;
    spec.method_parameters = in.proc.method_parameters;
    spec.reports = in.proc.reports;
    spec.bench = &in.bench;
    spec.dut = &in.dut;
    spec.out_dir = s.out_dir;
    spec.seed = s.seed;
    spec.dut_file = in.dut_file;
    spec.resume = s.resume;
    spec.traceability = s.traceability;
    return spec;
}

bool run_steps(live_session& session, run_outcome& outcome, const std::function<void()>& steps,
               const std::function<void(std::exception_ptr)>& classify) {
    try {
        steps();
        return true;
    } catch (...) {
        // The bench first: safe state and instruments closed before anything is said.
        session.close();
        classify(std::current_exception());
    }
    outcome.records = session.records();
    session.events().write(session.bench_time(), outcome.message);
    return false;
}

/// When the bench's safe state could not be confirmed, that is what the run ends with.
void note_safety(const live_session& session, run_outcome& outcome) {
    if (session.bench_safe()) return;
    outcome.bench_safe = false;
    outcome.unsafe_reason = session.unsafe_reason();
    outcome.code = exit_unsafe;
}

void classify_failure(std::exception_ptr failure, run_outcome& outcome) {
    try {
        std::rethrow_exception(failure);
    } catch (const aborted& e) {
        outcome.code = exit_aborted;
        outcome.message = std::string("aborted: ") + e.what();
    } catch (const validation_error& e) {
        outcome.code = exit_invalid;
        outcome.message = e.what();
    } catch (const std::exception& e) {
        outcome.code = exit_error;
        outcome.message = std::string("error: ") + e.what();
    }
}

/// The reports' on_run_end of a run that did not complete, and what it leaves to say.
void end_incomplete(live_session& session, run_outcome& outcome) {
    session.end_run(end_status(outcome.code), outcome.message);
    outcome.end_note = session.end_note();
    for (const auto& f : session.report_failures()) outcome.message += "\nerror: " + f;
}

void analyze_into(live_session& session, run_outcome& outcome, const analysis_request& r,
                  std::span<const step> steps) {
    try {
        calibration_result result = session.analyze(r, steps);
        session.end_run("completed", "");
        outcome.code = exit_code_of(result.outcome);
        outcome.result = std::move(result);
        outcome.reports_written = session.report_failures().empty();
        if (!outcome.reports_written) {
            outcome.code = exit_error;
            for (const auto& f : session.report_failures())
                outcome.message += (outcome.message.empty() ? "error: " : "\nerror: ") + f;
        }
    } catch (const std::exception& e) {
        outcome.code = exit_error;
        outcome.message = std::string("analysis failed: ") + e.what();
        session.events().write(session.bench_time(), outcome.message);
        end_incomplete(session, outcome);
    }
}

}  // namespace

run_outcome execute_run(registry::plugin_registry& plugins, const run_inputs& in,
                        const run_settings& s, std::istream& operator_in, std::ostream& out,
                        std::ostream& err) {
    run_outcome outcome;
    run_context ctx(s.console, operator_in, out, err);
    ctx.set_estimate(static_cast<int>(in.steps.steps.size()), in.steps.total_bench_time_s());
    live_session session(plugins, ctx, yaml_session_spec(in, s));
    std::vector<std::string> notes = in.notes;
    if (!s.override_note.empty()) notes.push_back(s.override_note);
    const analysis_request request{s.out_dir,         in.proc.method,
                                   in.proc.method_parameters, in.proc.limits,
                                   in.dut.nominal_sensitivity, notes,
                                   bench_uncertainty(in.bench, s.monte_carlo || in.proc.uncertainty.monte_carlo, s.seed)};
    session.set_partial_analysis(request);
    const bool completed = run_steps(
        session, outcome,
        [&] {
            session.open();
            walk_plan(session, in);
            session.close();
        },
        [&](std::exception_ptr e) { classify_failure(e, outcome); });
    outcome.records = session.records();
    if (!completed) {
        note_safety(session, outcome);
        end_incomplete(session, outcome);
        return outcome;
    }

    // Raw data first: analyze the record set as it is on disk.
    const auto& steps = in.steps.steps;
    const auto analyze_at = static_cast<std::size_t>(
        std::find_if(steps.begin(), steps.end(),
                     [](const step& st) { return st.kind == step_kind::analyze; }) -
        steps.begin());
    analyze_into(session, outcome, request,
                 std::span<const step>(steps).subspan(std::min(analyze_at, steps.size())));
    ctx.print_times();
    return outcome;
}

}  // namespace triaxcal::sequencer
