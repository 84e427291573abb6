#include "cli/commands.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>

#include "budget/budget_file.hpp"
#include "cli/arguments.hpp"
#include "cli/campaign_commands.hpp"
#include "cli/command_specs.hpp"
#include "cli/lab_commands.hpp"
#include "cli/lua_commands.hpp"
#include "cli/schedule_commands.hpp"
#include "cli/summary.hpp"
#include "cli/traceability_guard.hpp"
#include "triaxcal/yaml_check.hpp"
#include "procedure/loader.hpp"
#include "recordset/recordset_io.hpp"
#include "registry/listing.hpp"
#include "registry/registry.hpp"
#include "sequencer/analysis.hpp"
#include "sequencer/offline_analysis.hpp"
#include "sequencer/report_runs.hpp"
#include "sequencer/resume_inputs.hpp"
#include "sequencer/run.hpp"
#include "triaxcal/error.hpp"

namespace triaxcal::cli {

namespace fs = std::filesystem;
using sequencer::exit_code;

namespace {

constexpr const char* usage_text = R"(usage: triaxcal <command> [options]

commands:
  run PROCEDURE [--bench FILE] [--dut FILE] [--out DIR] [--seed N] [--yes] [--realtime] [--quiet]
      [--monte-carlo] [--db PATH|URL] [--override REASON]
      run a calibration procedure on the bench; writes the record set and the reports to DIR
      (refused when a reference instrument fails the traceability guard, unless --override)
  run --resume DIR [--bench FILE] [--dut FILE] [--yes] [--realtime] [--quiet] [--monte-carlo]
      finish an interrupted run: the acquisitions not in DIR's record set, then the analysis
  validate FILE [--bench FILE] [--dut FILE]
      check a procedure (with its bench and DUT), a bench, a DUT or a budget file; nothing moves
      (a Lua procedure, *.lua, is run in plan mode and its steps listed; run and validate of
      one also take --dut FILE... for a batch, --set NAME=VALUE, --instruction-budget N and
      --memory-limit-mb N)
  analyze DIR [--method ID] [--out DIR2] [--param NAME=VALUE]... [--report ID]...
          [--budget FILE] [--monte-carlo] [--seed N]
      analyze a record set offline (budget: the bench's, unless given)
  budget FILE --method ID [--format table|json]
      print a bench's uncertainty budget for a method (docs/uncertainty.md)
  compare RESULTS RESULTS... [--format table|json]
      normalised errors E_n between results.json files, per axis and frequency
  report DIR... --format ID[,ID...] [--lab FILE] [--out DIR2]
      render reports (json, csv, dcc, …) of existing runs; several DIRs: runs of one DUT together
  plugins
      list the plugins found (id, kind, version, path)
  version
      print the version
  asset add ID --serial S --model M --kind dut|reference --manufacturer M --owner O --location L
        [--interval-days N] | asset list [--all] [--format json] | asset show ID | asset import FILE.csv
        | asset retire ID [--reason TEXT]
      the lab's assets in the store (--db PATH|URL, default $TRIAXCAL_DB or the user's lab.db)
  history ASSET [--format table|json]
      an asset's main sensitivities over time with U, and their drift per year
  db migrate | db status | db record RUN_DIR [--state as-found|as-left]
      the lab store's schema, and recording a finished run's calibration
  campaign run FILE [--out DIR] [--seed N] [--yes] | campaign resume ID [--yes] | campaign list
        | campaign show ID [--format json]
      qualification campaigns: each DUT in turn, recorded in the store, and a summary
  due [--within 30d|12w] [--format table|json]
      the assets due or overdue for recalibration, their last result and what set the date
  schedule run FILE [--within 30d] [--yes] | scheduler FILE [--check-every 1h] [--yes]
      calibrate, as a campaign, the assets of a campaign file that are due (once, or as they fall due)

exit codes: 0 pass (or conditional pass, inconclusive, or no limits), 1 fail or conditional fail, 2 invalid input or command line, 3 aborted, 4 error,
  5 error and the bench may NOT be in its safe state
`triaxcal COMMAND --help` (or `triaxcal help COMMAND`) prints a command's options.
)";

/// The `format:` of a YAML file, "" when it has none or does not parse.
std::string format_of(const std::string& file) {
    try {
        const YAML::Node n = YAML::LoadFile(file);
        if (n.IsMap() && n["format"].IsScalar()) return n["format"].Scalar();
    } catch (const YAML::Exception&) {
    }
    return "";
}

void print_diagnostics(const validation_error& e, std::ostream& err) {
    for (const auto& d : e.diagnostics()) err << d.str() << '\n';
    err << e.diagnostics().size() << (e.diagnostics().size() == 1 ? " error" : " errors") << '\n';
}

}  // namespace

