#include "sequencer/run.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <ostream>

#include "procedure/loader.hpp"
#include "recordset/recordset_io.hpp"
#include "sequencer/analysis.hpp"
#include "sequencer/bench_session.hpp"
#include "sequencer/journal.hpp"
#include "triaxcal/error.hpp"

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
    return fs::path("runs") / (dut_id + "-" + buf);
}

run_inputs load_run_inputs(const registry::plugin_registry& plugins, const std::string& procedure_file,
                           const std::string& bench_override, const std::string& dut_override) {
    std::vector<diagnostic> diags;
    run_inputs in;
    bool have_proc = false, have_bench = false;
    try {
        in.proc = procedure::load_procedure(procedure_file, plugins);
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
            in.bench = procedure::load_bench(bench_file, plugins);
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
        } catch (const validation_error& e) {
            diags.insert(diags.end(), e.diagnostics().begin(), e.diagnostics().end());
        }
    }
    if (have_proc && have_bench) {
        auto points = procedure::preflight(in.proc, in.bench, diags);
        for (const auto& p : points)
            if (p.clipped && !p.note.empty()) {
                bool seen = false;
                for (const auto& n : in.notes) seen = seen || n == p.note;
                if (!seen) in.notes.push_back(p.note);
            }
        in.steps = make_plan(in.proc, std::move(points), in.bench.ramp_s);
    }
    if (!diags.empty()) throw validation_error(diags);
    return in;
}

namespace {

std::string clock(double s) {
    const long t = std::lround(s);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
    return buf;
}

/// Reports are listeners: a failing report must not stop the others or the run.
struct report_set {
    std::vector<std::pair<std::string, std::shared_ptr<report>>> items;
    std::ostream& err;
    template <class F>
    void each(F&& f) {
        for (auto& [id, r] : items) {
            try {
                f(*r);
            } catch (const std::exception& e) {
                err << "warning: report " << id << ": " << e.what() << '\n';
            }
        }
    }
};

}  // namespace

