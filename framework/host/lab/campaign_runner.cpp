#include "lab/campaign_runner.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <soci/soci.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <ostream>

#include "lab/calibrations.hpp"
#include "lab/campaign_summary.hpp"
#include "lua/procedure_runner.hpp"
#include "procedure/loader.hpp"
#include "recordset/sha256.hpp"
#include "sequencer/resume_inputs.hpp"
#include "sequencer/run_directory.hpp"
#include "triaxcal/output_file.hpp"
#include "triaxcal/results_json.hpp"
#include "triaxcal/yaml_check.hpp"

#include <algorithm>
#include <cmath>

namespace triaxcal::lab {

namespace fs = std::filesystem;

campaign_refused::~campaign_refused() = default;

namespace {

constexpr const char* lock_file = "campaign.lock";

std::string two_digits(int n) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%02d", n);
    return buf;
}

/// OUT/<nn>-<asset>, or with `attempt` > 1 OUT/<nn>-<asset>-<attempt>.
fs::path item_dir(const fs::path& out, const campaign_item_row& i, int attempt) {
    std::string name = two_digits(i.position) + "-" + sequencer::sanitised_dir_name(i.asset_id);
    if (attempt > 1) name += "-" + std::to_string(attempt);
    return out / name;
}

/// The procedure's limits and reports replaced by the campaign's, said in the results' notes.
void apply_campaign(const campaign_definition& def, sequencer::run_inputs& in) {
    if (def.limits_given) in.proc.limits = def.limits;
    if (def.reports_given) in.proc.reports = def.reports;
    if (def.limits_given || def.reports_given)
        in.notes.push_back(std::string("the ") +
                           (def.limits_given && def.reports_given ? "limits and reports"
                            : def.limits_given                    ? "limits"
                                                                  : "reports") +
                           " of campaign " + def.id + " (" + def.file + ") replace the procedure's");
}

/// The DUT file a run of asset `asset` uses: `file` itself when its id is the asset's, else a
/// copy with `id:` set to the asset id in OUT/duts/ (a DUT file shared by a model names one id).
std::string dut_file_for(const std::string& file, const std::string& asset, const fs::path& out) {
    const dut_description d = procedure::load_dut(file);
    if (d.id == asset) return file;
    YAML::Node root = YAML::LoadFile(file);
    root["id"] = asset;
    YAML::Emitter e;
    e << root;
    const fs::path copy = out / "duts" / (sequencer::sanitised_dir_name(asset) + ".yaml");
    fs::create_directories(copy.parent_path());
    write_file_atomically(copy, "# " + file + " for asset " + asset +
                                    " (written by triaxcal campaign: its id is the asset's)\n" +
                                    e.c_str() + "\n");
    return copy.string();
}

/// The reason a done item did not pass: each check that did not pass, one per line.
std::string reasons_of(const calibration_result& r) {
    std::string s;
    char buf[400];
    for (const auto& c : r.conformity) {
        if (c.outcome == verdict::pass) continue;
        const std::string lo = c.lower ? yaml_check::format_significant(*c.lower, 6) : "-inf";
        const std::string hi = c.upper ? yaml_check::format_significant(*c.upper, 6) : "+inf";
        std::snprintf(buf, sizeof buf, "%s: %s at %g Hz = %s, tolerance [%s, %s]%s", to_string(c.outcome),
                      c.quantity.c_str(), c.frequency_hz,
                      yaml_check::format_significant(c.value, 6).c_str(), lo.c_str(), hi.c_str(),
                      std::isfinite(c.expanded)
                          ? (" (U " + yaml_check::format_significant(c.expanded, 2) + ", k = " +
                             yaml_check::format_significant(c.coverage_factor, 3) + ")").c_str()
                          : " (U not known)");
        s += (s.empty() ? "" : "\n") + std::string(buf);
    }
    for (const auto& n : r.notes)
        if (n.rfind("inconclusive:", 0) == 0) s += (s.empty() ? "" : "\n") + n;
    return s;
}

long long lock_key(const std::string& id) {
    const std::string h = recordset::sha256_hex("triaxcal-campaign:" + id);
    return static_cast<long long>(std::stoull(h.substr(0, 15), nullptr, 16));
}

std::string holder(const fs::path& lock) {
    std::ifstream in(lock);
    std::string pid;
    std::getline(in, pid);
    return pid.empty() ? std::string() : " (pid " + pid + ")";
}

/// Records the finished run in `dir` as item `i`'s calibration and marks the item done, in one
/// transaction; results recorded already (a kill after the commit is impossible, but a `db
/// record` by hand is not) are linked instead of recorded twice.
void record_item(store::database& db, const campaign_row& row, campaign_item_row& i,
                 const fs::path& dir, const campaign_settings& s, std::ostream& out) {
    calibration_record c = describe_run(dir, "as-found", s.operator_name);
    c.asset_id = i.asset_id;
    const results_document doc = read_results_file(dir / "results.json");
    i.verdict = c.verdict;
    i.reason = reasons_of(doc.result);
    i.finished_utc = store::now_utc();
    if (const auto existing = calibration_with_results(db, c.results_sha256)) {
        i.calibration_id = *existing;
        finish_item_alone(db, row.id, i);
        out << "campaign " << row.id << ": " << i.asset_id << " " << i.verdict
            << "; its results were recorded already, as calibration " << *existing << '\n';
    } else {
        const long long id = record_calibration_then(db, c, [&](long long cal) {
            i.calibration_id = cal;
            finish_item_in(db, row.id, i);
        });
        out << "campaign " << row.id << ": " << i.asset_id << " " << i.verdict
            << ", recorded calibration " << id << " in " << store::printable_locator(db.locator())
            << '\n';
    }
    i.status = "done";
}

bool is_lua(const campaign_definition& def) { return fs::path(def.procedure).extension() == ".lua"; }

/// A Lua procedure's run of one DUT, with the campaign's limits and reports.
lua::procedure_request lua_request(const campaign_definition& def, const std::string& dut) {
    lua::procedure_request r;
    r.script = def.procedure;
    r.bench_override = def.bench;
    r.dut_overrides = {dut};
    r.library_directory = lua::default_library_directory();
    if (def.limits_given) r.limits_override = def.limits;
    if (def.reports_given) r.reports_override = def.reports;
    return r;
}

/// The Lua outcome of a one-DUT run as a run's, for the same end lines.
sequencer::run_outcome as_run_outcome(const lua::procedure_outcome& lo) {
    sequencer::run_outcome o;
    o.code = lo.code;
    if (!lo.duts.empty()) {
        o.result = lo.duts.front().result;
        o.reports_written = lo.duts.front().report_failures.empty();
        o.records = lo.duts.front().records;
    }
    if (!lo.message.empty()) o.records = lo.records;
    o.message = lo.message;
    o.bench_safe = lo.bench_safe;
    o.unsafe_reason = lo.unsafe_reason;
    o.end_note = lo.end_note;
    return o;
}

bool resumable(const registry::plugin_registry& plugins, const campaign_definition& def,
               const fs::path& dir, std::string& why) {
    std::error_code ec;
    if (!fs::is_regular_file(dir / "recordset.yaml", ec)) {
        why = "holds no record set";
        return false;
    }
    if (is_lua(def)) {
        why = "is a Lua procedure's run, which cannot be resumed (a script decides its steps as "
              "it runs)";
        return false;
    }
    try {
        const auto src = sequencer::resume_inputs(dir);
        std::vector<std::string> differences;
        (void)sequencer::load_resumed_inputs(plugins, src, "", "", differences);
        return true;
    } catch (const std::exception& e) {
        why = std::string("cannot be resumed: ") + e.what();
        return false;
    }
}

}  // namespace

