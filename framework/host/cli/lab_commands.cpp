#include "cli/lab_commands.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "cli/command_specs.hpp"
#include "cli/commands.hpp"
#include "cli/traceability_guard.hpp"
#include "lab/asset_csv.hpp"
#include "lab/assets.hpp"
#include "lab/calibrations.hpp"
#include "lab/history.hpp"
#include "registry/registry.hpp"
#include "sequencer/offline_analysis.hpp"
#include "sequencer/report_runs.hpp"
#include "triaxcal/results_json.hpp"
#include "sequencer/run.hpp"
#include "store/database.hpp"
#include "store/migrations.hpp"

namespace triaxcal::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* axis_names[] = {"S_xx", "S_yy", "S_zz"};

std::unique_ptr<store::database> open_store(const arguments& a,
                                            store::schema_check c = store::schema_check::current) {
    return store::database::open(a.option("db"), c);
}

/// For a command that only reads (or changes what must exist already): a store that does not
/// exist is named as such, not created.
std::unique_ptr<store::database> open_existing_store(
    const arguments& a, store::schema_check c = store::schema_check::current) {
    return store::database::open(a.option("db"), c, store::creation::refused);
}

nlohmann::json optional_json(const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json asset_json(const lab::asset& x) {
    nlohmann::json j = {{"id", x.id},
                        {"serial", x.serial},
                        {"model", x.model},
                        {"kind", x.kind},
                        {"manufacturer", x.manufacturer},
                        {"owner", x.owner},
                        {"location", x.location},
                        {"interval_days", x.interval_days ? nlohmann::json(*x.interval_days)
                                                          : nlohmann::json(nullptr)},
                        {"nominal_sensitivity", optional_json(x.nominal_sensitivity)},
                        {"sensitivity_unit", x.sensitivity_unit},
                        {"retired", x.retired},
                        {"created_utc", x.created_utc}};
    j["interval_policy"] = x.interval_policy.empty() ? nlohmann::json(nullptr)
                                                     : nlohmann::json::parse(x.interval_policy);
    j["limits"] = x.limits.empty() ? nlohmann::json(nullptr) : nlohmann::json::parse(x.limits);
    if (x.retired) {
        j["retired_utc"] = x.retired_utc;
        j["retired_reason"] = x.retired_reason;
    }
    return j;
}

std::string fit(std::string s, std::size_t w) {
    if (s.size() > w) s = s.substr(0, w - 1) + "~";
    return s;
}

void print_asset_table(const std::vector<lab::asset>& assets, std::ostream& out) {
    out << std::left << std::setw(20) << "id" << std::setw(10) << "kind" << std::setw(18)
        << "model" << std::setw(16) << "serial" << std::setw(14) << "owner" << std::setw(14)
        << "location" << "interval\n";
    for (const auto& x : assets)
        out << std::setw(20) << fit(x.id, 19) << std::setw(10) << x.kind << std::setw(18)
            << fit(x.model, 17) << std::setw(16) << fit(x.serial, 15) << std::setw(14)
            << fit(x.owner, 13) << std::setw(14) << fit(x.location, 13)
            << (x.interval_days ? std::to_string(*x.interval_days) + " d" : std::string("-"))
            << (x.retired ? "  (retired)" : "") << '\n';
    out << assets.size() << (assets.size() == 1 ? " asset\n" : " assets\n");
}

void require_positional(const arguments& a, std::size_t n, const std::string& what) {
    if (a.positional.size() != n) throw usage_error(what);
}

lab::asset asset_from_options(const arguments& a) {
    lab::asset x;
    x.id = a.positional[1];
    x.serial = a.option("serial");
    x.model = a.option("model");
    x.kind = a.option("kind");
    x.manufacturer = a.option("manufacturer");
    x.owner = a.option("owner");
    x.location = a.option("location");
    if (!a.option("interval-days").empty()) x.interval_days = static_cast<long long>(a.number("interval-days", 0));
    x.interval_policy = a.option("interval-policy");
    x.limits = a.option("limits");
    if (const std::string n = a.option("nominal-sensitivity"); !n.empty()) {
        std::size_t used = 0;
        double v = 0;
        try {
            v = std::stod(n, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != n.size() || !std::isfinite(v))
            throw usage_error("--nominal-sensitivity: expected a number, got \"" + n + "\"");
        x.nominal_sensitivity = v;
    }
    x.sensitivity_unit = a.option("sensitivity-unit");
    std::string field;
    if (const std::string p = lab::asset_problem(x, &field); !p.empty()) {
        std::string option = field == "id" ? "ID" : "--" + field;
        std::replace(option.begin(), option.end(), '_', '-');  // interval_policy: --interval-policy
        throw usage_error("asset add: " + option + ": " + p);
    }
    return x;
}

std::string number_text(double v, int digits = 6) {
    std::ostringstream s;
    s << std::setprecision(digits) << v;
    return s.str();
}

}  // namespace

int asset(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    return with_arguments(specs::asset(), args, out, err, [&](const arguments& a) {
        const std::string action = a.positional[0];
        const bool json = a.option("format") == "json";
        if (action == "add") {
            require_positional(a, 2, "asset add takes the new asset's ID");
            const lab::asset x = asset_from_options(a);  // checked before the store is opened
            auto db = open_store(a);
            lab::add_asset(*db, x);
            out << "added asset " << x.id << " (" << x.kind << ", " << x.model << " serial "
                << x.serial << ") to " << store::printable_locator(db->locator()) << '\n';
            return static_cast<int>(sequencer::exit_pass);
        }
        if (action == "list") {
            require_positional(a, 1, "asset list takes no ID");
            lab::asset_filter f;
            f.include_retired = a.flag("all");
            f.model = a.option("model");
            f.owner = a.option("owner");
            f.location = a.option("location");
            f.kind = a.option("kind");
            auto db = open_existing_store(a);
            const auto assets = lab::list_assets(*db, f);
            if (json) {
                nlohmann::json j = nlohmann::json::array();
                for (const auto& x : assets) j.push_back(asset_json(x));
                out << j.dump(2) << '\n';
            } else {
                print_asset_table(assets, out);
            }
            return static_cast<int>(sequencer::exit_pass);
        }
        if (action == "show") {
            require_positional(a, 2, "asset show takes an asset ID");
            auto db = open_existing_store(a);
            const lab::asset x = lab::require_asset(*db, a.positional[1]);
            const auto cals = lab::calibrations_of(*db, x.id);
            if (json) {
                nlohmann::json j = asset_json(x);
                j["calibrations"] = nlohmann::json::array();
                for (const auto& c : cals)
                    j["calibrations"].push_back({{"id", c.id},
                                                 {"finished_utc", c.finished_utc},
                                                 {"state", c.state},
                                                 {"verdict", c.verdict},
                                                 {"method", c.method},
                                                 {"bench_id", c.bench_id},
                                                 {"certificate_number", c.certificate_number},
                                                 {"record_set_path", c.record_set_path},
                                                 {"record_set_sha256", c.record_set_sha256},
                                                 {"override_reason",
                                                  c.override_reason.empty()
                                                      ? nlohmann::json(nullptr)
                                                      : nlohmann::json(c.override_reason)}});
                out << j.dump(2) << '\n';
                return static_cast<int>(sequencer::exit_pass);
            }
            const nlohmann::json j = asset_json(x);
            for (const auto& [k, v] : j.items())
                out << std::left << std::setw(22) << (k + ":")
                    << (v.is_string() ? v.get<std::string>() : v.dump()) << '\n';
            out << cals.size() << (cals.size() == 1 ? " calibration" : " calibrations");
            if (!cals.empty())
                out << ", the last " << cals.back().finished_utc << " (" << cals.back().state
                    << ", " << cals.back().verdict << ")";
            out << '\n';
            return static_cast<int>(sequencer::exit_pass);
        }
        if (action == "import") {
            require_positional(a, 2, "asset import takes a CSV FILE");
            const auto assets = lab::read_asset_csv(a.positional[1]);  // every problem, before the store
            auto db = open_store(a);
            lab::add_assets(*db, assets);
            out << "imported " << assets.size() << (assets.size() == 1 ? " asset" : " assets")
                << " from " << a.positional[1] << " into " << store::printable_locator(db->locator())
                << '\n';
            return static_cast<int>(sequencer::exit_pass);
        }
        if (action == "retire") {
            require_positional(a, 2, "asset retire takes an asset ID");
            auto db = open_existing_store(a);
            lab::retire_asset(*db, a.positional[1], a.option("reason"));
            out << "retired asset " << a.positional[1] << " (kept with its history)\n";
            return static_cast<int>(sequencer::exit_pass);
        }
        throw usage_error("unknown asset action \"" + action +
                          "\": expected add, list, show, import or retire");
    });
}

namespace {

std::vector<std::string> comma_list(const std::vector<std::string>& given) {
    std::vector<std::string> out;
    for (const std::string& f : given) {
        std::size_t from = 0;
        for (std::size_t comma; (comma = f.find(',', from)) != std::string::npos; from = comma + 1)
            out.push_back(f.substr(from, comma - from));
        out.push_back(f.substr(from));
    }
    return out;
}

/// `history ASSET --report ID...`: the results the store keeps of each calibration (its whole
/// results.json text), read through the SDK codec and rendered together by the report plugins.
int history_reports(const lab::asset& x, const std::vector<lab::calibration_record>& cals,
                    const std::vector<std::string>& formats, const arguments& a,
                    std::ostream& out, std::ostream& err) {
    if (cals.empty())
        throw error("asset " + x.id + " has no calibration recorded: nothing to report");
    std::vector<run_record> runs;
    for (const auto& c : cals) {
        results_document d =
            read_results_json(c.results_json, "calibration " + std::to_string(c.id) + " of " + x.id);
        runs.push_back({std::move(d.run), std::move(d.result)});
    }
    std::string name = "history-" + x.id;
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_' && ch != '.')
            ch = '_';
    const fs::path out_dir = sequencer::derived_out_dir(".", a.option("out"), name);
    registry::plugin_registry plugins(registry::plugin_registry::default_search_path());
    sequencer::report_outcome o;
    try {
        o = sequencer::render_run_records(plugins, std::move(runs), formats, a.option("lab"), out_dir);
    } catch (const sequencer::report_request_error& e) {
        throw usage_error(e.option() + ": " + e.what());
    }
    for (const auto& f : o.failures) err << "error: " << f << '\n';
    if (!o.failures.empty()) return static_cast<int>(sequencer::exit_error);
    out << cals.size() << (cals.size() == 1 ? " calibration" : " calibrations") << " of " << x.id
        << ": reports in " << o.out_dir.string() << '\n';
    return static_cast<int>(sequencer::exit_pass);
}

}  // namespace

int history(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    return with_arguments(specs::history(), args, out, err, [&](const arguments& a) {
        const auto formats = comma_list(a.all("report"));
        if (formats.empty() && !a.option("out").empty())
            throw usage_error("--out: only with --report (the table and json go to standard output)");
        if (!a.option("lab").empty() && !fs::is_regular_file(a.option("lab")))
            throw usage_error("--lab " + a.option("lab") + ": no such file");
        auto db = open_existing_store(a);
        const lab::asset x = lab::require_asset(*db, a.positional[0]);
        const auto cals = lab::calibrations_of(*db, x.id, !formats.empty());
        if (!formats.empty()) return history_reports(x, cals, formats, a, out, err);
        const auto series = lab::asset_history(cals);
        const std::string unit = cals.empty() ? "" : cals.back().unit;
        if (a.option("format") == "json") {
            nlohmann::json j = {{"asset", x.id}, {"unit", unit}, {"series", nlohmann::json::array()}};
            for (const auto& s : series) {
                nlohmann::json js = {{"frequency_hz", s.frequency_hz},
                                     {"quantity", axis_names[s.axis]},
                                     {"calibrations", nlohmann::json::array()}};
                for (const auto& e : s.entries)
                    js["calibrations"].push_back({{"id", e.calibration_id},
                                                  {"finished_utc", e.finished_utc},
                                                  {"state", e.state},
                                                  {"verdict", e.verdict},
                                                  {"sensitivity", e.sensitivity},
                                                  {"expanded", optional_json(e.expanded)},
                                                  {"coverage_factor", optional_json(e.coverage_factor)}});
                if (s.drift)
                    js["drift"] = {{"per_year", s.drift->per_year},
                                   {"standard_uncertainty", s.drift->standard},
                                   {"expanded_uncertainty_k2", 2 * s.drift->standard},
                                   {"relative_per_year", s.drift->relative_per_year},
                                   {"calibrations", s.drift->n},
                                   {"birge_ratio", s.drift->birge_ratio}};
                else
                    js["drift"] = {{"none", s.no_drift_reason}};
                j["series"].push_back(js);
            }
            out << j.dump(2) << '\n';
            return static_cast<int>(sequencer::exit_pass);
        }
        out << "asset " << x.id << " (" << x.model << " serial " << x.serial << "): "
            << cals.size() << (cals.size() == 1 ? " calibration" : " calibrations")
            << (unit.empty() ? "" : ", sensitivity in " + unit) << '\n';
        for (const auto& s : series) {
            out << '\n' << axis_names[s.axis] << " at " << number_text(s.frequency_hz) << " Hz\n";
            for (const auto& e : s.entries)
                out << "  " << e.finished_utc << "  " << std::setw(9) << e.state << "  "
                    << std::setw(14) << number_text(e.sensitivity, 8) << "  U "
                    << (e.expanded ? number_text(*e.expanded, 3) + " (k=" +
                                         number_text(e.coverage_factor.value_or(0), 3) + ")"
                                   : std::string("unknown"))
                    << "  " << e.verdict << "  #" << e.calibration_id << '\n';
            if (s.drift)
                out << "  drift " << number_text(s.drift->per_year, 4) << " per year, u "
                    << number_text(s.drift->standard, 3) << " (U " << number_text(2 * s.drift->standard, 3)
                    << ", k=2); " << number_text(100 * s.drift->relative_per_year, 3)
                    << " %/year over " << s.drift->n << " calibrations"
                    << (s.drift->n > 2 ? ", Birge ratio " + number_text(s.drift->birge_ratio, 3) : "")
                    << '\n';
            else
                out << "  drift: not computed (" << s.no_drift_reason << ")\n";
        }
        return static_cast<int>(sequencer::exit_pass);
    });
}

int db(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    return with_arguments(specs::db(), args, out, err, [&](const arguments& a) {
        const std::string action = a.positional[0];
        if (action == "migrate") {
            require_positional(a, 1, "db migrate takes no other argument");
            auto d = open_store(a, store::schema_check::none);
            const auto applied = store::migrate(*d);
            if (applied.empty())
                out << store::printable_locator(d->locator()) << ": schema at version "
                    << store::latest_schema_version() << ", nothing to migrate\n";
            for (const auto& m : applied)
                out << store::printable_locator(d->locator()) << ": applied version " << m.version
                    << ": " << m.description << '\n';
            return static_cast<int>(sequencer::exit_pass);
        }
        if (action == "status") {
            require_positional(a, 1, "db status takes no other argument");
            auto d = open_existing_store(a, store::schema_check::none);
            const auto s = store::status(*d);
            out << store::to_string(d->kind()) << " store " << store::printable_locator(d->locator())
                << ": schema version " << s.version << " (this triaxcal: " << s.latest << ")\n";
            for (const auto& m : s.pending)
                out << "  pending: version " << m.version << ": " << m.description << '\n';
            return static_cast<int>(sequencer::exit_pass);
        }
        if (action == "record") {
            require_positional(a, 2, "db record takes a RUN_DIR");
            const std::string state = a.option("state", "as-found");
            lab::calibration_record c = lab::describe_run(a.positional[1], state, a.option("operator"));
            auto d = open_store(a);
            const long long id = lab::record_calibration(*d, c);
            out << "recorded calibration " << id << " of asset " << c.asset_id << " (" << c.state
                << ", " << c.verdict << ") in " << store::printable_locator(d->locator()) << '\n';
            return static_cast<int>(sequencer::exit_pass);
        }
        throw usage_error("unknown db action \"" + action + "\": expected migrate, status or record");
    });
}

int record_finished_run(const arguments& a, const fs::path& run_dir, int code, std::ostream& out,
                        std::ostream& err) {
    std::error_code ec;
    if (!fs::is_regular_file(run_dir / "results.json", ec)) return code;  // nothing finished
    const std::string locator = store_in_use(a.option("db"));  // the guard's rule too
    if (locator.empty()) return code;  // no store in use
    const int recorded = guarded_command(err, [&] {
        lab::calibration_record c = lab::describe_run(run_dir, a.option("state", "as-found"), "");
        auto d = store::database::open(locator);
        if (!lab::find_asset(*d, c.asset_id)) {
            out << "note: DUT " << c.asset_id << " is not an asset of "
                << store::printable_locator(d->locator()) << "; calibration not recorded\n";
            return static_cast<int>(sequencer::exit_pass);
        }
        const long long id = lab::record_calibration(*d, c);
        out << "recorded calibration " << id << " of asset " << c.asset_id << " in "
            << store::printable_locator(d->locator()) << '\n';
        return static_cast<int>(sequencer::exit_pass);
    });
    if (recorded != sequencer::exit_pass) {
        err << "error: the run finished (" << run_dir.string()
            << ") but its calibration was not recorded; `triaxcal db record " << run_dir.string()
            << "` records it later\n";
        return code == sequencer::exit_pass || code == sequencer::exit_fail
                   ? static_cast<int>(sequencer::exit_error)
                   : code;
    }
    return code;
}

}  // namespace triaxcal::cli
