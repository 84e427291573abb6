/// The options of every command, with the help text `triaxcal SUB --help` prints.
#include "cli/command_specs.hpp"

#include <limits>

namespace triaxcal::cli::specs {

namespace {

constexpr std::size_t unbounded = std::numeric_limits<std::size_t>::max();
/// 1 TiB: far beyond any script's needs, and its byte count still fits 64 bits.
constexpr std::uint64_t max_memory_mb = std::uint64_t{1} << 20;

option_spec option(std::string name, value_kind kind, std::string value_name, std::string help) {
    option_spec o;
    o.name = std::move(name);
    o.kind = kind;
    o.value_name = std::move(value_name);
    o.help = std::move(help);
    return o;
}
option_spec flag(std::string name, std::string help) {
    return option(std::move(name), value_kind::flag, "", std::move(help));
}
option_spec text(std::string name, std::string value_name, std::string help) {
    return option(std::move(name), value_kind::text, std::move(value_name), std::move(help));
}
option_spec seed(std::string help) {
    return option("seed", value_kind::count, "N", std::move(help));
}
option_spec out_dir(std::string help) {
    return option("out", value_kind::output_dir, "DIR", std::move(help));
}
option_spec format_choice() {
    option_spec o = text("format", "table|json", "output format (default table)");
    o.choices = {"table", "json"};
    return o;
}
option_spec repeatable(option_spec o) {
    o.repeatable = true;
    return o;
}

const option_spec bench_option =
    text("bench", "FILE", "bench file (default: the procedure's bench:)");
/// Repeatable for a Lua procedure's batch; a YAML procedure uses the last one.
const option_spec dut_option = repeatable(
    text("dut", "FILE", "DUT file (default: the procedure's dut:); repeatable for a Lua batch"));

std::vector<option_spec> with_lua(std::vector<option_spec> options) {
    for (const auto& o : lua_only()) options.push_back(o);
    return options;
}

}  // namespace

const std::vector<option_spec>& lua_only() {
    static const std::vector<option_spec> options = [] {
        const option_spec set = repeatable(option("set", value_kind::assignment, "NAME=VALUE",
                                                  "params.NAME in a Lua script (repeatable)"));
        option_spec budget = option("instruction-budget", value_kind::count, "N",
                                    "Lua instructions the script may execute (default 10^8)");
        budget.min = 1;
        option_spec memory = option("memory-limit-mb", value_kind::count, "N",
                                    "memory the script may allocate, MiB (default 64)");
        memory.min = 1;
        memory.max = max_memory_mb;
        return std::vector<option_spec>{set, budget, memory};
    }();
    return options;
}

const command_spec& run() {
    static const command_spec s{
        "run",
        "Run a calibration procedure (YAML or Lua) on the bench; writes the record set and the "
        "reports to --out. `run --resume DIR` finishes an interrupted run.",
        "PROCEDURE",
        "the procedure file (.yaml, or .lua for a Lua procedure)",
        "PROCEDURE | --resume DIR",
        0,
        1,
        with_lua({bench_option, dut_option,
                  out_dir("output directory (default runs/<dut id>-<UTC time>)"),
                  seed("seed of the simulated bench's random streams (default 1)"),
                  text("resume", "DIR", "finish the interrupted run in DIR"),
                  flag("yes", "answer every operator prompt at once (unattended runs)"),
                  flag("realtime", "let bench time pass in wall-clock time"),
                  flag("quiet", "fewer information lines"),
                  flag("monte-carlo", "validate each point's GUM result by Monte Carlo")})};
    static const command_spec with_store = [] {
        command_spec c = s;
        for (const auto& o : run_recording()) c.options.push_back(o);
        return c;
    }();
    return with_store;
}

const command_spec& validate() {
    static const command_spec s{
        "validate",
        "Check a procedure (with its bench and DUT), a bench, a DUT or a budget file; nothing "
        "moves.",
        "FILE",
        "a procedure (.yaml, .lua), bench, DUT or budget file",
        "FILE",
        1,
        1,
        with_lua({bench_option, dut_option, db_option()})};
    return s;
}

const command_spec& analyze() {
    static const command_spec s{
        "analyze",
        "Analyze a record set offline with a method plugin; writes results.json and the reports.",
        "DIR",
        "a record set: a run's output directory",
        "DIR",
        1,
        1,
        {text("method", "ID", "method plugin (default: the one that recorded the set)"),
         out_dir("where to write the results (default: a new DIR/analyses/<UTC time>)"),
         repeatable(option("param", value_kind::assignment, "NAME=VALUE",
                           "a method parameter, e.g. estimator=dft-hann (repeatable)")),
         repeatable(text("report", "ID", "a report plugin besides json (repeatable)")),
         text("budget", "FILE", "uncertainty budget (default: the recorded bench's)"),
         flag("monte-carlo", "validate each point's GUM result by Monte Carlo"),
         seed("seed of the Monte Carlo draws (default 1)")}};
    return s;
}

const command_spec& budget() {
    static const command_spec s{
        "budget",
        "Print a bench's uncertainty budget for a method, evaluated without a run.",
        "FILE",
        "a budget file (docs/uncertainty.md)",
        "FILE --method ID",
        1,
        1,
        {text("method", "ID", "the method the budget is evaluated for (required)"),
         format_choice()}};
    return s;
}

const command_spec& compare() {
    static const command_spec s{
        "compare",
        "Normalised errors E_n between results.json files, per axis and frequency.",
        "RESULTS",
        "results.json files (triaxcal-results/2)",
        "RESULTS RESULTS...",
        2,
        unbounded,
        {format_choice()}};
    return s;
}

const command_spec& report() {
    static const command_spec s{
        "report",
        "Render reports of existing runs from their results.json: one run, or several runs of one "
        "DUT together.",
        "DIR",
        "run directories (each with its results.json)",
        "DIR... --format ID[,ID...] [--format ID...]",
        1,
        unbounded,
        {repeatable(text("format", "ID", "report plugins: json, csv, html, pdf, dcc (repeatable, or comma-separated; required)")),
         text("lab", "FILE", "the lab file (triaxcal-lab/1) for reports that take one (dcc, pdf)"),
         out_dir("where to write (default: a new DIR/reports/<UTC time> of the first DIR)")}};
    return s;
}

const command_spec& plugins() {
    static const command_spec s{
        "plugins", "List the plugins found (id, kind, version, path).", "", "", "", 0, 0, {}};
    return s;
}

const command_spec& version() {
    static const command_spec s{"version", "Print the version.", "", "", "", 0, 0, {}};
    return s;
}

std::vector<const command_spec*> all() {
    return {&run(),     &validate(), &analyze(), &budget(), &compare(), &report(),
            &plugins(), &version(),  &asset(),   &history(), &db(),
            &campaign(), &due(), &schedule(), &scheduler()};
}

const command_spec* find(const std::string& name) {
    for (const command_spec* s : all())
        if (s->name == name) return s;
    return nullptr;
}

}  // namespace triaxcal::cli::specs
