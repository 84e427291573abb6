// The lab store through the command line, on both engines: a finished run records its
// calibration when its DUT is an asset; db record, history and asset show read it back; two
// benches (processes) recording into one store at once lose and duplicate nothing; bad input
// (a malformed CSV, an unknown asset, a server that is down) is a clear error with nothing written.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>

#include "lab/history.hpp"
#include "lab/intervals.hpp"
#include "run_helpers.hpp"
#include "store_fixture.hpp"

namespace triaxcal::test {
namespace {

namespace fs = std::filesystem;
using it::triaxcal_cli;

std::string shell_output(const std::string& command) {
    std::string out;
    FILE* p = popen(command.c_str(), "r");
    char buf[4096];
    while (p && std::fgets(buf, sizeof buf, p)) out += buf;
    if (p) pclose(p);
    return out;
}

std::string sh_quoted(const std::string& s) { return "'" + s + "'"; }

class lab_store_cli : public store_test {};

TEST_P(lab_store_cli, a_run_records_its_calibration_and_history_shows_it) {
    const std::string assets = it::source("examples/assets/assets.csv");
    auto r = triaxcal_cli({"asset", "import", assets, "--db", locator});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("imported 4 assets"), std::string::npos) << r.out;

    const fs::path run = dir / "run";
    r = triaxcal_cli({"run", it::source("procedures/method3-matrix.yaml"), "--yes", "--quiet",
                      "--out", run.string(), "--db", locator});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("recorded calibration 1 of asset MEMS-SIM-0001"), std::string::npos) << r.out;

    // The same results again: refused, naming the calibration; nothing added.
    r = triaxcal_cli({"db", "record", run.string(), "--db", locator});
    EXPECT_EQ(r.code, 4);
    EXPECT_NE(r.err.find("recorded already, as calibration 1"), std::string::npos) << r.err;

