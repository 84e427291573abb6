// The procedure API: registration, procedure{...}, the batch of DUTs, analyze(), report(),
// limits{...} and log. The bench steps are in step_api.cpp, the tables in api_tables.cpp.
#include "lua/procedure_api.hpp"

#include <algorithm>

#include "lua/procedure_args.hpp"
#include "lua/procedure_state.hpp"
#include "procedure/loader.hpp"
#include "procedure/metadata_reader.hpp"
#include "procedure/mounting_reader.hpp"
#include "procedure/plugin_lookup.hpp"
#include "sequencer/analysis.hpp"

namespace triaxcal::lua {

namespace fs = std::filesystem;

namespace {

/// Faults the host must act on at once end the script for good (see set_fatal_exceptions);
/// a refused argument, a failed analysis or a script's own error can be caught by pcall.
bool is_fatal(const std::exception_ptr& e) {
    try {
        std::rethrow_exception(e);
    } catch (const validation_error&) {
        return false;
    } catch (const analysis_error&) {
        return false;
    } catch (const aborted&) {
        return true;
    } catch (const instrument_error&) {
        return true;
    } catch (const plugin_error&) {
        return true;
    } catch (const error&) {
        return false;
    } catch (...) {
        return true;  // anything else (a file the record set cannot write, …) is a host fault
    }
}

sandbox_options options_for(const procedure_request& r,
                            std::function<void(const std::string&)> print) {
    sandbox_options o;
    o.resource_limits = r.resource_limits;
    o.library_directory = r.library_directory;
    o.print = std::move(print);
    return o;
}

[[noreturn]] void refuse_call(const source_location& at, const std::string& path,
                              const std::string& message) {
    throw validation_error({{at, path, message}});
}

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

procedure_api::procedure_api(registry::plugin_registry& plugins, const procedure_request& request)
    : plugins_(plugins),
      request_(request),
      script_(request.script.string()),
      box_(options_for(request, [](const std::string&) {})) {
    register_api();
}

procedure_api::procedure_api(registry::plugin_registry& plugins, const procedure_request& request,
                             sequencer::run_context& ctx, const sequencer::run_settings& settings)
    : plugins_(plugins),
      request_(request),
      script_(request.script.string()),
      live_(&ctx),
      settings_(settings),
      box_(options_for(request, [&ctx](const std::string& line) { ctx.out() << line << '\n'; })) {
    register_api();
}

procedure_api::~procedure_api() { close(); }

void procedure_api::register_api() {
    state& L = box_.lua();
    L.set_fatal_exceptions(is_fatal);
    const auto bind = [this](auto member) {
        return [this, member](const arguments& a) { return (this->*member)(a); };
    };
    L.set_function("procedure", bind(&procedure_api::declare));
    L.set_function("use_dut", bind(&procedure_api::use_dut));
    L.set_function("mount", bind(&procedure_api::mount));
    L.set_function("excite", bind(&procedure_api::excite));
    L.set_function("acquire", bind(&procedure_api::acquire));
    L.set_function("ramp_down", bind(&procedure_api::ramp_down));
    L.set_function("prompt", bind(&procedure_api::prompt));
    L.set_function("analyze", bind(&procedure_api::analyze));
    L.set_function("report", bind(&procedure_api::report));
    L.set_function("limits", bind(&procedure_api::set_limits));
    L.set_function("bench_time", [this](const arguments&) -> std::vector<value> {
        return {current_ ? current_->session->bench_time() : 0.0};
    });
    L.set_function("log", "info", [this](const arguments& a) { return log(a, false); });
    L.set_function("log", "warn", [this](const arguments& a) { return log(a, true); });
    box_.protect_global("log");
    L.set_global("run_mode", std::string(plan_mode() ? "plan" : "bench"));
    L.set_global("params", params_table(request_.settings));
    box_.protect_global("params");
}

namespace {

/// A script error as plan mode lists it: the diagnostics of a refused call (already located),
/// or the error at its line; the traceback goes with the last one.
std::vector<diagnostic> diagnostics_of(const script_error& e) {
    std::vector<diagnostic> out;
    try {
        if (e.cause()) std::rethrow_exception(e.cause());
    } catch (const validation_error& v) {
        out = v.diagnostics();
    } catch (...) {
    }
    if (out.empty()) out.push_back({{e.file(), e.line(), 0}, "", e.message()});
    if (!e.traceback().empty()) out.back().message += "\n" + e.traceback();
    return out;
}

}  // namespace

void procedure_api::run() {
    std::vector<diagnostic> stopped;
    try {
        box_.run_file(request_.script);
        if (!declared_)
            refuse_call({request_.script.string(), 0, 0}, "",
                        "the script never calls procedure{...}");
        end_dut();
    } catch (const script_error& e) {
        if (!plan_mode()) throw;
        stopped = diagnostics_of(e);
    } catch (const validation_error& e) {
        if (!plan_mode()) throw;
        stopped = e.diagnostics();
    }
    if (!plan_mode()) return;
    // Plan mode reports everything it found, what stopped the script last.
    std::vector<diagnostic> all = diagnostics_;
    all.insert(all.end(), stopped.begin(), stopped.end());
    if (!all.empty()) throw validation_error(all);
}

void procedure_api::close() noexcept {
    if (current_ && current_->live) current_->live->close();
}

sequencer::live_session* procedure_api::current_session() {
    return current_ ? current_->live.get() : nullptr;
}

source_location procedure_api::where(const arguments& a) const {
    frame f = a.caller_in(script_);
    if (f.line == 0) return {script_, 0, 0};
    return {std::move(f.file), f.line, 0};
}

void procedure_api::require_declared(const char* function, const source_location& at) const {
    if (!declared_)
        throw validation_error({{at, function, std::string("call procedure{...} first")}});
}

procedure_api::dut_state& procedure_api::current(const char* function, const source_location& at) {
    require_declared(function, at);
    if (!current_)
        throw validation_error(
            {{at, function,
              "this procedure calibrates a batch of " + std::to_string(duts_.size()) +
                  " DUTs: call use_dut(i) first"}});
    return *current_;
}

void procedure_api::refuse(diagnostic d) {
    if (!plan_mode()) throw validation_error({std::move(d)});
    for (const auto& seen : diagnostics_)
        if (seen.where.file == d.where.file && seen.where.line == d.where.line &&
            seen.message == d.message)
            return;  // a loop asks again: say it once
    diagnostics_.push_back(std::move(d));
}

std::vector<value> procedure_api::declare(const arguments& a) {
    const source_location at = where(a);
    if (declared_)
        refuse_call(at, "procedure",
                    "given twice (first at line " + std::to_string(declared_at_.line) + ")");
    if (!a.main_thread())
        refuse_call(at, "procedure", "must be called from the script itself, not a coroutine");
    const YAML::Node node = to_yaml(a.table(1));
    const std::string script = request_.script.string();
    std::vector<diagnostic> diags;
    yaml_check::checker c(script, diags);
    const yaml_check::field root{YAML::Node(), node, "procedure"};
    yaml_check::map_view m(c, root,
                           {"name", "method", "method_parameters", "bench", "dut", "duts",
                            "reports", "limits", "on_limit", "uncertainty"});
    meta_.file = script;
    if (const auto name = m.require("name")) {
        meta_.name = c.string(*name).value_or("");
        if (name->value.IsScalar() && meta_.name.empty()) c.report(*name, "must not be empty");
    }
    procedure::read_method(c, m, plugins_, meta_, method_);
    const fs::path base_dir = request_.script.parent_path();
    if (const auto b = m.get("bench"))
        meta_.bench_file = procedure::read_relative_file(c, *b, base_dir);
    const auto one = m.get("dut");
    const auto many = m.get("duts");
    if (one && many) c.report(*many, "give either dut or duts, not both");
    if (one) dut_files_.push_back(procedure::read_relative_file(c, *one, base_dir));
    if (many && !one)
        for (const auto& item : c.elements(*many))
            dut_files_.push_back(procedure::read_relative_file(c, item, base_dir));
    procedure::read_reports(c, m, plugins_, meta_);
    if (const auto l = m.get("limits")) procedure::read_limits(c, *l, meta_.limits);
    if (const auto u = m.get("uncertainty")) procedure::read_uncertainty(c, *u, meta_.uncertainty);
    if (const auto o = m.get("on_limit"))
        clip_by_default_ = c.choice(*o, {"refuse", "clip"}).value_or("refuse") == "clip";
    relocate(diags, 0, at);

    const std::string bench_file =
        !request_.bench_override.empty() ? request_.bench_override : meta_.bench_file;
    if (bench_file.empty())
        diags.push_back({at, "procedure.bench", "no bench file: name one with bench = or --bench"});
    if (!request_.dut_overrides.empty()) dut_files_ = request_.dut_overrides;
    if (dut_files_.empty())
        diags.push_back({at, "procedure.dut", "no DUT file: name one with dut =, duts = or --dut"});
    if (!bench_file.empty() && diags.empty()) {
        try {
            bench_ = procedure::load_bench(bench_file, plugins_);
        } catch (const validation_error& e) {
            diags.insert(diags.end(), e.diagnostics().begin(), e.diagnostics().end());
        }
    }
    for (const auto& file : dut_files_) {
        if (file.empty()) continue;
        try {
            duts_.push_back(procedure::load_dut(file));
        } catch (const validation_error& e) {
            diags.insert(diags.end(), e.diagnostics().begin(), e.diagnostics().end());
        }
    }
    if (!diags.empty()) throw validation_error(diags);

    declared_ = true;
    declared_at_ = at;
    state& L = box_.lua();
    L.set_global("bench", bench_table(bench_));
    box_.protect_global("bench");
    table batch;
    for (std::size_t i = 0; i < duts_.size(); ++i)
        batch.items.emplace_back(dut_table(duts_[i], dut_files_[i], i));
    L.set_global("batch", make_table(std::move(batch)));
    box_.protect_global("batch");
    if (duts_.size() == 1) begin_dut(0, at);
    return {};
}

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
    d->limits = meta_.limits;
    d->reports = meta_.reports;
    const bool batch = duts_.size() > 1;
    if (plan_mode()) {
        d->plan = std::make_unique<sequencer::plan_session>(*d->dut);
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
        d->live = std::make_unique<sequencer::live_session>(plugins_, *live_, std::move(spec));
        d->session = d->live.get();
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
    if (!d.analysed) analyse(d, meta_.method, d.begun_at);
    ramp_down_if_moving(d, d.begun_at, false);
    if (d.live) {
        d.live->close();
        outcomes_.push_back({d.dut->id, d.out_dir, d.live->records(), d.result});
    } else {
        plans_.push_back({*d.dut, d.plan->take_steps(), d.mountings.size()});
    }
    current_.reset();
}

calibration_result procedure_api::analyse(dut_state& d, const std::string& method,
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
    d.analysed = true;
    if (d.plan) {
        for (const auto& st : steps) d.plan->note_step(st);
        if (d.acquisitions == 0)
            refuse(
                {at, "analyze", "no acquire{...} for DUT " + d.dut->id + ": nothing to analyse"});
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
    d.result = d.live->analyse(r, steps);
    return *d.result;
}

std::vector<value> procedure_api::analyze(const arguments& a) {
    const source_location at = where(a);
    dut_state& d = current("analyze", at);
    const std::string method = a.is_nil(1) ? meta_.method : a.string(1);
    const calibration_result r = analyse(d, method, at);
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
