#include "sequencer/session.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>

#include "recordset/input_copies.hpp"
#include "recordset/sha256.hpp"
#include "triaxcal/output_file.hpp"
#include "sequencer/run.hpp"
#include "triaxcal/error.hpp"
#include "triaxcal/method_support.hpp"

namespace triaxcal::sequencer {

namespace fs = std::filesystem;

namespace {

std::string clock(double s) {
    const long t = std::lround(s);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
    return buf;
}

bool same_point(const procedure::excitation_point& a, const procedure::excitation_point& b) {
    return a.frequency_hz == b.frequency_hz && a.acceleration_mps2 == b.acceleration_mps2;
}

constexpr const char* traceability_file = "inputs/traceability.json";

/// `r` with the run's traceability record as its `traceability` setting when the report takes
/// one and the procedure left it empty.
procedure::report_spec with_traceability(procedure::report_spec r, const fs::path& record) {
    const auto& v = r.settings.values();
    const auto t = v.find("traceability");
    if (record.empty() || t == v.end() || !std::holds_alternative<std::string>(t->second) ||
        !std::get<std::string>(t->second).empty())
        return r;
    r.settings.set("traceability", fs::absolute(record).lexically_normal().string());
    return r;
}

}  // namespace

procedure::report_spec with_bench_lab(procedure::report_spec r,
                                      const procedure::bench_description& bench) {
    const auto& v = r.settings.values();
    const auto lab = v.find("lab");
    if (bench.lab_file.empty() || lab == v.end() || !std::holds_alternative<std::string>(lab->second) ||
        !std::get<std::string>(lab->second).empty())
        return r;
    r.settings.set("lab", fs::absolute(bench.lab_file).lexically_normal().string());
    return r;
}

run_context::run_context(const console_options& o, std::istream& operator_in, std::ostream& out,
                         std::ostream& err)
    : host_(o, operator_in, out, err),
      out_(out),
      err_(err),
      wall_start_(std::chrono::steady_clock::now()) {}

void run_context::set_estimate(int steps, double bench_time_s) {
    total_ = steps;
    bench_total_ = bench_time_s;
}

step_event run_context::begin_step(const step& st) {
    ++index_;
    char buf[96];
    std::snprintf(buf, sizeof buf, "[%3d/%d] %-9s ", index_, total_, to_string(st.kind));
    out_ << buf << st.label << "  (bench " << clock(host_.now()) << " elapsed, "
         << clock(std::max(0.0, bench_total_ - bench_done_)) << " remaining)\n";
    return {index_, total_, to_string(st.kind), st.label, host_.now()};
}

void run_context::print_times() {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
    char buf[128];
    std::snprintf(buf, sizeof buf, "bench time %s, wall time %.2f s", clock(host_.now()).c_str(),
                  wall);
    out_ << buf << '\n';
}

void require_fresh_output(const fs::path& dir) {
    if (fs::exists(dir / "recordset.yaml"))
        throw validation_error(
            {{{dir.string(), 0, 0},
              "",
              dir.string() + " already holds a record set; choose another --out"}});
}

live_session::live_session(registry::plugin_registry& plugins, run_context& ctx, session_spec spec)
    : plugins_(plugins),
      ctx_(ctx),
      spec_(std::move(spec)),
      estimator_(estimator_parameter(spec_.method_parameters)),
      bus_(ctx.err()) {
    // The traceability record: written by open() into a new run's inputs/, kept by a resumed one.
    const fs::path record = spec_.out_dir / traceability_file;
    const bool has_record = spec_.resume ? fs::is_regular_file(record) : !spec_.traceability.empty();
    for (const auto& r : spec_.reports)
        bus_.add(plugins_, with_traceability(with_bench_lab(r, *spec_.bench),
                                             has_record ? record : fs::path()));
    dir_.emplace(spec_.resume ? run_directory::claim_existing(spec_.out_dir)
                              : run_directory::claim_new(spec_.out_dir));
    journal_ = journal((spec_.out_dir / "journal.log").string());
    run_info& info = bus_.info();
    info.procedure = spec_.procedure_file;
    info.output_dir = spec_.out_dir.string();
    info.bench_id = spec_.bench->id;
    info.dut_id = spec_.dut->id;
    info.method = spec_.method;
    info.seed = spec_.seed;
    info.started_utc = utc_now_iso();
    info.triaxcal_version = TRIAXCAL_VERSION;
    bus_.start();
    journal_.write(0, std::string(spec_.resume ? "resume " : "run ") + spec_.procedure_file + " seed " +
                          std::to_string(spec_.seed));
}

live_session::~live_session() {
    close();
    // Every exit path ends the run for the reports (the callers say how; this is the net).
    end_run("failed", "the run ended before it completed");
}

void live_session::open() {
    const dut_description& dut = *spec_.dut;
    // A resumed run's simulated streams start from a seed of their own (derived from the run's
    // seed and the number of kept records), so its new records do not repeat the noise of the
    // first ones; the record set keeps the run's seed.
    unsigned long long bench_seed = spec_.seed;
    if (spec_.resume) {
        kept_ = recordset::read(spec_.out_dir);
        kept_used_.assign(kept_.records.size(), false);
        bench_seed = spec_.seed ^ (0x9E3779B97F4A7C15ull * (kept_.records.size() + 1));
    }
    bench_ = std::make_unique<bench_session>(plugins_, *spec_.bench, dut, bench_seed, ctx_.host(),
                                             journal_);
    bench_->open_all();
    header_.dut_id = dut.id;
    header_.output = dut.output;
    header_.unit = dut.unit;
    header_.dc_response = dut.dc_response;
    header_.nominal_sensitivity = dut.nominal_sensitivity;
    header_.reference = bench_->reference();
    header_.reference_unit = bench_->reference_unit();
    recordset::run_metadata meta{spec_.procedure_file, spec_.bench->file, spec_.method,
                                 spec_.seed,           bus_.info().started_utc, TRIAXCAL_VERSION,
                                 bench_->identities(), spec_.dut_file, {}};
    // The run directory stands on its own: the files the run uses are kept with it.
    const auto keep_inputs = [&] {
        meta.inputs = recordset::copy_inputs(
            spec_.out_dir, {{"procedure", spec_.procedure_file},
                            {"bench", spec_.bench->file},
                            {"dut", spec_.dut_file},
                            {"budget", spec_.bench->budget ? spec_.bench->budget->file : ""},
                            {"lab", spec_.bench->lab_file}});
        if (!spec_.traceability.empty()) {
            // Not a copy: what the guard found of the bench's reference instruments when the run
            // started (lab/traceability.hpp), kept so that the certificates cite it ever after.
            write_file_atomically(spec_.out_dir / traceability_file, spec_.traceability);
            meta.inputs.push_back({"traceability", traceability_file, spec_.traceability.size(),
                                   recordset::sha256_hex(spec_.traceability)});
        }
        for (const auto& i : meta.inputs) {
            if (i.role == "procedure") meta.procedure = i.file;
            if (i.role == "bench") meta.bench = i.file;
            if (i.role == "dut") meta.dut = i.file;
        }
    };
    if (!spec_.resume) {
        keep_inputs();
        records_ = std::make_unique<recordset::writer>(spec_.out_dir, header_, meta);
        return;
    }
    // Resumed: the run's own inputs (copied when it started) stay its provenance; a record set
    // older than /3 keeps the files the resumed run uses from now on.
    const recordset::run_metadata kept_meta = recordset::read_metadata(spec_.out_dir);
    if (!kept_meta.inputs.empty()) {
        meta.procedure = kept_meta.procedure;
        meta.bench = kept_meta.bench;
        meta.dut = kept_meta.dut;
        meta.inputs = kept_meta.inputs;
        meta.started_utc = kept_meta.started_utc;
    } else {
        keep_inputs();
    }
    records_ = recordset::writer::resume(spec_.out_dir, header_, meta);
    journal_.write(ctx_.host().now(), "resume: " + std::to_string(kept_.records.size()) +
                                          " record(s) kept from the interrupted run; bench streams seeded " +
                                          std::to_string(bench_seed));
}

const record* live_session::kept_record(const acquisition_request& a) {
    for (std::size_t k = 0; k < kept_.records.size(); ++k) {
        const record& r = kept_.records[k];
        if (kept_used_[k] || r.mounting_index != a.mounting_index || r.repeat != a.repeat ||
            std::abs(r.frequency_hz / a.point.frequency_hz - 1) > 1e-9)
            continue;
        kept_used_[k] = true;
        return &r;
    }
    return nullptr;
}

void live_session::bring_bench_to(const acquisition_request& a) {
    // A resumed run puts the bench where the interrupted one would have been: the deferred
    // mounting (table at rest first), then the deferred excitation with its settle time.
    bench_session& b = bench();
    if (pending_mount_) {
        if (b.exciting()) b.ramp_down();
        b.mount(pending_mount_->m, pending_mount_->instruction);
        running_.reset();
        pending_mount_.reset();
    }
    if (pending_point_) {
        const procedure::excitation_point pt = *pending_point_;
        pending_point_.reset();
        if (!(b.exciting() && running_ && same_point(*running_, pt))) {
            b.excite({pt.frequency_hz, pt.acceleration_mps2, spec_.bench->ramp_s});
            running_ = pt;
        }
        ctx_.host().wait(pt.settle_s);
    }
    (void)a;
}

void live_session::close() noexcept {
    if (bench_) bench_->shutdown();
    running_.reset();
}

bench_session& live_session::bench() {
    if (!bench_) throw error("the bench is not open (open() first, or the session has ended)");
    return *bench_;
}

void live_session::begin(const step& st) {
    bus_.step(ctx_.begin_step(st));
}

void live_session::mount(const step& st, const mounting& m, const std::string& instruction) {
    begin(st);
    if (spec_.resume) {
        pending_mount_ = deferred_mount{m, instruction};
        pending_point_.reset();
        ctx_.end_step(st);
        return;
    }
    bench().mount(m, instruction);
    running_.reset();
    ctx_.end_step(st);
}

void live_session::excite(const step& st, const procedure::excitation_point& pt) {
    begin(st);
    if (spec_.resume) {
        pending_point_ = pt;
        ctx_.end_step(st);
        return;
    }
    bench_session& b = bench();
    if (!(b.exciting() && running_ && same_point(*running_, pt))) {
        running_.reset();
        b.excite({pt.frequency_hz, pt.acceleration_mps2, spec_.bench->ramp_s});
        running_ = pt;
    }
    ctx_.host().wait(pt.settle_s);
    ctx_.end_step(st);
}

std::optional<record_amplitudes> live_session::acquire(const step& st, const acquisition_request& a,
                                                       bool fit) {
    begin(st);
    const procedure::excitation_point& pt = a.point;
    if (spec_.resume) {
        if (const record* kept = kept_record(a)) {
            journal_.write(ctx_.host().now(), "kept " + kept->file);
            ctx_.end_step(st);
            if (!fit) return std::nullopt;
            return estimate_amplitudes(*kept, header_, estimator_);
        }
        bring_bench_to(a);
    }
    record r = bench().acquire(pt.acquire_s);
    r.mount = a.mount;
    r.mounting_index = a.mounting_index;
    r.frequency_hz = pt.frequency_hz;
    r.repeat = a.repeat;
    records_->append(r, {pt.acceleration_mps2, pt.clipped, ctx_.host().now()});
    ctx_.end_step(st);
    if (!fit) return std::nullopt;
    return estimate_amplitudes(r, header_, estimator_);
}

void live_session::ramp_down(const step& st) {
    begin(st);
    pending_point_.reset();
    bench().ramp_down();
    running_.reset();
    ctx_.end_step(st);
}

void live_session::prompt(const step& st, const std::string& text) {
    begin(st);
    journal_.write(ctx_.host().now(), "prompt " + text);
    ctx_.host().prompt(text);
    ctx_.end_step(st);
}

void live_session::log(bool warning, const std::string& text) {
    journal_.write(ctx_.host().now(), (warning ? "warning: " : "info: ") + text);
    if (warning)
        ctx_.host().log_warning(text);
    else
        ctx_.host().log_info(text);
}

double live_session::bench_time() const { return ctx_.host().now(); }

bool live_session::exciting() const { return bench_ && bench_->exciting(); }

calibration_result live_session::analyze(const analysis_request& r, std::span<const step> steps) {
    if (!steps.empty()) begin(steps.front());
    if (bus_.info().finished_utc.empty()) bus_.info().finished_utc = utc_now_iso();
    calibration_result result;
    try {
        result = analyze_run(plugins_, r);
    } catch (...) {
        analysis_failed_ = true;  // a partial result would meet the same failure
        throw;
    }
    for (std::size_t i = 1; i < steps.size(); ++i) begin(steps[i]);
    // Each report writes its file; one that cannot must fail the run (after the others wrote).
    const std::size_t before = bus_.failures().size();
    bus_.result(result);
    take_report_failures(before);
    journal_.write(ctx_.host().now(), std::string("verdict ") + to_string(result.outcome));
    result_ = result;
    return result;
}

void live_session::take_report_failures(std::size_t from) {
    for (std::size_t i = from; i < bus_.failures().size(); ++i) {
        report_failures_.push_back(bus_.failures()[i]);
        journal_.write(ctx_.host().now(), report_failures_.back());
    }
}

std::optional<calibration_result> live_session::partial_result(const std::string& status) {
    const std::size_t n = records();
    const std::string stopped = "the run " + std::string(status == "aborted" ? "was aborted" : "failed");
    const std::string no_certificate =
        "; no report writes a certificate for a run that did not complete";
    if (!partial_request_ || analysis_failed_ || n == 0) {
        end_note_ = stopped + ": no partial result (" +
                    (n == 0                ? std::string("no record was acquired")
                     : analysis_failed_    ? std::string("its analysis failed")
                                           : std::string("nothing to analyse it with")) +
                    ")" + no_certificate;
        return std::nullopt;
    }
    analysis_request r = *partial_request_;
    r.limits = {};  // a partial result has no verdict
    try {
        calibration_result partial = analyze_run(plugins_, r);
        partial.notes.push_back("partial: analysed from the " + std::to_string(n) +
                                " record(s) acquired before " + stopped +
                                "; no limits applied, no verdict");
        end_note_ = stopped + ": the reports got a partial result analysed from " +
                    std::to_string(n) + " record(s)" + no_certificate;
        return partial;
    } catch (const std::exception& e) {
        end_note_ = stopped + ": no partial result (" + e.what() + ")" + no_certificate;
        return std::nullopt;
    }
}

void live_session::end_run(const std::string& status, const std::string& reason) noexcept {
    if (bus_.ended()) return;
    try {
        if (bus_.info().finished_utc.empty()) bus_.info().finished_utc = utc_now_iso();
        run_end e;
        e.status = status;
        e.reason = reason;
        e.outcome = status == "completed" && result_ ? result_->outcome : verdict::not_set;
        std::optional<calibration_result> partial;
        if (status != "completed") partial = partial_result(status);
        if (partial) e.partial = &*partial;
        const std::size_t before = bus_.failures().size();
        bus_.end(e);
        take_report_failures(before);
        journal_.write(ctx_.host().now(), "end " + status + (reason.empty() ? "" : ": " + reason));
        if (!end_note_.empty()) journal_.write(ctx_.host().now(), end_note_);
    } catch (const std::exception& e) {
        report_failures_.push_back(std::string("reports: the run's end: ") + e.what());
    }
}

void live_session::add_report(const procedure::report_spec& r) {
    const std::size_t before = bus_.failures().size();
    try {
        bus_.add(plugins_, with_bench_lab(r, *spec_.bench));
    } catch (const std::exception& e) {
        ctx_.err() << "warning: report " << r.format << ": " << e.what() << '\n';
    }
    take_report_failures(before);
}

}  // namespace triaxcal::sequencer
