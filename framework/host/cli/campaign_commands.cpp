// `triaxcal campaign` (docs/campaigns.md): the command line around lab/campaign_runner.
#include "cli/campaign_commands.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>

#include "cli/command_specs.hpp"
#include "cli/commands.hpp"
#include "cli/summary.hpp"
#include "cli/schedule_commands.hpp"
#include "cli/traceability_guard.hpp"
#include "lab/campaign_file.hpp"
#include "lab/campaign_runner.hpp"
#include "lab/campaign_store.hpp"
#include "lab/campaign_summary.hpp"
#include "lab/due.hpp"
#include "lab/intervals.hpp"
#include "procedure/loader.hpp"
#include "recordset/sha256.hpp"
#include "sequencer/resume_inputs.hpp"
#include "sequencer/run_directory.hpp"
#include "triaxcal/yaml_check.hpp"

namespace triaxcal::cli {

namespace fs = std::filesystem;

namespace {

void require_count(const arguments& a, std::size_t n, const std::string& what) {
    if (a.positional.size() != n) throw usage_error(what);
}

/// Options that only `campaign run` takes.
void refuse_run_options(const arguments& a, const std::string& action) {
    for (const char* o : {"out", "seed"})
        if (!a.option(o).empty())
            throw usage_error("campaign " + action + " takes no --" + o +
                              " (a campaign keeps its directory and seed)");
}

fs::path default_campaign_dir(const std::string& id) {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%S", &tm);
    const std::string base = sequencer::sanitised_dir_name(id) + "-" + buf;
    fs::path dir = fs::path("campaigns") / base;
    for (int n = 2; fs::exists(fs::symlink_status(dir)); ++n)
        dir = fs::path("campaigns") / (base + "-" + std::to_string(n));
    return dir;
}

/// The traceability guard over the campaign's bench, before anything is written or moves (the
/// same check as `run`'s: docs/lab-store.md, "Traceability guard"); its notes are printed.
traceability_outcome guard_campaign(const lab::campaign_definition& def,
                                    const registry::plugin_registry& plugins, const arguments& a,
                                    std::ostream& out) {
    const procedure::bench_description bench = procedure::load_bench(def.bench, plugins);
    traceability_outcome t = guard_references(bench, a.option("db"), override_reason(a),
                                              guard_mode::run);
    for (const auto& n : t.notes) out << "note: " << n << '\n';
    return t;
}

lab::campaign_settings settings_of(const arguments& a, const traceability_outcome& trace,
                                   std::istream& in, std::ostream& out, std::ostream& err) {
    lab::campaign_settings s;
    s.traceability = trace.record;
    s.override_note = trace.override_note;
    s.console.assume_yes = a.flag("yes");
    s.console.realtime = a.flag("realtime");
    s.console.quiet = a.flag("quiet");
    if (&in == &std::cin) s.console.input_fd = 0;
    s.monte_carlo = a.flag("monte-carlo");
    s.operator_name = a.option("operator");
    s.print_run = [&out, &err](const sequencer::run_outcome& o, const fs::path& dir) {
        if (o.result) print_summary(*o.result, out);
        sequencer::print_run_end(o, dir, out, err);
    };
    return s;
}

nlohmann::json row_json(const lab::campaign_row& c) {
    nlohmann::json items = nlohmann::json::array();
    for (const auto& i : c.items)
        items.push_back({{"position", i.position},
                         {"asset", i.asset_id},
                         {"dut_file", i.dut_file},
                         {"status", i.status},
                         {"verdict", i.verdict},
                         {"calibration_id", i.calibration_id ? nlohmann::json(*i.calibration_id)
                                                             : nlohmann::json(nullptr)},
                         {"run_dir", i.run_dir},
                         {"earlier_run_dirs", i.earlier_run_dirs},
                         {"started_utc", i.started_utc},
                         {"finished_utc", i.finished_utc},
                         {"reason", i.reason}});
    return {{"id", c.id},         {"name", c.name},
            {"file", c.file},     {"file_sha256", c.file_sha256},
            {"status", c.status}, {"started_utc", c.started_utc},
            {"finished_utc", c.finished_utc},
            {"out_dir", c.out_dir},
            {"seed", c.seed},     {"items", items}};
}

std::size_t done_count(const lab::campaign_row& c) {
    std::size_t n = 0;
    for (const auto& i : c.items) n += i.status == "done";
    return n;
}

[[noreturn]] void throw_exists(store::database& db, const lab::campaign_row& old) {
    throw lab::campaign_refused(
        "campaign " + old.id + " exists already in " + store::printable_locator(db.locator()) +
        " (" + old.status + ", started " + old.started_utc + ", output " + old.out_dir + "); " +
        (old.status == "finished" ? std::string("give the new campaign another id:")
                                  : "`triaxcal campaign resume " + old.id +
                                        "` continues it (or give a new campaign another id):") +
        " nothing done");
}

/// Runs `body`; a campaign_refused is exit code 2 (nothing was done), like a usage error.
int refusing(std::ostream& err, const std::function<int()>& body) {
    try {
        return body();
    } catch (const lab::campaign_refused& e) {
        err << "error: " << e.what() << '\n';
        return sequencer::exit_invalid;
    }
}

/// Starts the campaign `def` over `items` (resolved and checked, the guard passed): refuses an
/// id that exists, a non-empty --out and a campaign another process holds; then creates it and
/// runs it. `campaign run` and `schedule run` start campaigns this way.
int start_campaign(store::database& store_db, registry::plugin_registry& plugins,
                   const lab::campaign_definition& def, const std::vector<lab::campaign_item>& items,
                   const traceability_outcome& trace, const fs::path& out_given,
                   const arguments& a, std::istream& in, std::ostream& out, std::ostream& err) {
    store::database* db = &store_db;
    return refusing(err, [&] {
        if (const auto old = lab::find_campaign(*db, def.id)) throw_exists(*db, *old);
        const fs::path dir = out_given.empty() ? default_campaign_dir(def.id) : out_given;
        std::error_code ec;
        const bool existed = fs::exists(dir, ec);
        if (existed && fs::is_directory(dir, ec) && !fs::is_empty(dir, ec))
            throw lab::campaign_refused(dir.string() + " is not empty; a campaign starts "
                                        "in a new or empty --out: nothing done");
        lab::campaign_row row = lab::new_campaign(def, items, dir, a.number("seed", 1));
        std::unique_ptr<lab::campaign_lock> lock;
        try {
            lock = std::make_unique<lab::campaign_lock>(*db, def.id, dir);
            lab::create_campaign(*db, row);
        } catch (...) {
            lock.reset();
            if (!existed) {  // leave nothing behind: the directory and its lock file
                fs::remove(dir / "campaign.lock", ec);
                fs::remove(dir, ec);
            }
            // Another process created it between the check and the insert.
            if (const auto other = lab::find_campaign(*db, def.id)) throw_exists(*db, *other);
            throw;
        }
        out << "triaxcal " << TRIAXCAL_VERSION << ": campaign " << def.id
            << (def.name.empty() ? "" : " \"" + def.name + "\"") << ", " << items.size()
            << (items.size() == 1 ? " DUT" : " DUTs") << ", output " << row.out_dir
            << ", store " << store::printable_locator(db->locator()) << '\n';
        return lab::run_campaign(*db, plugins, def, row, settings_of(a, trace, in, out, err),
                                 in, out, err);
    });
}

std::string utc_stamp() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &tm);
    return buf;
}

