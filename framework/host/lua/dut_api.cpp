// The DUTs of a run (use_dut, the start and end of each DUT's session), the analysis of its
// records (analyze) and what goes with it: reports, limits and the log.
#include <algorithm>

#include "lua/procedure_args.hpp"
#include "lua/procedure_state.hpp"
#include "procedure/metadata_reader.hpp"
#include "procedure/mounting_reader.hpp"  // check_mounting_requirements
#include "sequencer/analysis.hpp"

namespace triaxcal::lua {

namespace {

std::string text_of(const value& v) {
    if (std::holds_alternative<std::monostate>(v)) return "nil";
    if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
    if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
    if (const double* d = std::get_if<double>(&v)) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.14g", *d);
        return buf;
    }
    if (const auto* s = std::get_if<std::string>(&v)) return *s;
    return "<" + std::get<handle>(v).type + ">";
}

}  // namespace

std::vector<value> procedure_api::use_dut(const arguments& a) {
    const source_location at = where(a);
    require_declared("use_dut", at);
    if (!a.main_thread())
        refuse_call(at, "use_dut", "must be called from the script itself, not a coroutine");
    const std::int64_t i = a.integer(1);
    if (i < 1 || i > static_cast<std::int64_t>(duts_.size()))
        refuse_call(at, "use_dut",
                    "expected a DUT number in [1, " + std::to_string(duts_.size()) + "], got " +
                        std::to_string(i));
    const auto index = static_cast<std::size_t>(i - 1);
    if (!current_ || current_->index != index) {
        end_dut();
        begin_dut(index, at);
    }
    return {dut_table(duts_[index], dut_files_[index], index)};
}

void procedure_api::begin_dut(std::size_t index, const source_location& at) {
    auto d = std::make_unique<dut_state>();
    d->index = index;
    d->dut = &duts_[index];
    d->begun_at = at;
    d->limits = request_.limits_override ? *request_.limits_override : meta_.limits;
    d->reports = request_.reports_override ? *request_.reports_override : meta_.reports;
    const bool batch = duts_.size() > 1;
    if (plan_mode()) {
        const auto daq = bench_.roles.find("daq");
        d->plan = std::make_unique<sequencer::plan_session>(
            *d->dut, daq == bench_.roles.end()
                         ? 0.0
                         : daq->second.settings.number_or("sample_rate_hz", 0.0));
        d->session = d->plan.get();
    } else {
        char prefix[16];
        std::snprintf(prefix, sizeof prefix, "%02zu-", index + 1);
        d->out_dir = batch ? settings_.out_dir / (prefix + d->dut->id) : settings_.out_dir;
        sequencer::require_fresh_output(d->out_dir);
        sequencer::session_spec spec;
        spec.procedure_file = meta_.file;
        spec.method = meta_.method;
        spec.method_parameters = meta_.method_parameters;
        spec.reports = d->reports;
        spec.bench = &bench_;
        spec.dut = d->dut;
        spec.out_dir = d->out_dir;
        spec.seed = settings_.seed;
        spec.dut_file = dut_files_[index];  // copied into the record set with the script
        spec.traceability = settings_.traceability;
        if (!settings_.override_note.empty()) d->notes.push_back(settings_.override_note);
        d->live = std::make_unique<sequencer::live_session>(plugins_, *live_, std::move(spec));
        d->session = d->live.get();
        d->live->set_partial_analysis(
            {d->out_dir, meta_.method, meta_.method_parameters, {}, d->dut->nominal_sensitivity,
             d->notes,
             sequencer::bench_uncertainty(
                 bench_, settings_.monte_carlo || meta_.uncertainty.monte_carlo, settings_.seed)});
    }
    current_ = std::move(d);
    dut_state& s = *current_;
    if (batch) {
        const std::string text = "DUT " + std::to_string(index + 1) + "/" +
                                 std::to_string(duts_.size()) + ": put " + s.dut->id + " (" +
                                 s.dut->model + ") on the fixture";
        sequencer::step st = sequencer::prompt_step(text);
        st.where = at;
        s.session->prompt(st, text);
    }
    if (s.live) s.live->open();
    state& L = box_.lua();
    L.set_global("dut", dut_table(*s.dut, dut_files_[index], index));
    box_.protect_global("dut");
}

void procedure_api::end_dut() {
    if (!current_) return;
    dut_state& d = *current_;
    if (!d.analyzed) analyze_dut(d, meta_.method, d.begun_at);
    ramp_down_if_moving(d, d.begun_at, false);
    if (d.live) {
        d.live->close();
        d.live->end_run("completed", "");
        outcomes_.push_back(
            {d.dut->id, d.out_dir, d.live->records(), d.result, d.live->report_failures()});
    } else {
        plans_.push_back({*d.dut, d.plan->take_steps(), d.mountings.size()});
    }
    current_.reset();
}

