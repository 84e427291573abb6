#include "cli/lua_commands.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/command_specs.hpp"
#include "cli/lab_commands.hpp"
#include "cli/summary.hpp"
#include "cli/traceability_guard.hpp"
#include "lua/procedure_runner.hpp"
#include "sequencer/resume_inputs.hpp"
#include "triaxcal/error.hpp"

namespace triaxcal::cli {

namespace fs = std::filesystem;

namespace {

lua::procedure_request request_of(const arguments& a) {
    lua::procedure_request r;
    r.script = a.positional.at(0);
    r.bench_override = a.option("bench");
    r.dut_overrides = a.all("dut");
    for (const auto& s : a.all("set")) {
        const auto eq = s.find('=');  // the parser checked NAME=VALUE
        r.settings.emplace_back(s.substr(0, eq), s.substr(eq + 1));
    }
    r.resource_limits.instruction_budget =
        a.number("instruction-budget", r.resource_limits.instruction_budget);
    // The parser bounds --memory-limit-mb (1 TiB), so the byte count cannot wrap.
    r.resource_limits.memory_limit = static_cast<std::size_t>(
        a.number("memory-limit-mb", r.resource_limits.memory_limit >> 20) << 20);
    r.library_directory = lua::default_library_directory();
    return r;
}

std::string dut_list(const lua::procedure_plan& p) {
    if (p.duts.size() == 1) return "DUT " + p.duts.front().dut.id;
    std::string s = std::to_string(p.duts.size()) + " DUTs";
    for (std::size_t i = 0; i < p.duts.size(); ++i) s += (i ? ", " : ": ") + p.duts[i].dut.id;
    return s;
}

void print_notes(const lua::procedure_plan& p, std::ostream& out) {
    for (const auto& n : p.notes) out << "  note: " << n << '\n';
    for (const auto& w : p.warnings) out << "  warning: " << w << '\n';
}

}  // namespace

bool is_lua_procedure(const std::string& file) { return fs::path(file).extension() == ".lua"; }

void refuse_lua_options(const arguments& a) {
    for (const auto& o : specs::lua_only())
        if (!a.all(o.name).empty())
            throw usage_error("--" + o.name + " applies to Lua procedures (.lua) only");
}

int validate_lua(const arguments& a, std::ostream& out, std::ostream&) {
    registry::plugin_registry plugins(registry::plugin_registry::default_search_path());
    const lua::procedure_plan p = lua::plan_procedure(plugins, request_of(a));
    const auto trace = guard_references(p.bench, a.option("db"), "", guard_mode::validate);
    const std::string file = a.positional.at(0);
    out << file << ": valid procedure \"" << p.meta.name << "\" (method " << p.meta.method
        << ", bench " << p.bench.id << ", " << dut_list(p) << ")\n  " << p.mounting_count()
        << " mountings, " << p.point_count() << " excitation points, " << p.step_count()
        << " steps, " << p.bench_time_s() << " s of bench time\n";
    print_notes(p, out);
    for (const auto& n : trace.notes) out << "  note: " << n << '\n';
    int index = 0;
    const int total = p.step_count();
    for (const auto& d : p.duts)
        for (const auto& st : d.steps.steps) {
            char head[64];
            std::snprintf(head, sizeof head, "  [%3d/%d] %-9s ", ++index, total,
                          sequencer::to_string(st.kind));
            out << head << st.label;
            if (st.where.line > 0) out << "  (" << st.where.str() << ")";
            out << '\n';
        }
    return sequencer::exit_pass;
}

int run_lua(const arguments& a, std::istream& in, std::ostream& out, std::ostream& err) {
    registry::plugin_registry plugins(registry::plugin_registry::default_search_path());
    const lua::procedure_request r = request_of(a);
    const std::string reason = override_reason(a);  // an empty one is refused first
    // Plan mode first: nothing moves, nothing is created, unless every step is within limits.
    const lua::procedure_plan p = lua::plan_procedure(plugins, r);
    // The traceability guard, before anything moves (docs/lab-store.md).
    const traceability_outcome trace =
        guard_references(p.bench, a.option("db"), reason, guard_mode::run);
    sequencer::run_settings s;
    s.traceability = trace.record;
    s.override_note = trace.override_note;
    const std::string first_dut = p.duts.empty() ? "batch" : p.duts.front().dut.id;
    s.out_dir = a.option("out").empty()
                    ? sequencer::default_out_dir(p.duts.size() == 1 ? first_dut : "batch")
                    : fs::path(a.option("out"));
    s.seed = a.number("seed", 1);
    s.console.assume_yes = a.flag("yes");
    s.console.realtime = a.flag("realtime");
    s.console.quiet = a.flag("quiet");
    s.monte_carlo = a.flag("monte-carlo");
    if (&in == &std::cin) s.console.input_fd = 0;
    out << "triaxcal " << TRIAXCAL_VERSION << ": " << p.meta.name << "\n  method " << p.meta.method
        << ", bench " << p.bench.id << ", " << dut_list(p) << ", seed " << s.seed << "\n  "
        << p.step_count() << " steps, " << p.bench_time_s() << " s of bench time (planned), output "
        << s.out_dir.string() << '\n';
    print_notes(p, out);
    for (const auto& n : trace.notes) out << "  note: " << n << '\n';
    const lua::procedure_outcome outcome = lua::run_procedure(plugins, r, p, s, in, out, err);
    for (const auto& d : outcome.duts) {
        if (!d.result) continue;
        print_summary(*d.result, out);
        if (d.report_failures.empty())
            out << "results: " << (d.out_dir / "results.json").string() << '\n';
    }
    if (outcome.duts.size() > 1) {
        out << "\nbatch: " << outcome.duts.size() << " DUTs\n";
        for (const auto& d : outcome.duts)
            out << "  " << d.dut_id << "  "
                << (d.result ? to_string(d.result->outcome) : "not analyzed") << "  "
                << d.out_dir.string() << '\n';
    }
    const fs::path kept = outcome.records_dir.empty() ? s.out_dir : outcome.records_dir;
    if (!outcome.bench_safe) {
        err << outcome.message << '\n';
        err << "DANGER: the bench may NOT be in its safe state: " << outcome.unsafe_reason
            << "; make the bench safe by hand before anyone approaches it; " << outcome.records
            << " record(s) kept in " << kept.string() << '\n';
    } else if (!outcome.message.empty()) {
        err << outcome.message << '\n';
        err << "bench left in its safe state; " << outcome.records << " record(s) kept in "
            << kept.string() << '\n';
    }
    sequencer::print_partial(outcome.end_note, kept, err);
    // Each DUT that finished records its calibration when it is a registered asset, as a YAML
    // run does (cli/lab_commands.cpp); a store that was asked for and cannot record is an error.
    int code = outcome.code;
    for (const auto& d : outcome.duts) code = record_finished_run(a, d.out_dir, code, out, err);
    return code;
}

}  // namespace triaxcal::cli
