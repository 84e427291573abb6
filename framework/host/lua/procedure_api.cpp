// The procedure API: registration, running the script, procedure{...}, where a call comes from
// and how calls are refused. The DUTs and their analysis are in dut_api.cpp, the bench steps in
// step_api.cpp, the tables in api_tables.cpp.
#include "lua/procedure_api.hpp"

#include <algorithm>

#include "lua/procedure_args.hpp"
#include "lua/procedure_state.hpp"
#include "procedure/loader.hpp"
#include "procedure/metadata_reader.hpp"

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
    // A SIGINT or SIGTERM ends the script whatever it is doing, not only when it next calls
    // the host: then the run's exit path brings the bench to its safe state.
    box_.lua().set_interrupt([]() -> std::exception_ptr {
        if (!sequencer::interrupt_flag().load()) return nullptr;
        return std::make_exception_ptr(aborted("interrupted by signal"));
    });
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
    // A report that needs a lab file gets one before anything moves, as a YAML procedure's.
    if (diags.empty()) sequencer::check_report_labs(plugins_, meta_.reports, bench_, diags, &at);
    if (!diags.empty()) throw validation_error(diags);
    // Before anything moves: a second batch into the same directory (or a directory holding other
    // files) is refused here, as a single run's own directory is by its session.
    if (!plan_mode() && duts_.size() > 1)
        batch_dir_.emplace(sequencer::run_directory::claim_new(settings_.out_dir));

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

}  // namespace triaxcal::lua