calibration_result procedure_api::analyze_dut(dut_state& d, const std::string& method,
                                          const source_location& at) {
    ramp_down_if_moving(d, at, false);
    const registry::manifest* manifest = plugins_.find(method, "method");
    if (!manifest) {
        const std::string s = plugins_.suggest(method, "method");
        refuse_call(at, "analyze",
                    "no method plugin \"" + method + "\"" +
                        (s.empty() ? std::string() : "; did you mean \"" + s + "\"?"));
    }
    const parameter_map params = method == meta_.method
                                     ? meta_.method_parameters
                                     : sequencer::method_parameters(plugins_, method, {});
    std::vector<sequencer::step> steps{sequencer::analyze_step(method)};
    for (const auto& r : d.reports) steps.push_back(sequencer::report_step(r.format));
    for (auto& st : steps) st.where = at;
    d.analyzed = true;
    if (d.plan) {
        for (const auto& st : steps) d.plan->note_step(st);
        if (d.acquisitions == 0)
            refuse(
                {at, "analyze", "no acquire{...} for DUT " + d.dut->id + ": nothing to analyze"});
        // The mountings against what the method needs, as the YAML loader checks them.
        procedure::procedure p;
        p.mountings = d.mountings;
        p.mounting_where = d.mounting_where;
        std::vector<diagnostic> diags;
        yaml_check::checker c(request_.script.string(), diags);
        procedure::check_mounting_requirements(c, {YAML::Node(), YAML::Node(), "mountings"},
                                               *manifest, p);
        for (auto& dg : diags) {
            if (dg.where.line <= 0) dg.where = at;
            refuse(std::move(dg));
        }
        return {};
    }
    d.live->close();
    const sequencer::analysis_request r{
        d.out_dir,
        method,
        params,
        d.limits,
        d.dut->nominal_sensitivity,
        d.notes,
        sequencer::bench_uncertainty(bench_, settings_.monte_carlo || meta_.uncertainty.monte_carlo,
                                     settings_.seed)};
    d.result = d.live->analyze(r, steps);
    return *d.result;
}

std::vector<value> procedure_api::analyze(const arguments& a) {
    const source_location at = where(a);
    dut_state& d = current("analyze", at);
    const std::string method = a.is_nil(1) ? meta_.method : a.string(1);
    const calibration_result r = analyze_dut(d, method, at);
    return {result_table(d.plan ? nullptr : &r, method, d.dut->id, d.dut->nominal_sensitivity)};
}

std::vector<value> procedure_api::report(const arguments& a) {
    const source_location at = where(a);
    require_declared("report", at);
    procedure::procedure p;
    YAML::Node spec(YAML::NodeType::Map);
    spec["format"] = to_yaml(a.get(1));
    if (!a.is_nil(2)) spec["settings"] = to_yaml(a.table(2));
    YAML::Node list(YAML::NodeType::Sequence);
    list.push_back(spec);
    YAML::Node root(YAML::NodeType::Map);
    root["reports"] = list;
    std::vector<diagnostic> diags;
    yaml_check::checker c(request_.script.string(), diags);
    yaml_check::map_view m(c, {YAML::Node(), root, ""}, {"reports"});
    procedure::read_reports(c, m, plugins_, p);
    relocate(diags, 0, at);
    if (!diags.empty()) throw validation_error(diags);
    if (request_.reports_override) return {};  // a campaign's reports stand
    const procedure::report_spec& r = p.reports.front();  // the named one (json is added after)
    const auto named = [&](const std::vector<procedure::report_spec>& list) {
        return std::any_of(list.begin(), list.end(),
                           [&](const auto& x) { return x.format == r.format; });
    };
    if (!named(meta_.reports)) meta_.reports.push_back(r);
    if (current_ && !named(current_->reports)) {
        current_->reports.push_back(r);
        if (current_->live) current_->live->add_report(r);
    }
    return {};
}

std::vector<value> procedure_api::set_limits(const arguments& a) {
    const source_location at = where(a);
    require_declared("limits", at);
    procedure::limits_spec l;
    std::vector<diagnostic> diags;
    yaml_check::checker c(request_.script.string(), diags);
    procedure::read_limits(c, {YAML::Node(), to_yaml(a.table(1)), "limits"}, l);
    relocate(diags, 0, at);
    if (!diags.empty()) throw validation_error(diags);
    if (request_.limits_override) return {};  // a campaign's limits stand
    meta_.limits = l;
    if (current_) current_->limits = l;
    return {};
}

std::vector<value> procedure_api::log(const arguments& a, bool warning) {
    std::string text;
    for (int i = 1; i <= a.size(); ++i) text += (i > 1 ? "\t" : "") + text_of(a.get(i));
    if (current_)
        current_->session->log(warning, text);
    else if (live_ && warning)
        live_->host().log_warning(text);
    else if (live_)
        live_->host().log_info(text);
    if (warning && plan_mode()) warnings_.push_back(text);
    return {};
}

}  // namespace triaxcal::lua