/// Shared handling of the errors every command can meet.
int guarded_command(std::ostream& err, const std::function<int()>& f) {
    try {
        return f();
    } catch (const usage_error& e) {
        err << "error: " << e.what() << '\n';
        return sequencer::exit_invalid;
    } catch (const validation_error& e) {
        print_diagnostics(e, err);
        return sequencer::exit_invalid;
    } catch (const aborted& e) {
        err << "aborted: " << e.what() << '\n';
        return sequencer::exit_aborted;
    } catch (const error& e) {
        err << "error: " << e.what() << '\n';
        return sequencer::exit_error;
    } catch (const std::exception& e) {
        err << "error: " << e.what() << '\n';
        return sequencer::exit_error;
    }
}

namespace {

}  // namespace

int with_arguments(const command_spec& spec, const std::vector<std::string>& args,
                   std::ostream& out, std::ostream& err,
                   const std::function<int(const arguments&)>& body) {
    parsed_command parsed;
    try {
        parsed = parse_command(spec, args);
    } catch (const usage_error& e) {
        err << "error: " << e.what() << "\n(triaxcal " << spec.name << " --help for its usage)\n";
        return sequencer::exit_invalid;
    }
    if (parsed.help) {
        out << parsed.help_text;
        return sequencer::exit_pass;
    }
    return guarded_command(err, [&] { return body(parsed.args); });
}

int run(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
    return with_arguments(specs::run(), args, out, err, [&](const arguments& a) {
        // --resume DIR: the procedure, bench, DUT and seed of the interrupted run, from its record
        // set (--bench/--dut may replace a bench or DUT file that has moved or been repaired).
        const std::string resume = a.option("resume");
        if (!resume.empty()) {
            if (!a.option("out").empty() || !a.option("seed").empty())
                throw usage_error(
                    "--resume continues DIR with the run's own seed: no --out or --seed");
            if (!a.positional.empty()) throw usage_error("run --resume DIR takes no other file");
        }
        if (resume.empty() && a.positional.size() != 1)
            throw usage_error("run needs a PROCEDURE file or --resume DIR");
        const std::string reason = override_reason(a);  // an empty one is refused first
        const sequencer::resume_source previous =
            resume.empty() ? sequencer::resume_source{} : sequencer::resume_inputs(resume);
        const std::string procedure_file =
            resume.empty() ? a.positional[0] : previous.meta.procedure;
        if (is_lua_procedure(procedure_file)) {
            if (!resume.empty())
                throw error(
                    "--resume is for YAML procedures (a Lua script decides its steps as it runs)");
            return run_lua(a, in, out, err);
        }
        refuse_lua_options(a);
        registry::plugin_registry plugins(registry::plugin_registry::default_search_path());
        std::vector<std::string> differences;
        const sequencer::run_inputs inputs =
            resume.empty() ? sequencer::load_run_inputs(plugins, procedure_file, a.option("bench"),
                                                        a.option("dut"))
                           : sequencer::load_resumed_inputs(plugins, previous, a.option("bench"),
                                                            a.option("dut"), differences);
        // The traceability guard, before anything moves (docs/lab-store.md).
        const traceability_outcome trace =
            guard_references(inputs.bench, a.option("db"), reason, guard_mode::run);
        sequencer::run_settings s;
        s.traceability = trace.record;
        s.override_note = trace.override_note;
        s.resume = !resume.empty();
        s.out_dir = s.resume ? fs::path(resume)
                    : a.option("out").empty() ? sequencer::default_out_dir(inputs.dut.id)
                                              : fs::path(a.option("out"));
        s.seed = s.resume ? previous.meta.seed : a.number("seed", 1);
        s.console.assume_yes = a.flag("yes");
        s.console.realtime = a.flag("realtime");
        s.console.quiet = a.flag("quiet");
        s.monte_carlo = a.flag("monte-carlo");
        if (&in == &std::cin) s.console.input_fd = 0;
        out << "triaxcal " << TRIAXCAL_VERSION << ": " << inputs.proc.name << "\n  method "
            << inputs.proc.method << ", bench " << inputs.bench.id << ", DUT " << inputs.dut.id
            << ", seed " << s.seed << "\n  " << inputs.steps.steps.size() << " steps, "
            << inputs.steps.total_bench_time_s() << " s of bench time, output " << s.out_dir.string()
            << '\n';
        for (const auto& n : inputs.notes) out << "  note: " << n << '\n';
        for (const auto& d : differences) out << "  note: " << d << '\n';
        for (const auto& n : trace.notes) out << "  note: " << n << '\n';
        const auto outcome = sequencer::execute_run(plugins, inputs, s, in, out, err);
        if (outcome.result) print_summary(*outcome.result, out);
        sequencer::print_run_end(outcome, s.out_dir, out, err);
        // The lab store records the finished run's calibration (cli/lab_commands.cpp).
        return record_finished_run(a, s.out_dir, outcome.code, out, err);
    });
}

