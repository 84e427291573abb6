// Campaigns through the command line, on SQLite and on PostgreSQL (docs/campaigns.md).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <algorithm>
#include <map>
#include <set>

#include <soci/soci.h>

#include "run_helpers.hpp"
#include "store/database.hpp"
#include "store_fixture.hpp"

namespace triaxcal::test {
namespace {

namespace fs = std::filesystem;
using it::triaxcal_cli;

class campaign_cli : public store_test {
protected:
    void SetUp() override {
        store_test::SetUp();
        if (IsSkipped()) return;
        // Three simulated DUTs: two good MEMS sensors (one DUT file by model) and one whose S_yy
        // is 5 % low.
        const fs::path assets = dir / "assets.csv";
        std::ofstream(assets) << "id,serial,model,kind,manufacturer,owner,location,interval_days\n"
                                 "M-1,S1,MEMS-3A,dut,sim,lab,sim bench,365\n"
                                 "M-2,S2,MEMS-3A,dut,sim,lab,sim bench,365\n"
                                 "M-3,S3,MEMS-3B,dut,sim,lab,sim bench,365\n"
                                 // The sim bench's reference instruments (its asset: keys), in
                                 // calibration by their bench-file certificates.
                                 "LDV-0001,LDV-5000-0815,LDV,reference,Acme,lab,sim bench,730\n"
                                 "DAQ-0007,DG24-0007,DAQ,reference,Acme,lab,sim bench,730\n";
        auto r = triaxcal_cli({"asset", "import", assets.string(), "--db", locator});
        ASSERT_EQ(r.code, 0) << r.err;
        std::ifstream good_in(it::source("examples/duts/mems-sim.yaml"));
        std::string dut((std::istreambuf_iterator<char>(good_in)), {});
        const auto at = dut.find("[-0.008, 0.987, 0.014]");
        ASSERT_NE(at, std::string::npos);
        dut.replace(at, 22, "[-0.008, 0.950, 0.014]");
        std::ofstream(dir / "low-syy.yaml") << dut;
        // A short sweep: four positions at one frequency.
        std::ifstream proc_in(it::source("examples/campaigns/qualification-sweep.yaml"));
        std::string proc((std::istreambuf_iterator<char>(proc_in)), {});
        proc.replace(proc.find("[2, 6]"), 6, "[4]");
        proc.replace(proc.find("bench: ../benches/sim.yaml"), 26,
                     "bench: " + it::source("examples/benches/sim.yaml"));
        proc.replace(proc.find("dut: ../duts/mems-sim.yaml"), 26,
                     "dut: " + it::source("examples/duts/mems-sim.yaml"));
        std::ofstream(dir / "sweep.yaml") << proc;
        std::ofstream(dir / "campaign.yaml")
            << "format: triaxcal-campaign/1\nid: Q-1\nname: three sensors\n"
               "duts:\n  - M-1\n  - M-2\n  - {asset: M-3, dut: low-syy.yaml}\n"
               "dut_files:\n  MEMS-3A: " << it::source("examples/duts/mems-sim.yaml") << "\n"
               "procedure: sweep.yaml\nbench: " << it::source("examples/benches/sim.yaml") << "\n"
               "limits: {main_tolerance_percent: 3, transverse_max_percent: 2.5}\n";
    }