/// One pass of a schedule (docs/campaigns.md, "Schedules"): the DUTs the campaign file selects,
/// narrowed to those due within --within, run as the campaign "<id>-<UTC time>" into `out_dir`
/// ("" = campaigns/<that id>); nothing when none is due.
int schedule_once(const std::string& file, const arguments& a, const fs::path& out_dir,
                  std::istream& in, std::ostream& out, std::ostream& err) {
    const std::chrono::seconds within = parse_within(a.option("within", "0d"));
    registry::plugin_registry plugins(registry::plugin_registry::default_search_path());
    lab::campaign_definition def = lab::read_campaign_file(file, plugins);
    auto db = store::database::open(a.option("db"), store::schema_check::current,
                                    store::creation::refused);
    // One pass of a schedule at a time, from selection to the end of its campaign: two passes
    // at once (the timer and a hand-started one, two schedulers) would calibrate the same
    // assets twice. The lock is a file beside a SQLite store (or under the campaigns' directory)
    // and, on PostgreSQL, an advisory lock every bench sharing the server sees.
    std::unique_ptr<lab::campaign_lock> pass;
    const fs::path lock_dir =
        (db->kind() == store::engine::sqlite
             ? fs::absolute(db->locator()).parent_path()
             : (out_dir.empty() ? fs::path("campaigns") : out_dir.parent_path())) /
        "schedule-locks" / sequencer::sanitised_dir_name(def.id);
    try {
        pass = std::make_unique<lab::campaign_lock>(*db, "schedule " + def.id, lock_dir);
    } catch (const lab::campaign_refused& e) {
        err << "error: schedule " << def.id << ": another pass of it is running (" << e.what()
            << ")\n";
        return static_cast<int>(sequencer::exit_invalid);
    }
    const auto now = std::chrono::floor<std::chrono::seconds>(std::chrono::system_clock::now());
    std::set<std::string> due;
    for (const auto& d : lab::due_assets(*db, now, within)) due.insert(d.asset_id);
    const auto selected = lab::resolve_campaign_items(*db, def);
    std::vector<lab::campaign_item> items;
    for (auto it : selected)
        if (due.count(it.asset_id)) {
            it.position = static_cast<int>(items.size()) + 1;
            items.push_back(std::move(it));
        }
    const std::string by = lab::utc_text(static_cast<double>((now + within).time_since_epoch().count()));
    if (items.empty()) {
        out << "schedule " << def.id << ": nothing due by " << by << " among the "
            << selected.size() << (selected.size() == 1 ? " asset" : " assets") << " it selects in "
            << store::printable_locator(db->locator()) << '\n';
        return static_cast<int>(sequencer::exit_pass);
    }
    lab::check_campaign_inputs(plugins, def, items);
    const traceability_outcome trace = guard_campaign(def, plugins, a, out);
    def.id += "-" + utc_stamp();
    const fs::path dir = out_dir.empty() ? fs::path("campaigns") / def.id : out_dir;
    out << "schedule " << file << ": " << items.size() << " of " << selected.size()
        << (selected.size() == 1 ? " asset" : " assets") << " due by " << by << ", campaign "
        << def.id << '\n';
    return start_campaign(*db, plugins, def, items, trace, dir, a, in, out, err);
}