campaign_row new_campaign(const campaign_definition& def, const std::vector<campaign_item>& items,
                          const fs::path& out_dir, unsigned long long seed) {
    campaign_row r;
    r.id = def.id;
    r.name = def.name;
    r.file = fs::absolute(def.file).lexically_normal().string();
    r.file_sha256 = def.file_sha256;
    r.status = "running";
    r.started_utc = store::now_utc();
    r.out_dir = fs::absolute(out_dir).lexically_normal().string();
    r.seed = seed;
    for (const auto& i : items) {
        campaign_item_row x;
        x.position = i.position;
        x.asset_id = i.asset_id;
        x.dut_file = fs::absolute(i.dut_file).lexically_normal().string();
        r.items.push_back(std::move(x));
    }
    return r;
}

void check_campaign_inputs(registry::plugin_registry& plugins, const campaign_definition& def,
                           const std::vector<campaign_item>& items) {
    std::vector<diagnostic> diags;
    std::vector<std::string> seen;  // one check per distinct DUT file: the rest is the same
    for (const auto& i : items) {
        if (std::find(seen.begin(), seen.end(), i.dut_file) != seen.end()) continue;
        seen.push_back(i.dut_file);
        try {
            if (is_lua(def)) {
                (void)lua::plan_procedure(plugins, lua_request(def, i.dut_file));  // plan mode
                continue;
            }
            sequencer::run_inputs in =
                sequencer::load_run_inputs(plugins, def.procedure, def.bench, i.dut_file);
            apply_campaign(def, in);
        } catch (const validation_error& e) {
            for (const auto& d : e.diagnostics())
                if (std::find_if(diags.begin(), diags.end(), [&](const diagnostic& x) {
                        return x.str() == d.str();
                    }) == diags.end())
                    diags.push_back(d);
        }
    }
    if (!diags.empty()) throw validation_error(std::move(diags));
}