int validate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    return with_arguments(specs::validate(), args, out, err, [&](const arguments& a) {
        const std::string& file = a.positional[0];
        if (is_lua_procedure(file)) return validate_lua(a, out, err);
        refuse_lua_options(a);
        registry::plugin_registry plugins(registry::plugin_registry::default_search_path());
        const std::string fmt = format_of(file);
        if (fmt.rfind("triaxcal-bench/", 0) == 0) {
            const auto b = procedure::load_bench(file, plugins);
            const auto trace = guard_references(b, a.option("db"), "", guard_mode::validate);
            out << file << ": valid bench " << b.id << " (" << b.roles.size() << " roles)\n";
            for (const auto& n : trace.notes) out << "  note: " << n << '\n';
            return static_cast<int>(sequencer::exit_pass);
        }
        if (fmt.rfind("triaxcal-budget/", 0) == 0) {
            const auto b = budget::load_budget(file);
            std::vector<diagnostic> unknown;
            for (const auto& [id, m] : b.methods)
                if (!plugins.find(id, "method")) {
                    const std::string s = plugins.suggest(id, "method");
                    unknown.push_back({b.method_where.at(id), "methods." + id,
                                       "no method plugin \"" + id + "\"" +
                                           (s.empty() ? std::string() : "; did you mean \"" + s + "\"?")});
                }
            if (!unknown.empty()) throw validation_error(unknown);
            out << file << ": valid budget" << (b.name.empty() ? "" : " \"" + b.name + "\"") << " for";
            for (const auto& [id, m] : b.methods) out << ' ' << id;
            out << '\n';
            return static_cast<int>(sequencer::exit_pass);
        }
        if (fmt.rfind("triaxcal-dut/", 0) == 0) {
            const auto d = procedure::load_dut(file);
            out << file << ": valid DUT " << d.id << (d.simulation ? " (simulated)" : "") << '\n';
            return static_cast<int>(sequencer::exit_pass);
        }
        const auto in = sequencer::load_run_inputs(plugins, file, a.option("bench"), a.option("dut"));
        const auto trace = guard_references(in.bench, a.option("db"), "", guard_mode::validate);
        out << file << ": valid procedure \"" << in.proc.name << "\" (method " << in.proc.method
            << ", bench " << in.bench.id << ", DUT " << in.dut.id << ")\n  "
            << in.proc.mountings.size() << " mountings, " << in.steps.points.size()
            << " excitation points, " << in.steps.steps.size() << " steps, "
            << in.steps.total_bench_time_s() << " s of bench time\n";
        for (const auto& n : in.notes) out << "  note: " << n << '\n';
        for (const auto& n : trace.notes) out << "  note: " << n << '\n';
        return static_cast<int>(sequencer::exit_pass);
    });
}

int analyze(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    return with_arguments(specs::analyze(), args, out, err, [&](const arguments& a) {
        registry::plugin_registry plugins(registry::plugin_registry::default_search_path());
        sequencer::offline_request r;
        r.dir = a.positional[0];
        r.method = a.option("method");
        r.out_dir = a.option("out");
        for (const auto& p : a.all("param")) {
            const auto eq = p.find('=');  // the parser checked NAME=VALUE
            r.params.emplace_back(p.substr(0, eq), p.substr(eq + 1));
        }
        r.reports = a.all("report");
        r.budget_file = a.option("budget");
        r.monte_carlo = a.flag("monte-carlo");
        if (!a.option("seed").empty()) r.seed = a.number("seed", 1);
        const sequencer::offline_outcome o = sequencer::analyze_record_set(plugins, r);
        for (const auto& n : o.notes) err << "note: " << n << '\n';
        print_summary(o.result, out);
        return sequencer::print_analysis_end(o, out, err);
    });
}