volatile std::sig_atomic_t stop_requested = 0;
extern "C" void request_stop(int) { stop_requested = 1; }

/// The seconds of a --check-every value: digits then m, h or d; 1 minute to 30 days.
std::chrono::seconds parse_period(const std::string& text) {
    const std::string expected =
        "--check-every: expects a whole number of minutes, hours or days such as 30m, 1h or 1d "
        "(1m to 30d), got \"" + text + "\"";
    if (text.size() < 2 || text.size() > 8) throw usage_error(expected);
    const char unit = text.back();
    const std::string digits = text.substr(0, text.size() - 1);
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.front() == '0')
        throw usage_error(expected);
    const long long per = unit == 'm' ? 60 : unit == 'h' ? 3600 : unit == 'd' ? 86400 : 0;
    if (per == 0) throw usage_error(expected);
    const long long s = std::stoll(digits) * per;
    if (s < 60 || s > 30 * 86400) throw usage_error(expected);
    return std::chrono::seconds(s);
}

}  // namespace

int schedule(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
             std::ostream& err) {
    return with_arguments(specs::schedule(), args, out, err, [&](const arguments& a) {
        if (a.positional[0] != "run")
            throw usage_error("unknown schedule action \"" + a.positional[0] + "\": expected run FILE");
        return schedule_once(a.positional[1], a, a.option("out"), in, out, err);
    });
}

