/// The options of the lab-store commands (asset, history, db; docs/cli.md, docs/lab-store.md),
/// declared once like every other command's.
#include "cli/command_specs.hpp"

namespace triaxcal::cli::specs {

namespace {

option_spec text_option(std::string name, std::string value_name, std::string help) {
    option_spec o;
    o.name = std::move(name);
    o.kind = value_kind::text;
    o.value_name = std::move(value_name);
    o.help = std::move(help);
    return o;
}
option_spec format_option() {
    option_spec o = text_option("format", "table|json", "output format (default table)");
    o.choices = {"table", "json"};
    return o;
}
option_spec state_option() {
    option_spec o = text_option("state", "as-found|as-left",
                                "the calibration is the asset's as-found or as-left state "
                                "(default as-found)");
    o.choices = {"as-found", "as-left"};
    return o;
}

}  // namespace

option_spec db_option() {
    return text_option("db", "PATH|URL",
                       "the lab store: a SQLite file or postgresql://… (default $TRIAXCAL_DB, "
                       "else $XDG_DATA_HOME/triaxcal/lab.db)");
}

const command_spec& asset() {
    static const command_spec s = [] {
        command_spec c{"asset",
                       "The lab's assets (DUTs, reference instruments): add ID, list, show ID, "
                       "import FILE.csv, retire ID.",
                       "ACTION [ID|FILE]",
                       "add ID | list | show ID | import FILE.csv | retire ID",
                       "add|list|show|import|retire [ID|FILE]",
                       1,
                       2,
                       {db_option(), format_option()}};
        for (const auto& [name, help] : std::vector<std::pair<std::string, std::string>>{
                 {"serial", "serial number (add)"},
                 {"model", "model (add; a filter for list)"},
                 {"manufacturer", "manufacturer (add)"},
                 {"owner", "owner (add; a filter for list)"},
                 {"location", "location (add; a filter for list)"},
                 {"interval-policy", "interval policy, JSON text (add)"},
                 {"limits", "acceptance limits, JSON text (add)"},
                 {"nominal-sensitivity", "nominal main sensitivity (add)"},
                 {"sensitivity-unit", "unit of the nominal sensitivity (add)"},
                 {"reason", "why the asset is retired (retire)"}})
            c.options.push_back(text_option(name, "TEXT", help));
        option_spec kind = text_option("kind", "dut|reference", "what the asset is (add; a filter for list)");
        kind.choices = {"dut", "reference"};
        c.options.push_back(kind);
        option_spec days;
        days.name = "interval-days";
        days.kind = value_kind::count;
        days.value_name = "N";
        days.help = "calibration interval in days (add)";
        days.min = 1;
        c.options.push_back(days);
        option_spec all;
        all.name = "all";
        all.kind = value_kind::flag;
        all.help = "list retired assets too (list)";
        c.options.push_back(all);
        return c;
    }();
    return s;
}

const command_spec& history() {
    static const command_spec s = [] {
        command_spec c{
            "history",
            "An asset's calibrations: each main sensitivity over time with U, and its drift per "
            "year; --report renders them together (html: compared, with their history plotted).",
            "ASSET",
            "the asset id",
            "ASSET [--report ID[,ID...]] [--out DIR] [--lab FILE]",
            1,
            1,
            {db_option(), format_option()}};
        option_spec report = text_option(
            "report", "ID",
            "render the recorded results with report plugins (html: the calibrations compared, "
            "with E_n, and each S_ii against its date; repeatable or comma-separated)");
        report.repeatable = true;
        option_spec out = text_option("out", "DIR", "where --report writes (default: a new "
                                                    "directory history-ASSET-<UTC time> here)");
        out.kind = value_kind::output_dir;
        c.options.push_back(report);
        c.options.push_back(out);
        c.options.push_back(text_option(
            "lab", "FILE", "the lab file (triaxcal-lab/1) for --report formats that take one"));
        return c;
    }();
    return s;
}

const command_spec& db() {
    static const command_spec s{
        "db",
        "The lab store: migrate (apply pending schema versions), status, record RUN_DIR (record a "
        "finished run's calibration).",
        "ACTION [RUN_DIR]",
        "migrate | status | record RUN_DIR",
        "migrate|status|record [RUN_DIR]",
        1,
        2,
        {db_option(), state_option(),
         text_option("operator", "NAME", "who records (default $TRIAXCAL_OPERATOR, else the login)")}};
    return s;
}

const command_spec& due() {
    static const command_spec s{
        "due",
        "The assets due or overdue for recalibration (not retired), with their last result and the "
        "policy and reason that set the date.",
        "",
        "",
        "[--within 30d|12w] [--format table|json]",
        0,
        0,
        {db_option(), format_option(),
         text_option("within", "Nd|Nw",
                     "also those due within N days (d) or weeks (w) from now (default 0d: due now)")}};
    return s;
}

const std::vector<option_spec>& run_recording() {
    static const std::vector<option_spec> options = {
        db_option(), state_option(),
        text_option("override", "REASON",
                    "run although a reference instrument of the bench fails the traceability "
                    "guard (unknown, retired, no valid calibration, past its due date); the "
                    "reason, who gave it and the assets are recorded with the run, its "
                    "calibration and its certificates")};
    return options;
}

}  // namespace triaxcal::cli::specs