int report(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    return with_arguments(specs::report(), args, out, err, [&](const arguments& a) {
        registry::plugin_registry plugins(registry::plugin_registry::default_search_path());
        sequencer::report_request r;
        for (const auto& d : a.positional) r.dirs.emplace_back(d);
        // --format html --format pdf, or --format html,pdf: both name the same list.
        for (const std::string& f : a.all("format")) {
            std::size_t from = 0;
            for (std::size_t comma; (comma = f.find(',', from)) != std::string::npos; from = comma + 1)
                r.formats.push_back(f.substr(from, comma - from));
            r.formats.push_back(f.substr(from));
        }
        r.lab = a.option("lab");
        r.out_dir = a.option("out");
        if (!r.lab.empty() && !fs::is_regular_file(r.lab))
            throw usage_error("--lab " + r.lab + ": no such file");
        sequencer::report_outcome o;
        try {
            o = sequencer::render_reports(plugins, r);
        } catch (const sequencer::report_request_error& e) {
            throw usage_error((e.option() == "DIR" ? "" : e.option() + ": ") + e.what());
        }
        for (const auto& f : o.failures) err << "error: " << f << '\n';
        if (!o.failures.empty()) return static_cast<int>(sequencer::exit_error);
        out << o.runs.size() << (o.runs.size() == 1 ? " run" : " runs") << " of "
            << o.runs.front().result.dut_id << ": reports in " << o.out_dir.string() << '\n';
        return static_cast<int>(sequencer::exit_pass);
    });
}

int plugins(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    return with_arguments(specs::plugins(), args, out, err, [&](const arguments&) {
        registry::plugin_registry reg(registry::plugin_registry::default_search_path());
        registry::print_plugin_table(out, reg.manifests());
        return static_cast<int>(sequencer::exit_pass);
    });
}

int main(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
    if (args.empty()) {
        err << usage_text;
        return sequencer::exit_invalid;
    }
    const std::string cmd = args[0];
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (cmd == "help" || cmd == "--help" || cmd == "-h") {
        // `triaxcal help SUB`: SUB's own help, as `triaxcal SUB --help` prints it.
        if (rest.empty()) {
            out << usage_text;
            return sequencer::exit_pass;
        }
        if (const command_spec* spec = specs::find(rest[0]); spec && rest.size() == 1) {
            out << command_help(*spec);
            return sequencer::exit_pass;
        }
        err << "error: help takes one command name, got \"" << rest.back() << "\"\n" << usage_text;
        return sequencer::exit_invalid;
    }
    if (cmd == "run") return run(rest, in, out, err);
    if (cmd == "validate") return validate(rest, out, err);
    if (cmd == "analyze") return analyze(rest, out, err);
    if (cmd == "plugins") return plugins(rest, out, err);
    if (cmd == "budget") return budget(rest, out, err);
    if (cmd == "compare") return compare(rest, out, err);
    if (cmd == "report") return report(rest, out, err);
    // The lab store (cli/lab_commands.cpp).
    if (cmd == "asset") return asset(rest, out, err);
    if (cmd == "history") return history(rest, out, err);
    if (cmd == "db") return db(rest, out, err);
    if (cmd == "campaign") return campaign(rest, in, out, err);  // cli/campaign_commands.cpp
    if (cmd == "due") return due(rest, out, err);  // cli/schedule_commands.cpp
    if (cmd == "schedule") return schedule(rest, in, out, err);    // cli/campaign_commands.cpp
    if (cmd == "scheduler") return scheduler(rest, in, out, err);  // cli/campaign_commands.cpp
    if (cmd == "version" || cmd == "--version") {
        return with_arguments(specs::version(), rest, out, err, [&](const arguments&) {
            out << "triaxcal " << TRIAXCAL_VERSION << '\n';
            return static_cast<int>(sequencer::exit_pass);
        });
    }
    std::vector<std::string> names;
    for (const command_spec* spec : specs::all()) names.push_back(spec->name);
    const std::string s = yaml_check::closest(cmd, names);
    err << "error: unknown command \"" << cmd << "\""
        << (s.empty() ? "" : "; did you mean " + s + "?") << "\n"
        << usage_text;
    return sequencer::exit_invalid;
}

}  // namespace triaxcal::cli