int scheduler(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
              std::ostream& err) {
    return with_arguments(specs::scheduler(), args, out, err, [&](const arguments& a) {
        const std::chrono::seconds every = parse_period(a.option("check-every", "1h"));
        parse_within(a.option("within", "0d"));  // a bad value is refused before the first pass
        const fs::path parent = a.option("out").empty() ? fs::path("campaigns") : fs::path(a.option("out"));
        struct sigaction sa {};
        sa.sa_handler = request_stop;
        sigemptyset(&sa.sa_mask);
        stop_requested = 0;
        out << "triaxcal " << TRIAXCAL_VERSION << ": scheduler of " << a.positional[0]
            << ", checking every " << a.option("check-every", "1h") << ", campaigns under "
            << parent.string() << '\n';
        for (;;) {
            // Between passes SIGINT and SIGTERM end the scheduler; during a run, the run's own
            // handling brings the bench to its safe state and the run ends aborted (each run
            // puts this handler back when it ends).
            sigaction(SIGINT, &sa, nullptr);
            sigaction(SIGTERM, &sa, nullptr);
            if (stop_requested) break;
            int code = sequencer::exit_pass;
            try {
                code = schedule_once(a.positional[0], a, parent / ("pass-" + utc_stamp()), in,
                                     out, err);
            } catch (const usage_error&) {
                throw;
            } catch (const error& e) {
                err << "error: " << e.what() << '\n';
                code = sequencer::exit_error;
            }
            out.flush();
            if (code == sequencer::exit_unsafe || code == sequencer::exit_aborted) {
                out << "scheduler: stopped: "
                    << (code == sequencer::exit_unsafe ? "the bench may not be safe"
                                                       : "a run was aborted")
                    << " (exit code " << code << ")\n";
                return code;
            }
            if (stop_requested) {
                // The signal came during the pass but outside its runs (selecting, recording):
                // the pass went on until it ended.
                out << "scheduler: stopped by a signal received during a pass; the pass has "
                       "ended (exit code "
                    << code << ")\n";
                return code;
            }
            out << "scheduler: next pass at "
                << lab::utc_text(static_cast<double>(std::time(nullptr) + every.count())) << '\n';
            out.flush();
            for (auto waited = std::chrono::seconds(0); waited < every && !stop_requested;
                 waited += std::chrono::seconds(1))
                ::sleep(1);
            if (stop_requested) break;
        }
        out << "scheduler: stopped by signal between passes; no run was in progress\n";
        return static_cast<int>(sequencer::exit_pass);
    });
}