campaign_lock::campaign_lock(store::database& db, const std::string& id, const fs::path& out_dir)
    : db_(db) {
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec) throw campaign_refused(out_dir.string() + ": cannot create it: " + ec.message());
    const fs::path lock = out_dir / lock_file;
    fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd_ < 0)
        throw campaign_refused("cannot create " + lock.string() + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const int e = errno;
        ::close(fd_);
        fd_ = -1;
        if (e == EWOULDBLOCK)
            throw campaign_refused("campaign " + id + " is being run by another process" +
                                   holder(lock) + " (it holds " + lock.string() +
                                   "); one process per campaign: nothing done");
        throw campaign_refused("cannot lock " + lock.string() + ": " + std::strerror(e));
    }
    if (db.kind() == store::engine::postgresql) {
        key_ = lock_key(id);
        int got = 0;
        store::guarded(db, "locking campaign " + id, [&] {
            db.session() << "SELECT CASE WHEN pg_try_advisory_lock(:k) THEN 1 ELSE 0 END",
                soci::use(key_), soci::into(got);
        });
        if (!got) {
            ::close(fd_);
            fd_ = -1;
            throw campaign_refused("campaign " + id + " is being run by another process on " +
                                   store::printable_locator(db.locator()) +
                                   " (it holds the campaign's lock); one process per campaign: "
                                   "nothing done");
        }
        advisory_ = true;
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
        // the pid is a courtesy for the message of a second process; the lock is what matters
    }
}

campaign_lock::~campaign_lock() {
    if (advisory_) {
        try {
            int released = 0;
            db_.session() << "SELECT CASE WHEN pg_advisory_unlock(:k) THEN 1 ELSE 0 END",
                soci::use(key_), soci::into(released);
        } catch (...) {
            // the server ends the lock with the connection
        }
    }
    if (fd_ >= 0) ::close(fd_);
}

int campaign_exit_code(const campaign_row& row) {
    int code = sequencer::exit_pass;
    for (const auto& i : row.items) {
        verdict v = verdict::not_set;
        if (i.status == "done" && parse_verdict(i.verdict, v) &&
            sequencer::exit_code_of(v) == sequencer::exit_fail)
            code = sequencer::exit_fail;
    }
    return code;
}