    r = triaxcal_cli({"asset", "show", "MEMS-SIM-0001", "--db", locator, "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto shown = nlohmann::json::parse(r.out);
    ASSERT_EQ(shown["calibrations"].size(), 1u);
    // The record set digest is the one the documented shell line gives.
    const std::string digest = shell_output(
        "cd " + sh_quoted(run.string()) +
        " && find recordset.yaml records inputs -type f | LC_ALL=C sort | xargs sha256sum | sha256sum");
    EXPECT_EQ(shown["calibrations"][0]["record_set_sha256"].get<std::string>(), digest.substr(0, 64));
    EXPECT_EQ(shown["calibrations"][0]["state"], "as-found");

    r = triaxcal_cli({"history", "MEMS-SIM-0001", "--db", locator, "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto h = nlohmann::json::parse(r.out);
    const auto results = it::read_json(run / "results.json");
    const auto& first_point = results["points"][0];
    ASSERT_FALSE(h["series"].empty());
    const auto& s0 = h["series"][0];
    EXPECT_EQ(s0["quantity"], "S_xx");
    EXPECT_DOUBLE_EQ(s0["frequency_hz"].get<double>(), first_point["frequency_hz"].get<double>());
    ASSERT_EQ(s0["calibrations"].size(), 1u);
    EXPECT_DOUBLE_EQ(s0["calibrations"][0]["sensitivity"].get<double>(),
                     first_point["sensitivity"][0][0].get<double>());
    EXPECT_EQ(s0["drift"]["none"], "one calibration");

    // The recorded results rendered again from the store alone (the run directory moved away).
    const fs::path moved = dir / "moved-run";
    fs::rename(run, moved);
    r = triaxcal_cli({"history", "MEMS-SIM-0001", "--db", locator, "--report", "html,json",
                      "--out", (dir / "hist").string()});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("1 calibration of MEMS-SIM-0001: reports in " + (dir / "hist").string()),
              std::string::npos)
        << r.out;
    EXPECT_TRUE(fs::is_regular_file(dir / "hist" / "report.html"));
    ASSERT_TRUE(fs::is_regular_file(dir / "hist" / "results.json"));
    EXPECT_EQ(it::read_json(dir / "hist" / "results.json")["points"], results["points"]);
    r = triaxcal_cli({"history", "MEMS-SIM-0001", "--db", locator, "--out", (dir / "h2").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--out: only with --report"), std::string::npos) << r.err;
    r = triaxcal_cli({"history", "MEMS-SIM-0001", "--db", locator, "--report", "pdf", "--out",
                      (dir / "h3").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("needs a lab file"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "h3"));
    r = triaxcal_cli({"history", "PIEZO-SIM-0001", "--db", locator, "--report", "html"});
    EXPECT_EQ(r.code, 4);
    EXPECT_NE(r.err.find("has no calibration recorded"), std::string::npos) << r.err;
}

TEST_P(lab_store_cli, two_benches_recording_at_once_lose_and_duplicate_nothing) {
    ASSERT_EQ(triaxcal_cli({"asset", "import", it::source("examples/assets/assets.csv"), "--db",
                            locator}).code, 0);
    const fs::path run = dir / "run";
    auto r = triaxcal_cli({"run", it::source("procedures/method3-matrix.yaml"), "--yes", "--quiet",
                           "--out", run.string(), "--db", locator});
    ASSERT_EQ(r.code, 0) << r.err;
    // Eight more runs of the same records, a day apart (their results differ by the times only).
    constexpr int copies = 8;
    auto results = it::read_json(run / "results.json");
    for (int i = 0; i < copies; ++i) {
        const fs::path copy = dir / ("run" + std::to_string(i));
        fs::copy(run, copy, fs::copy_options::recursive);
        char day[32];
        std::snprintf(day, sizeof day, "2027-01-%02dT08:00:00Z", i + 1);
        results["run"]["started_utc"] = day;
        results["run"]["finished_utc"] = day;
        std::ofstream(copy / "results.json") << results.dump(2);
    }
    const std::string triaxcal = std::string(TRIAXCAL_BINARY_DIR) + "/bin/triaxcal";
    std::string script;
    for (int bench = 0; bench < 2; ++bench) {
        script += "( for i in";
        for (int i = bench; i < copies; i += 2) script += " " + std::to_string(i);
        script += "; do " + sh_quoted(triaxcal) + " db record " + sh_quoted(dir.string()) +
                  "/run$i --db " + sh_quoted(locator) + " --operator bench" + std::to_string(bench) +
                  " >/dev/null || exit 1; done ) & p" + std::to_string(bench) + "=$!; ";
    }
    script += "wait $p0 && wait $p1 && echo both-ok";
    std::ofstream(dir / "two-benches.sh") << script << '\n';
    EXPECT_NE(shell_output("bash " + sh_quoted((dir / "two-benches.sh").string()) + " 2>&1").find("both-ok"),
              std::string::npos);
    r = triaxcal_cli({"history", "MEMS-SIM-0001", "--db", locator, "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto h = nlohmann::json::parse(r.out);
    for (const auto& s : h["series"]) {
        EXPECT_EQ(s["calibrations"].size(), 1u + copies);
        std::set<long long> ids;
        for (const auto& c : s["calibrations"]) ids.insert(c["id"].get<long long>());
        EXPECT_EQ(ids.size(), 1u + copies);
    }
    // The due date follows the latest calibration, whichever bench recorded it last.
    r = triaxcal_cli({"due", "--within", "5000d", "--db", locator, "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    bool seen = false;
    const auto listed = nlohmann::json::parse(r.out);
    for (const auto& a : listed["assets"])
        if (a["asset"] == "MEMS-SIM-0001") {
            seen = true;
            EXPECT_EQ(a["due_utc"], "2028-01-08T08:00:00Z");
            EXPECT_EQ(a["last"]["finished_utc"], "2027-01-08T08:00:00Z");
        }
    EXPECT_TRUE(seen) << r.out;
}

TEST_P(lab_store_cli, a_malformed_csv_or_an_unknown_asset_writes_nothing) {
    const fs::path csv = dir / "bad.csv";
    std::ofstream(csv) << "id,serial,model,kind,manufacturer,owner,location,interval_days\n"
                          "A-1,SN1,M,dut,Acme,plant,hall,365\n"
                          "A-2,SN2,M,dut,Acme,plant,hall,-3\n";
    auto r = triaxcal_cli({"asset", "import", csv.string(), "--db", locator});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(csv.string() + ":3:31: interval_days: expected a positive whole number"),
              std::string::npos)
        << r.err;
    // Not even the store was created (a reading command does not create one either).
    r = triaxcal_cli({"asset", "list", "--db", locator, "--format", "json"});
    EXPECT_EQ(r.code, 4);
    EXPECT_TRUE(r.err.find("does not exist") != std::string::npos ||
                r.err.find("holds no triaxcal schema yet") != std::string::npos)
        << r.err;
    ASSERT_EQ(triaxcal_cli({"db", "migrate", "--db", locator}).code, 0);
    r = triaxcal_cli({"asset", "add", "A-9", "--model", "M", "--kind", "dut", "--db", locator});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("asset add: --serial: must not be empty"), std::string::npos) << r.err;
    r = triaxcal_cli({"asset", "list", "--db", locator, "--format", "json", "--all"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out).size(), 0u);
    r = triaxcal_cli({"history", "NOPE", "--db", locator});
    EXPECT_EQ(r.code, 4);
    EXPECT_NE(r.err.find("no asset \"NOPE\" in the store"), std::string::npos) << r.err;
}

TEST_P(lab_store_cli, due_lists_what_is_due_with_its_last_result_and_reason) {
    ASSERT_EQ(triaxcal_cli({"asset", "import", it::source("examples/assets/assets.csv"), "--db",
                            locator}).code, 0);
    const fs::path run = dir / "run";
    auto r = triaxcal_cli({"run", it::source("procedures/method3-matrix.yaml"), "--yes", "--quiet",
                           "--out", run.string(), "--db", locator});
    ASSERT_EQ(r.code, 0) << r.err;
    r = triaxcal_cli({"asset", "show", "MEMS-SIM-0001", "--db", locator, "--format", "json"});
    const auto shown = nlohmann::json::parse(r.out);
    const std::string finished = shown["calibrations"][0]["finished_utc"];
    const std::string verdict = shown["calibrations"][0]["verdict"];
    const std::string due_utc = lab::utc_text(lab::utc_seconds(finished) + 365 * 86400.0);

    // Due now: the three assets with no calibration in the store (the bench's two reference
    // instruments among them: their bench-file certificates are not in the store); the one just
    // calibrated is not.
    r = triaxcal_cli({"due", "--db", locator});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("PIEZO-SIM-0001"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("LDV-0001"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("DAQ-0007"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("MEMS-SIM-0001"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("no calibration recorded in the store: due now"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("3 assets due by "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" (3 overdue) in "), std::string::npos) << r.out;

    // Within 400 days: the calibrated one too, with its last result and the reason.
    r = triaxcal_cli({"due", "--within", "400d", "--db", locator, "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["assets"].size(), 4u) << r.out;
    const auto& mems = j["assets"][3];
    EXPECT_EQ(mems["asset"], "MEMS-SIM-0001");
    EXPECT_EQ(mems["due_utc"], due_utc);
    EXPECT_EQ(mems["overdue"], false);
    EXPECT_EQ(mems["policy"], "fixed");
    EXPECT_EQ(mems["reason"], "fixed: 365 d after the calibration of " + finished +
                                  " (the asset's interval_days)");
    EXPECT_EQ(mems["last"]["finished_utc"], finished);
    EXPECT_EQ(mems["last"]["verdict"], verdict);
    EXPECT_EQ(mems["last"]["state"], "as-found");
    EXPECT_TRUE(j["assets"][0]["due_utc"].is_null());
    EXPECT_TRUE(j["assets"][0]["last"].is_null());
    r = triaxcal_cli({"due", "--within", "57w", "--db", locator});  // 399 days
    EXPECT_NE(r.out.find("MEMS-SIM-0001"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(due_utc), std::string::npos) << r.out;

    // A retired asset is not due.
    ASSERT_EQ(triaxcal_cli({"asset", "retire", "PIEZO-SIM-0001", "--db", locator}).code, 0);
    r = triaxcal_cli({"due", "--db", locator, "--format", "json"});
    ASSERT_EQ(nlohmann::json::parse(r.out)["assets"].size(), 2u) << r.out;
    EXPECT_EQ(nlohmann::json::parse(r.out)["assets"][0]["asset"], "DAQ-0007");
    EXPECT_EQ(nlohmann::json::parse(r.out)["assets"][1]["asset"], "LDV-0001");
}

TEST_P(lab_store_cli, bad_within_values_and_interval_policies_are_refused_with_nothing_written) {
    const std::string fresh = (dir / "never-created.db").string();
    for (const std::string bad : {"30", "30days", "-1d", "1.5d", "d", "+3d", "0x1d", "36526d", "5218w", "3D", ""}) {
        const auto r = triaxcal_cli({"due", "--within", bad, "--db", fresh});
        EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
        EXPECT_NE(r.err.find("--within"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(fresh));
    // The largest window is accepted; the store that does not exist is named, not created.
    const auto largest = triaxcal_cli({"due", "--within", "5217w", "--db", fresh});
    EXPECT_EQ(largest.code, 4) << largest.err;
    EXPECT_NE(largest.err.find("does not exist"), std::string::npos) << largest.err;
    EXPECT_FALSE(fs::exists(fresh));
    ASSERT_EQ(triaxcal_cli({"db", "migrate", "--db", locator}).code, 0);
    EXPECT_EQ(triaxcal_cli({"due", "--within", "5217w", "--db", locator}).code, 0);

    auto r = triaxcal_cli({"asset", "add", "R-1", "--serial", "S", "--model", "M", "--kind",
                           "reference", "--manufacturer", "A", "--owner", "O", "--location", "L",
                           "--interval-policy", R"({"policy":"staircase","lengthen_factor":1.2})",
                           "--db", locator});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("asset add: --interval-policy: staircase: needs \"shorten_factor\""),
              std::string::npos)
        << r.err;
    const fs::path csv = dir / "policies.csv";
    std::ofstream(csv) << "id,serial,model,kind,manufacturer,owner,location,interval_days,interval_policy\n"
                          "A-1,SN1,M,dut,Acme,plant,hall,365,\"{\"\"policy\"\":\"\"fixed\"\"}\"\n"
                          "A-2,SN2,M,dut,Acme,plant,hall,,\"{\"\"policy\"\":\"\"in-use\"\",\"\"max_runs\"\":0}\"\n";
    r = triaxcal_cli({"asset", "import", csv.string(), "--db", locator});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(csv.string() + ":3:32: interval_policy: in-use: \"max_runs\" must be a whole "
                         "number of runs from 1"),
              std::string::npos)
        << r.err;
    r = triaxcal_cli({"asset", "list", "--db", locator, "--format", "json", "--all"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out).size(), 0u);
}

INSTANTIATE_TEST_SUITE_P(engines, lab_store_cli,
                         testing::Values(engine_param::sqlite, engine_param::postgresql),
                         engine_name);

TEST(lab_store_cli_errors, a_server_that_is_down_is_named_and_the_command_fails) {
    const std::string url = postgres_cluster::unreachable_url();
    const auto r = triaxcal_cli({"asset", "list", "--db", url});
    EXPECT_EQ(r.code, 4);
    EXPECT_NE(r.err.find("PostgreSQL store " + url + ": cannot connect"), std::string::npos) << r.err;
}

TEST(lab_store_cli_errors, a_run_whose_dut_is_not_an_asset_says_so_and_passes) {
    const fs::path dir = make_temp_dir("lab-run");
    const std::string db = (dir / "lab.db").string();
    ASSERT_EQ(triaxcal_cli({"db", "migrate", "--db", db}).code, 0);
    // The bench's reference instruments are assets (the traceability guard checks them); the DUT
    // is not.
    for (const char* id : {"LDV-0001", "DAQ-0007"})
        ASSERT_EQ(triaxcal_cli({"asset", "add", id, "--serial", "S", "--model", "M", "--kind",
                                "reference", "--manufacturer", "A", "--owner", "lab", "--location",
                                "bench", "--interval-days", "730", "--db", db})
                      .code,
                  0);
    const auto r = triaxcal_cli({"run", it::source("procedures/method3-matrix.yaml"), "--yes",
                                 "--quiet", "--out", (dir / "run").string(), "--db", db});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("note: DUT MEMS-SIM-0001 is not an asset of " + db +
                         "; calibration not recorded"),
              std::string::npos)
        << r.out;
}

// A command that only reads names a store that does not exist instead of creating it — the
// default location included (XDG_DATA_HOME points into the test's directory).
TEST(lab_store_cli_errors, reading_commands_create_no_store) {
    const fs::path dir = make_temp_dir("lab-read");
    const std::string db = (dir / "typo.db").string();
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"asset", "list"}, {"asset", "show", "MEMS-SIM-0001"},
          {"asset", "retire", "MEMS-SIM-0001"}, {"history", "MEMS-SIM-0001"}, {"db", "status"}}) {
        std::vector<std::string> with_db = args;
        with_db.insert(with_db.end(), {"--db", db});
        const auto r = triaxcal_cli(with_db);
        EXPECT_EQ(r.code, 4) << args[0] << ' ' << args[1];
        EXPECT_NE(r.err.find("SQLite store " + db + ": does not exist"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(db)) << args[0] << ' ' << args[1];
    }
    const char* xdg = std::getenv("XDG_DATA_HOME");
    const std::string saved = xdg ? xdg : "";
    ::setenv("XDG_DATA_HOME", dir.string().c_str(), 1);
    ::unsetenv("TRIAXCAL_DB");
    const auto r = triaxcal_cli({"asset", "list"});
    if (xdg) ::setenv("XDG_DATA_HOME", saved.c_str(), 1); else ::unsetenv("XDG_DATA_HOME");
    EXPECT_EQ(r.code, 4) << r.err;
    EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "triaxcal")) << r.err;
}

}  // namespace
}  // namespace triaxcal::test