    long long calibration_rows() {
        auto r = triaxcal_cli({"campaign", "show", "Q-1", "--db", locator, "--format", "json"});
        long long n = 0;
        for (const char* a : {"M-1", "M-2", "M-3"}) {
            auto s = triaxcal_cli({"asset", "show", a, "--db", locator, "--format", "json"});
            n += static_cast<long long>(nlohmann::json::parse(s.out)["calibrations"].size());
        }
        return n;
    }
};

TEST_P(campaign_cli, a_whole_campaign_records_each_dut_and_summarises_them) {
    const fs::path out = dir / "out";
    auto r = triaxcal_cli({"campaign", "run", (dir / "campaign.yaml").string(), "--yes", "--quiet",
                           "--db", locator, "--out", out.string()});
    ASSERT_EQ(r.code, 1) << r.out << r.err;  // M-3 fails
    EXPECT_NE(r.out.find("recorded calibration"), std::string::npos) << r.out;
    const auto summary = it::read_json(out / "campaign-summary.json");
    EXPECT_EQ(summary["items"], 3);
    EXPECT_EQ(summary["done"], 3);
    EXPECT_EQ(summary["verdicts"]["pass"].get<int>() + summary["verdicts"]["conditional-pass"].get<int>(), 2);
    EXPECT_NEAR(summary["yield"].get<double>(), 2.0 / 3, 1e-12);
    // Each distribution against the three results.json.
    std::map<std::pair<double, int>, std::vector<double>> values;
    for (const char* d : {"01-M-1", "02-M-2", "03-M-3"}) {
        const auto res = it::read_json(out / d / "results.json");
        EXPECT_EQ(res["dut"]["id"], std::string(d).substr(3)) << d;  // the asset id, from a shared DUT file too
        for (const auto& p : res["points"])
            for (int a = 0; a < 3; ++a)
                values[{p["frequency_hz"].get<double>(), a}].push_back(p["sensitivity"][a][a].get<double>());
    }
    ASSERT_EQ(summary["main_sensitivities"].size(), values.size());
    for (const auto& d : summary["main_sensitivities"]) {
        const std::string q = d["quantity"];
        const int axis = q == "S_xx" ? 0 : q == "S_yy" ? 1 : 2;
        const auto& v = values.at({d["frequency_hz"].get<double>(), axis});
        ASSERT_EQ(v.size(), 3u);
        const double mean = (v[0] + v[1] + v[2]) / 3;
        double ss = 0;
        for (double x : v) ss += (x - mean) * (x - mean);
        EXPECT_NEAR(d["mean"].get<double>(), mean, 1e-12);
        EXPECT_NEAR(d["standard_deviation"].get<double>(), std::sqrt(ss / 2), 1e-12);
        EXPECT_DOUBLE_EQ(d["min"].get<double>(), std::min({v[0], v[1], v[2]}));
        EXPECT_DOUBLE_EQ(d["max"].get<double>(), std::max({v[0], v[1], v[2]}));
    }
    ASSERT_EQ(summary["failures"].size(), 1u);
    EXPECT_EQ(summary["failures"][0]["asset"], "M-3");
    EXPECT_EQ(summary["failures"][0]["verdict"], "fail");
    const std::string reason = summary["failures"][0]["reasons"][0];
    EXPECT_NE(reason.find("fail: S_yy at 4 Hz = 0.95"), std::string::npos) << reason;
    EXPECT_NE(reason.find("tolerance [0.97, 1.03]"), std::string::npos) << reason;
    EXPECT_NE(r.out.find("failures and why:"), std::string::npos) << r.out;
    // The store: one calibration per DUT, each item done with its verdict and calibration.
    EXPECT_EQ(calibration_rows(), 3);
    r = triaxcal_cli({"campaign", "show", "Q-1", "--db", locator, "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto shown = nlohmann::json::parse(r.out);
    EXPECT_EQ(shown["status"], "finished");
    for (const auto& i : shown["items"]) {
        EXPECT_EQ(i["status"], "done");
        EXPECT_FALSE(i["calibration_id"].is_null());
    }
    EXPECT_EQ(shown["items"][2]["verdict"], "fail");
    // Run again: refused (the campaign exists), nothing added.
    r = triaxcal_cli({"campaign", "run", (dir / "campaign.yaml").string(), "--yes", "--quiet",
                      "--db", locator, "--out", (dir / "out2").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("campaign Q-1 exists already"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out2"));
    EXPECT_EQ(calibration_rows(), 3);
}

/// The triaxcal executable with a pipe on its standard input and output.
struct child {
    pid_t pid = -1;
    int to = -1, from = -1;
    std::string seen;
    /// Reads until `n` operator prompts (">>> ") have been printed; false at end of output.
    bool wait_prompts(int n) {
        char buf[4096];
        for (;;) {
            int count = 0;
            for (std::size_t at = 0; (at = seen.find(">>> ", at)) != std::string::npos; at += 4) ++count;
            if (count >= n) return true;
            const ssize_t got = ::read(from, buf, sizeof buf);
            if (got <= 0) return false;
            seen.append(buf, static_cast<std::size_t>(got));
        }
    }
    void answer() { (void)!::write(to, "\n", 1); }
};

child spawn(const std::vector<std::string>& args) {
    int in[2], out[2];
    EXPECT_EQ(::pipe(in), 0);
    EXPECT_EQ(::pipe(out), 0);
    child c;
    c.pid = ::fork();
    if (c.pid == 0) {
        ::dup2(in[0], 0);
        ::dup2(out[1], 1);
        ::close(in[1]);
        ::close(out[0]);
        const std::string exe = std::string(TRIAXCAL_BINARY_DIR) + "/bin/triaxcal";
        std::vector<char*> argv{const_cast<char*>(exe.c_str())};
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(exe.c_str(), argv.data());
        ::_exit(127);
    }
    ::close(in[0]);
    ::close(out[1]);
    c.to = in[1];
    c.from = out[0];
    return c;
}

TEST_P(campaign_cli, killed_mid_dut_it_resumes_with_nothing_repeated_or_lost) {
    const fs::path out = dir / "out";
    // Without --yes every swap and every mounting is a prompt: DUT 1 is prompts 1-5 (the swap,
    // four mountings), DUT 2's swap the 6th, its first mounting the 7th, its second the 8th.
    child c = spawn({"campaign", "run", (dir / "campaign.yaml").string(), "--quiet", "--db",
                     locator, "--out", out.string()});
    for (int p = 1; p <= 7; ++p) {
        ASSERT_TRUE(c.wait_prompts(p)) << c.seen;
        c.answer();
    }
    ASSERT_TRUE(c.wait_prompts(8)) << c.seen;  // DUT 2 has its first position's records
    // While it runs: a second run or a resume of the same campaign is refused, touching nothing.
    auto r = triaxcal_cli({"campaign", "resume", "Q-1", "--yes", "--db", locator});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("campaign Q-1 is being run by another process"), std::string::npos) << r.err;
    r = triaxcal_cli({"campaign", "run", (dir / "campaign.yaml").string(), "--yes", "--db",
                      locator, "--out", (dir / "other").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("campaign Q-1 exists already"), std::string::npos) << r.err;
    ::kill(c.pid, SIGKILL);
    int status = 0;
    ::waitpid(c.pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    ::close(c.to);
    ::close(c.from);

    const fs::path killed = out / "02-M-2";
    ASSERT_TRUE(fs::exists(killed / "recordset.yaml"));
    EXPECT_FALSE(fs::exists(killed / "results.json"));
    std::map<std::string, std::string> before;  // the killed DUT's records, byte for byte
    for (const auto& e : fs::recursive_directory_iterator(killed / "records")) {
        if (!e.is_regular_file()) continue;
        std::ifstream f(e.path(), std::ios::binary);
        before[e.path().string()] = std::string((std::istreambuf_iterator<char>(f)), {});
    }
    ASSERT_FALSE(before.empty());
    EXPECT_EQ(calibration_rows(), 1);  // DUT 1 only

    r = triaxcal_cli({"campaign", "resume", "Q-1", "--yes", "--quiet", "--db", locator});
    ASSERT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("resuming the interrupted run in " + fs::absolute(killed).lexically_normal().string()),
              std::string::npos) << r.out;
    for (const auto& [file, bytes] : before) {
        std::ifstream f(file, std::ios::binary);
        EXPECT_EQ(std::string((std::istreambuf_iterator<char>(f)), {}), bytes) << file;
    }
    EXPECT_TRUE(fs::exists(killed / "results.json"));
    EXPECT_EQ(calibration_rows(), 3);  // one per DUT: nothing repeated, nothing lost
    const auto summary = it::read_json(out / "campaign-summary.json");
    EXPECT_EQ(summary["done"], 3);
    // Resuming a finished campaign does nothing.
    r = triaxcal_cli({"campaign", "resume", "Q-1", "--yes", "--db", locator});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.out.find("is finished"), std::string::npos) << r.out;
    EXPECT_EQ(calibration_rows(), 3);
}

/// Puts item `position` back to "running" in `run_dir` and deletes its calibration: the state a
/// kill leaves between the item starting (or its run finishing) and its calibration's commit.
void interrupt_item(const std::string& locator, int position, const std::string& run_dir) {
    auto db = store::database::open(locator);
    soci::session& s = db->session();
    long long cal = 0;
    s << "SELECT calibration_id FROM campaign_items WHERE campaign_id = 'Q-1' AND position = :p",
        soci::use(position), soci::into(cal);
    s << "UPDATE campaign_items SET status = 'running', verdict = NULL, calibration_id = NULL, "
         "run_dir = :d WHERE campaign_id = 'Q-1' AND position = :p",
        soci::use(run_dir), soci::use(position);
    // As if the calibration's transaction had never committed: its due date goes with it.
    s << "UPDATE assets SET current_due_id = NULL, current_due_utc = NULL WHERE current_due_id IN "
         "(SELECT id FROM due_dates WHERE calibration_id = :c)",
        soci::use(cal);
    s << "DELETE FROM due_dates WHERE calibration_id = :c", soci::use(cal);
    s << "DELETE FROM calibration_points WHERE calibration_id = :c", soci::use(cal);
    s << "DELETE FROM calibrations WHERE id = :c", soci::use(cal);
    s << "UPDATE campaigns SET status = 'aborted' WHERE id = 'Q-1'";
}

TEST_P(campaign_cli, a_run_finished_but_not_recorded_is_recorded_not_repeated) {
    const fs::path out = dir / "out";
    auto r = triaxcal_cli({"campaign", "run", (dir / "campaign.yaml").string(), "--yes", "--quiet",
                           "--db", locator, "--out", out.string()});
    ASSERT_EQ(r.code, 1) << r.err;
    const std::string results_before = it::read_json(out / "02-M-2" / "results.json").dump();
    interrupt_item(locator, 2, fs::absolute(out / "02-M-2").lexically_normal().string());
    EXPECT_EQ(calibration_rows(), 2);
    r = triaxcal_cli({"campaign", "resume", "Q-1", "--yes", "--quiet", "--db", locator});
    ASSERT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("finished before the interruption; recording it"), std::string::npos) << r.out;
    EXPECT_EQ(it::read_json(out / "02-M-2" / "results.json").dump(), results_before);  // not re-run
    EXPECT_FALSE(fs::exists(out / "02-M-2-2"));
    EXPECT_EQ(calibration_rows(), 3);
}

TEST_P(campaign_cli, a_directory_that_cannot_be_resumed_is_kept_and_the_dut_run_afresh) {
    const fs::path out = dir / "out";
    auto r = triaxcal_cli({"campaign", "run", (dir / "campaign.yaml").string(), "--yes", "--quiet",
                           "--db", locator, "--out", out.string()});
    ASSERT_EQ(r.code, 1) << r.err;
    // Killed as it started: a directory holding a lock file and no record set.
    const fs::path stale = fs::absolute(out / "03-M-3-stale").lexically_normal();
    fs::create_directories(stale);
    std::ofstream(stale / "run.lock") << "12345\n";
    interrupt_item(locator, 3, stale.string());
    r = triaxcal_cli({"campaign", "resume", "Q-1", "--yes", "--quiet", "--db", locator});
    ASSERT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find(stale.string() + " holds no record set: kept as it is"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(stale / "run.lock"));
    // 03-M-3 (the first attempt's name) is taken, so the new run goes to 03-M-3-2.
    EXPECT_TRUE(fs::exists(out / "03-M-3-2" / "results.json"));
    EXPECT_EQ(calibration_rows(), 3);
    r = triaxcal_cli({"campaign", "show", "Q-1", "--db", locator, "--format", "json"});
    const auto shown = nlohmann::json::parse(r.out);
    const auto& earlier = shown["items"][2]["earlier_run_dirs"];
    EXPECT_NE(std::find(earlier.begin(), earlier.end(), stale.string()), earlier.end()) << earlier;
    EXPECT_EQ(shown["items"][2]["verdict"], "fail");
}

TEST_P(campaign_cli, a_lua_batch_records_each_registered_dut) {
    // The shipped DUT assets (the fixture has the bench's reference instruments already).
    std::ifstream shipped(it::source("examples/assets/assets.csv"));
    std::ofstream duts(dir / "duts.csv");
    for (std::string line; std::getline(shipped, line);)
        if (line.rfind("LDV-0001,", 0) != 0 && line.rfind("DAQ-0007,", 0) != 0) duts << line << '\n';
    duts.close();
    auto r = triaxcal_cli({"asset", "import", (dir / "duts.csv").string(), "--db", locator});
    ASSERT_EQ(r.code, 0) << r.err;
    r = triaxcal_cli({"run", it::source("procedures/qualification.lua"), "--yes", "--quiet", "--db",
                      locator, "--out", (dir / "lua").string()});
    ASSERT_LE(r.code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("recorded calibration 1 of asset MEMS-SIM-0001"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("note: DUT PIEZO-SIM-0003 is not an asset"), std::string::npos) << r.out;
    r = triaxcal_cli({"asset", "show", "MEMS-SIM-0001", "--db", locator, "--format", "json"});
    EXPECT_EQ(nlohmann::json::parse(r.out)["calibrations"].size(), 1u);
}

TEST_P(campaign_cli, a_lua_procedure_runs_each_dut_under_the_campaigns_limits) {
    // qualification.lua declares limits{main_tolerance_percent = 3}: M-3 (S_yy 5 % low) would
    // fail; the campaign's ±6 % replaces them, so both pass.
    std::ofstream(dir / "lua-campaign.yaml")
        << "format: triaxcal-campaign/1\nid: Q-LUA\n"
           "duts:\n  - M-1\n  - {asset: M-3, dut: low-syy.yaml}\n"
           "dut_files:\n  MEMS-3A: " << it::source("examples/duts/mems-sim.yaml") << "\n"
           "procedure: " << it::source("procedures/qualification.lua") << "\nbench: "
        << it::source("examples/benches/sim.yaml") << "\n"
           "limits: {main_tolerance_percent: 6, transverse_max_percent: 2.5}\n";
    const fs::path out = dir / "out";
    auto r = triaxcal_cli({"campaign", "run", (dir / "lua-campaign.yaml").string(), "--yes", "--quiet",
                           "--db", locator, "--out", out.string()});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    const auto m3 = it::read_json(out / "02-M-3" / "results.json");
    EXPECT_EQ(m3["dut"]["id"], "M-3");
    EXPECT_EQ(m3["verdict"], "pass");
    const auto summary = it::read_json(out / "campaign-summary.json");
    EXPECT_EQ(summary["done"], 2);
    EXPECT_EQ(summary["verdicts"]["pass"], 2);
    auto s = triaxcal_cli({"asset", "show", "M-3", "--db", locator, "--format", "json"});
    EXPECT_EQ(nlohmann::json::parse(s.out)["calibrations"].size(), 1u);
}

// The traceability guard holds for campaigns as for runs: a reference instrument of the bench
// that fails it refuses the campaign before anything is written; --override runs it and every
// DUT's calibration records why.
TEST_P(campaign_cli, a_reference_that_fails_the_traceability_guard_refuses_the_campaign) {
    ASSERT_EQ(triaxcal_cli({"asset", "retire", "LDV-0001", "--reason", "sent for repair", "--db",
                            locator}).code, 0);
    const fs::path out = dir / "out";
    auto r = triaxcal_cli({"campaign", "run", (dir / "campaign.yaml").string(), "--yes", "--quiet",
                           "--db", locator, "--out", out.string()});
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("LDV-0001"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--override"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    r = triaxcal_cli({"campaign", "list", "--db", locator, "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(nlohmann::json::parse(r.out).empty()) << r.out;

    r = triaxcal_cli({"campaign", "run", (dir / "campaign.yaml").string(), "--yes", "--quiet",
                      "--db", locator, "--out", out.string(), "--override",
                      "vibrometer back from repair, certificate pending"});
    EXPECT_EQ(r.code, 1) << r.out << r.err;  // M-3 fails, as without the guard
    for (const char* a : {"M-1", "M-2", "M-3"}) {
        auto s = triaxcal_cli({"asset", "show", a, "--db", locator, "--format", "json"});
        ASSERT_EQ(s.code, 0) << s.err;
        const auto cals = nlohmann::json::parse(s.out)["calibrations"];
        ASSERT_EQ(cals.size(), 1u) << a;
        EXPECT_NE(cals[0]["override_reason"].get<std::string>().find(
                      "vibrometer back from repair, certificate pending"),
                  std::string::npos)
            << a << ": " << cals[0];
    }
    EXPECT_TRUE(fs::is_regular_file(out / "01-M-1" / "inputs" / "traceability.json"));
}

// A schedule (docs/campaigns.md, "Schedules"): the DUTs a campaign file's query selects, narrowed
// to those due, run as a campaign of their own; then nothing is due; the scheduler keeps looking
// and stops on SIGTERM between passes.
TEST_P(campaign_cli, a_schedule_runs_what_is_due_and_then_nothing) {
    std::ofstream(dir / "first.yaml")
        << "format: triaxcal-campaign/1\nid: F-1\nduts: [M-1]\n"
           "dut_files:\n  MEMS-3A: " << it::source("examples/duts/mems-sim.yaml") << "\n"
           "procedure: sweep.yaml\nbench: " << it::source("examples/benches/sim.yaml") << "\n";
    auto r = triaxcal_cli({"campaign", "run", (dir / "first.yaml").string(), "--yes", "--quiet",
                           "--db", locator, "--out", (dir / "first").string()});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    std::ofstream(dir / "schedule.yaml")
        << "format: triaxcal-campaign/1\nid: S\nduts: {query: {location: sim bench}}\n"
           "dut_files:\n  MEMS-3A: " << it::source("examples/duts/mems-sim.yaml") << "\n"
           "  MEMS-3B: low-syy.yaml\n"
           "procedure: sweep.yaml\nbench: " << it::source("examples/benches/sim.yaml") << "\n"
           "limits: {main_tolerance_percent: 3}\n";
    // M-1 was just calibrated (due in 365 d); M-2 and M-3 never were: due now.
    r = triaxcal_cli({"schedule", "run", (dir / "schedule.yaml").string(), "--yes", "--quiet",
                      "--db", locator, "--out", (dir / "pass1").string()});
    EXPECT_EQ(r.code, 1) << r.out << r.err;  // M-3 fails its limits
    EXPECT_NE(r.out.find(": 2 of 3 assets due by "), std::string::npos) << r.out;
    const auto summary = it::read_json(dir / "pass1" / "campaign-summary.json");
    EXPECT_EQ(summary["items"], 2);
    EXPECT_TRUE(fs::is_directory(dir / "pass1" / "01-M-2"));
    EXPECT_TRUE(fs::is_directory(dir / "pass1" / "02-M-3"));
    EXPECT_EQ(calibration_rows(), 3);
    // Within 400 days M-1 is due too; now nothing is.
    r = triaxcal_cli({"schedule", "run", (dir / "schedule.yaml").string(), "--yes", "--quiet",
                      "--db", locator, "--out", (dir / "pass2").string()});
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("schedule S: nothing due by "), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir / "pass2"));
    EXPECT_EQ(calibration_rows(), 3);
    r = triaxcal_cli({"schedule", "run", (dir / "schedule.yaml").string(), "--within", "1x",
                      "--db", locator});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--within"), std::string::npos) << r.err;

    // The scheduler: a pass (nothing due), then SIGTERM while it waits.
    child c = spawn({"scheduler", (dir / "schedule.yaml").string(), "--yes", "--quiet",
                     "--check-every", "1m", "--db", locator, "--out", (dir / "sched").string()});
    char buf[4096];
    while (c.seen.find("scheduler: next pass at ") == std::string::npos) {  // the pass is over
        const ssize_t got = ::read(c.from, buf, sizeof buf);
        if (got <= 0) break;
        c.seen.append(buf, static_cast<std::size_t>(got));
    }
    EXPECT_NE(c.seen.find("schedule S: nothing due by "), std::string::npos) << c.seen;
    EXPECT_NE(c.seen.find("scheduler: next pass at "), std::string::npos) << c.seen;
    ::kill(c.pid, SIGTERM);
    int status = 0;
    ASSERT_EQ(::waitpid(c.pid, &status, 0), c.pid);
    for (ssize_t got; (got = ::read(c.from, buf, sizeof buf)) > 0;)
        c.seen.append(buf, static_cast<std::size_t>(got));
    ASSERT_TRUE(WIFEXITED(status)) << c.seen;
    EXPECT_EQ(WEXITSTATUS(status), 0) << c.seen;
    EXPECT_NE(c.seen.find("scheduler: stopped by signal between passes"), std::string::npos) << c.seen;
    ::close(c.to);
    ::close(c.from);
    EXPECT_EQ(calibration_rows(), 3);
}

// Two passes of one schedule at once would calibrate the same assets twice: while one waits at
// its first swap prompt, a second is refused with nothing done.
TEST_P(campaign_cli, a_second_pass_of_a_schedule_at_the_same_time_is_refused) {
    std::ofstream(dir / "schedule.yaml")
        << "format: triaxcal-campaign/1\nid: S\nduts: {query: {location: sim bench}}\n"
           "dut_files:\n  MEMS-3A: " << it::source("examples/duts/mems-sim.yaml") << "\n"
           "  MEMS-3B: low-syy.yaml\n"
           "procedure: sweep.yaml\nbench: " << it::source("examples/benches/sim.yaml") << "\n";
    child first = spawn({"schedule", "run", (dir / "schedule.yaml").string(), "--quiet", "--db",
                         locator, "--out", (dir / "pass1").string()});
    ASSERT_TRUE(first.wait_prompts(1)) << first.seen;  // "DUT 1/3: put M-1 on the fixture"
    const auto r = triaxcal_cli({"schedule", "run", (dir / "schedule.yaml").string(), "--yes",
                                 "--quiet", "--db", locator, "--out", (dir / "pass2").string()});
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("schedule S: another pass of it is running"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "pass2"));
    ::kill(first.pid, SIGKILL);
    int status = 0;
    ::waitpid(first.pid, &status, 0);
    ::close(first.to);
    ::close(first.from);
    EXPECT_EQ(calibration_rows(), 0);
}

INSTANTIATE_TEST_SUITE_P(engines, campaign_cli,
                         testing::Values(engine_param::sqlite, engine_param::postgresql), engine_name);

}  // namespace
}  // namespace triaxcal::test