int run_campaign(store::database& db, registry::plugin_registry& plugins,
                 const campaign_definition& def, campaign_row& row, const campaign_settings& s,
                 std::istream& in, std::ostream& out, std::ostream& err) {
    const fs::path out_dir = row.out_dir;
    sequencer::signal_guard signals;  // Ctrl-C at a swap prompt stops the campaign cleanly
    sequencer::console_host console(s.console, in, out, err);
    const int n = static_cast<int>(row.items.size());
    int worst_error = sequencer::exit_pass;  // a report that failed on a DUT whose results exist
    const auto stop = [&](int code, const std::string& why) {
        set_campaign_status(db, row.id, "aborted");
        err << "campaign " << row.id << " stopped: " << why << "; the DUTs done so far are "
            << "recorded, `triaxcal campaign resume " << row.id << "` continues\n";
        return code;
    };
    for (auto& item : row.items) {
        if (item.status == "done" || item.status == "skipped") continue;
        out << "\ncampaign " << row.id << ": DUT " << item.position << "/" << n << ", asset "
            << item.asset_id << '\n';
        fs::path dir;
        bool resume = false;
        std::error_code ec;
        if (item.status == "running" && !item.run_dir.empty()) {
            // Interrupted: finished but not recorded, resumable, or kept and started afresh.
            const fs::path old = item.run_dir;
            std::string why;
            if (fs::is_regular_file(old / "results.json", ec)) {
                out << "  " << old.string() << " finished before the interruption; recording it\n";
                record_item(db, row, item, old, s, out);
                continue;
            }
            if (resumable(plugins, def, old, why)) {
                dir = old;
                resume = true;
                out << "  resuming the interrupted run in " << dir.string() << '\n';
            } else if (fs::exists(old, ec)) {
                item.earlier_run_dirs.push_back(old.string());
                out << "  the interrupted run's directory " << old.string() << " " << why
                    << ": kept as it is, the DUT is run again in a fresh directory\n";
            }
        }
        if (dir.empty()) {
            for (int attempt = 1;; ++attempt) {
                dir = item_dir(out_dir, item, attempt);
                if (!fs::exists(fs::symlink_status(dir, ec))) break;
                if (std::find(item.earlier_run_dirs.begin(), item.earlier_run_dirs.end(),
                              dir.string()) == item.earlier_run_dirs.end())
                    item.earlier_run_dirs.push_back(dir.string());
            }
        }
        try {
            console.prompt("DUT " + std::to_string(item.position) + "/" + std::to_string(n) +
                           ": put " + item.asset_id + " on the fixture" +
                           (resume ? " again (its run resumes)" : ""));
        } catch (const aborted& e) {
            return stop(sequencer::exit_aborted, std::string("aborted: ") + e.what());
        }
        // The settings of this DUT's run (Lua or YAML), and what follows it: its calibration and
        // verdict recorded, or the campaign stopped (a run that did not finish, an unsafe bench).
        sequencer::run_settings rs;
        rs.console = s.console;
        rs.monte_carlo = s.monte_carlo;
        rs.traceability = s.traceability;
        rs.override_note = s.override_note;
        rs.out_dir = dir;
        const auto after_run = [&](const sequencer::run_outcome& outcome) -> std::optional<int> {
            if (s.print_run) s.print_run(outcome, dir);
            if (!fs::is_regular_file(dir / "results.json", ec))
                return stop(outcome.code == sequencer::exit_pass || outcome.code == sequencer::exit_fail
                                ? static_cast<int>(sequencer::exit_error)
                                : outcome.code,
                            "the run of " + item.asset_id + " did not finish (its records are kept in " +
                                dir.string() + ")");
            if (outcome.code != sequencer::exit_pass && outcome.code != sequencer::exit_fail)
                worst_error = outcome.code;
            record_item(db, row, item, dir, s, out);
            if (!outcome.bench_safe) return stop(sequencer::exit_unsafe, "the bench may not be safe");
            return std::nullopt;
        };
        if (is_lua(def)) {
            const std::string dut = dut_file_for(item.dut_file, item.asset_id, out_dir);
            const lua::procedure_request r = lua_request(def, dut);
            const lua::procedure_plan plan = lua::plan_procedure(plugins, r);
            rs.seed = row.seed + static_cast<unsigned long long>(item.position) - 1;
            item.run_dir = dir.string();
            item.started_utc = store::now_utc();
            item.status = "running";
            start_item(db, row.id, item);
            out << "  " << plan.step_count() << " steps, " << plan.bench_time_s()
                << " s of bench time (planned), seed " << rs.seed << ", output " << dir.string() << '\n';
            if (const auto code = after_run(
                    as_run_outcome(lua::run_procedure(plugins, r, plan, rs, in, out, err))))
                return *code;
            continue;
        }
        sequencer::run_inputs inputs;
        std::vector<std::string> differences;
        if (resume) {
            const auto src = sequencer::resume_inputs(dir);
            inputs = sequencer::load_resumed_inputs(plugins, src, "", "", differences);
            rs.resume = true;
            rs.seed = src.meta.seed;
        } else {
            const std::string dut = dut_file_for(item.dut_file, item.asset_id, out_dir);
            inputs = sequencer::load_run_inputs(plugins, def.procedure, def.bench, dut);
            rs.seed = row.seed + static_cast<unsigned long long>(item.position) - 1;
        }
        apply_campaign(def, inputs);
        item.run_dir = dir.string();
        item.started_utc = store::now_utc();
        item.status = "running";
        start_item(db, row.id, item);
        out << "  " << inputs.steps.steps.size() << " steps, " << inputs.steps.total_bench_time_s()
            << " s of bench time, seed " << rs.seed << ", output " << dir.string() << '\n';
        for (const auto& note : differences) out << "  note: " << note << '\n';
        if (const auto code = after_run(sequencer::execute_run(plugins, inputs, rs, in, out, err)))
            return *code;
    }
    set_campaign_status(db, row.id, "finished");
    row.status = "finished";
    const campaign_summary summary = summarise_campaign(row);
    print_campaign_summary(summary, out);
    out << "summary: " << write_campaign_summary(summary, out_dir).string() << '\n';
    return worst_error != sequencer::exit_pass ? worst_error : campaign_exit_code(row);
}

}  // namespace triaxcal::lab
