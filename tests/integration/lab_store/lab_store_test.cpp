// The lab store through the command line, on both engines: a finished run records its
// calibration when its DUT is an asset; db record, history and asset show read it back; two
// benches (processes) recording into one store at once lose and duplicate nothing; bad input
// (a malformed CSV, an unknown asset, a server that is down) is a clear error with nothing written.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <set>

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
    r = triaxcal_cli({"asset", "list", "--db", locator, "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out).size(), 0u);
    r = triaxcal_cli({"asset", "add", "A-9", "--model", "M", "--kind", "dut", "--db", locator});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("asset add: --serial: must not be empty"), std::string::npos) << r.err;
    r = triaxcal_cli({"asset", "list", "--db", locator, "--format", "json", "--all"});
    EXPECT_EQ(nlohmann::json::parse(r.out).size(), 0u);
    r = triaxcal_cli({"history", "NOPE", "--db", locator});
    EXPECT_EQ(r.code, 4);
    EXPECT_NE(r.err.find("no asset \"NOPE\" in the store"), std::string::npos) << r.err;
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

}  // namespace
}  // namespace triaxcal::test