int campaign(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
             std::ostream& err) {
    return with_arguments(specs::campaign(), args, out, err, [&](const arguments& a) {
        const std::string action = a.positional[0];
        const bool json = a.option("format") == "json";
        if (action == "run") {
            require_count(a, 2, "campaign run takes a campaign FILE");
            registry::plugin_registry plugins(registry::plugin_registry::default_search_path());
            // Everything is checked before the store is written or anything moves.
            const lab::campaign_definition def = lab::read_campaign_file(a.positional[1], plugins);
            auto db = store::database::open(a.option("db"), store::schema_check::current,
                                              store::creation::refused);
            const auto items = lab::resolve_campaign_items(*db, def);
            lab::check_campaign_inputs(plugins, def, items);
            const traceability_outcome trace = guard_campaign(def, plugins, a, out);
            return start_campaign(*db, plugins, def, items, trace, a.option("out"), a, in, out, err);
        }
        if (action == "resume") {
            require_count(a, 2, "campaign resume takes a campaign ID");
            refuse_run_options(a, "resume");
            auto db = store::database::open(a.option("db"), store::schema_check::current,
                                              store::creation::refused);
            lab::campaign_row row = lab::require_campaign(*db, a.positional[1]);
            return refusing(err, [&] {
                if (row.status == "finished") {
                    out << "campaign " << row.id << " is finished (" << row.finished_utc
                        << "); nothing to resume\n";
                    lab::print_campaign_summary(lab::summarise_campaign(row), out);
                    return lab::campaign_exit_code(row);
                }
                registry::plugin_registry plugins(registry::plugin_registry::default_search_path());
                const std::string text = yaml_check::read_text(row.file);
                if (recordset::sha256_hex(text) != row.file_sha256)
                    throw lab::campaign_refused(
                        row.file + " has changed since campaign " + row.id +
                        " started (its SHA-256 differs from the one recorded): restore it to "
                        "resume the campaign as it was planned; nothing done");
                const lab::campaign_definition def = lab::parse_campaign(text, row.file, plugins);
                // The references are checked again: they may have fallen due since the start.
                const traceability_outcome trace = guard_campaign(def, plugins, a, out);
                lab::campaign_lock lock(*db, row.id, row.out_dir);
                row = lab::require_campaign(*db, row.id);  // as it is now that it is ours
                lab::set_campaign_status(*db, row.id, "running");
                out << "triaxcal " << TRIAXCAL_VERSION << ": resuming campaign " << row.id << ", "
                    << done_count(row) << " of " << row.items.size() << " DUTs done, output "
                    << row.out_dir << '\n';
                return lab::run_campaign(*db, plugins, def, row, settings_of(a, trace, in, out, err),
                                         in, out, err);
            });
        }
        if (action == "list") {
            require_count(a, 1, "campaign list takes no argument");
            refuse_run_options(a, "list");
            auto db = store::database::open(a.option("db"), store::schema_check::current,
                                              store::creation::refused);
            const auto all = lab::list_campaigns(*db);
            if (json) {
                nlohmann::json j = nlohmann::json::array();
                for (const auto& c : all) j.push_back(row_json(c));
                out << j.dump(2) << '\n';
                return static_cast<int>(sequencer::exit_pass);
            }
            out << std::left << std::setw(24) << "id" << std::setw(10) << "status" << std::setw(12)
                << "done" << std::setw(22) << "started" << "output\n";
            for (const auto& c : all)
                out << std::setw(24) << c.id << std::setw(10) << c.status << std::setw(12)
                    << (std::to_string(done_count(c)) + "/" + std::to_string(c.items.size()))
                    << std::setw(22) << c.started_utc << c.out_dir << '\n';
            return static_cast<int>(sequencer::exit_pass);
        }
        if (action == "show") {
            require_count(a, 2, "campaign show takes a campaign ID");
            refuse_run_options(a, "show");
            auto db = store::database::open(a.option("db"), store::schema_check::current,
                                              store::creation::refused);
            const lab::campaign_row row = lab::require_campaign(*db, a.positional[1]);
            if (json) {
                out << row_json(row).dump(2) << '\n';
                return static_cast<int>(sequencer::exit_pass);
            }
            out << "campaign " << row.id << (row.name.empty() ? "" : " \"" + row.name + "\"") << ": "
                << row.status << ", started " << row.started_utc
                << (row.finished_utc.empty() ? "" : ", ended " + row.finished_utc) << "\n  file "
                << row.file << "\n  output " << row.out_dir << ", seed " << row.seed << '\n';
            lab::print_campaign_summary(lab::summarise_campaign(row), out);
            return static_cast<int>(sequencer::exit_pass);
        }
        throw usage_error("unknown campaign action \"" + action +
                          "\": expected run, resume, list or show");
    });
}

}  // namespace triaxcal::cli