run_outcome execute_run(registry::plugin_registry& plugins, const run_inputs& in,
                        const run_settings& s, std::istream& operator_in, std::ostream& out,
                        std::ostream& err) {
    run_outcome outcome;
    if (fs::exists(s.out_dir / "recordset.yaml")) {
        outcome.code = exit_invalid;
        outcome.message = s.out_dir.string() + " already holds a record set; choose another --out";
        return outcome;
    }
    // Reports are made first: a report plugin that cannot load stops the run before anything,
    // even the output directory, exists.
    report_set reports{{}, err};
    for (const auto& r : in.proc.reports)
        reports.items.emplace_back(r.format, plugins.make_report(r.format, r.settings));
    fs::create_directories(s.out_dir);
    journal log((s.out_dir / "journal.log").string());
    console_host host(s.console, operator_in, out, err);
    signal_guard signals;

    run_info info;
    info.procedure = in.proc.file;
    info.output_dir = s.out_dir.string();
    info.bench_id = in.bench.id;
    info.dut_id = in.dut.id;
    info.method = in.proc.method;
    info.seed = s.seed;
    info.started_utc = utc_now_iso();
    info.triaxcal_version = TRIAXCAL_VERSION;

    reports.each([&](report& r) { r.on_run_start(info); });

    const auto& steps = in.steps.steps;
    const int total = static_cast<int>(steps.size());
    const double bench_total = in.steps.total_bench_time_s();
    double bench_done = 0;
    const auto wall_start = std::chrono::steady_clock::now();
    auto progress = [&](int index, const step& st) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "[%3d/%d] %-9s ", index, total, to_string(st.kind));
        out << buf << st.label << "  (bench " << clock(host.now()) << " elapsed, "
            << clock(std::max(0.0, bench_total - bench_done)) << " remaining)\n";
        step_event ev{index, total, to_string(st.kind), st.label, host.now()};
        reports.each([&](report& r) { r.on_step(ev); });
    };

    log.write(0, "run " + in.proc.file + " seed " + std::to_string(s.seed));
    std::unique_ptr<recordset::writer> records;
    int index = 0;
    try {
        bench_session bench(plugins, in.bench, in.dut, s.seed, host, log);
        bench.open_all();
        record_set_header header;
        header.dut_id = in.dut.id;
        header.output = in.dut.output;
        header.unit = in.dut.unit;
        header.dc_response = in.dut.dc_response;
        header.nominal_sensitivity = in.dut.nominal_sensitivity;
        header.reference = bench.reference();
        header.reference_unit = bench.reference_unit();
        recordset::run_metadata meta{in.proc.file, in.bench.file, in.proc.method, s.seed,
                                     info.started_utc, TRIAXCAL_VERSION, bench.identities()};
        records = std::make_unique<recordset::writer>(s.out_dir, header, meta);

        for (const auto& st : steps) {
            if (st.kind == step_kind::analyze) break;
            progress(++index, st);
            switch (st.kind) {
                case step_kind::mount: {
                    const auto mi = static_cast<std::size_t>(st.mounting_index);
                    const auto& m = in.proc.mountings.at(mi);
                    std::string text = mi < in.proc.mounting_instructions.size() &&
                                               !in.proc.mounting_instructions[mi].empty()
                                           ? in.proc.mounting_instructions[mi]
                                           : "Mount the DUT: " + m.label;
                    bench.mount(m, text);
                    break;
                }
                case step_kind::excite: {
                    const auto& pt = in.steps.points.at(static_cast<std::size_t>(st.point_index));
                    bench.excite({pt.frequency_hz, pt.acceleration_mps2, in.bench.ramp_s});
                    host.wait(pt.settle_s);
                    break;
                }
                case step_kind::acquire: {
                    const auto& pt = in.steps.points.at(static_cast<std::size_t>(st.point_index));
                    record r = bench.acquire(pt.acquire_s);
                    r.mount = in.proc.mountings.at(static_cast<std::size_t>(pt.mounting_index));
                    r.mounting_index = pt.mounting_index;
                    r.frequency_hz = pt.frequency_hz;
                    r.repeat = st.repeat;
                    records->append(r, {pt.acceleration_mps2, pt.clipped, host.now()});
                    break;
                }
                case step_kind::ramp_down: bench.ramp_down(); break;
                default: break;
            }
            bench_done += st.bench_time_s;
        }
        bench.shutdown();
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
    outcome.records = records ? records->size() : 0;
    if (!outcome.message.empty()) {
        log.write(host.now(), outcome.message);
        return outcome;
    }

    // Raw data first: analyse the record set as it is on disk.
    try {
        const auto analyze_at = static_cast<std::size_t>(index);
        progress(++index, steps.at(analyze_at));
        const record_set rs = recordset::read(s.out_dir);
        calibration_result result = analyze(plugins, rs, in.proc.method, in.proc.method_parameters);
        for (const auto& n : in.notes) result.notes.push_back("note: " + n);
        apply_limits(result, in.proc.limits, in.dut.nominal_sensitivity);
        for (std::size_t i = analyze_at + 1; i < steps.size(); ++i) progress(++index, steps[i]);
        reports.each([&](report& r) { r.on_result(info, result); });
        log.write(host.now(), std::string("verdict ") + to_string(result.outcome));
        outcome.code = result.outcome == verdict::fail ? exit_fail : exit_pass;
        outcome.result = std::move(result);
    } catch (const std::exception& e) {
        outcome.code = exit_error;
        outcome.message = std::string("analysis failed: ") + e.what();
        log.write(host.now(), outcome.message);
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    char buf[128];
    std::snprintf(buf, sizeof buf, "bench time %s, wall time %.2f s", clock(host.now()).c_str(), wall);
    out << buf << '\n';
    return outcome;
}

}  // namespace triaxcal::sequencer
