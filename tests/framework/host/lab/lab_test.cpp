// Assets and calibrations on both engines: round trips, refused input with nothing written,
// two processes recording into one store at once, a recording killed mid-transaction.
#include <gtest/gtest.h>
#include <soci/soci.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <set>

#include "lab/assets.hpp"
#include "lab/calibrations.hpp"
#include "lab/history.hpp"
#include "store/database.hpp"
#include "store_fixture.hpp"

namespace triaxcal::test {
namespace {

using store::database;

long long count_rows(database& db, const std::string& table) {
    long long n = -1;
    db.session() << ("SELECT count(*) FROM " + table), soci::into(n);
    return n;
}

lab::asset make_asset(const std::string& id, const std::string& kind = "dut") {
    lab::asset a;
    a.id = id;
    a.serial = "SN-" + id;
    a.model = "MEMS-3";
    a.kind = kind;
    a.manufacturer = "Acme";
    a.owner = "plant-1";
    a.location = "hall-2";
    a.interval_days = 365;
    a.interval_policy = R"({"policy":"fixed","interval_days":365})";
    a.nominal_sensitivity = 0.102;
    a.sensitivity_unit = "V per m/s^2";
    return a;
}

/// A calibration as describe_run would make it, with `n` distinct results.
lab::calibration_record make_calibration(const std::string& asset, int n, const std::string& when,
                                         double s_xx, double u_rel) {
    lab::calibration_record c;
    c.asset_id = asset;
    c.started_utc = when;
    c.finished_utc = when;
    c.method = "method3-matrix";
    c.verdict = "pass";
    c.unit = "V per m/s^2";
    c.procedure_file = "inputs/procedure.yaml";
    c.procedure_sha256 = std::string(64, 'a');
    c.inputs = "[]";
    c.plugins = R"({"method":{"id":"method3-matrix"}})";
    c.bench_id = "bench-" + std::to_string(n % 2);
    c.instruments = "{}";
    c.operator_name = "tester";
    c.environment = "{}";
    c.record_set_path = "/runs/" + std::to_string(n);
    c.record_set_sha256 = std::string(64, 'b');
    c.results_path = "/runs/" + std::to_string(n) + "/results.json";
    c.results_json = R"({"n":)" + std::to_string(n) + "}";
    c.results_sha256 = "sha-" + asset + "-" + std::to_string(n);
    c.triaxcal_version = "test";
    for (int axis = 0; axis < 3; ++axis) {
        lab::calibration_point_row p;
        p.frequency_hz = 10;
        p.axis = axis;
        p.sensitivity = s_xx + 0.001 * axis;
        p.expanded_relative = u_rel;
        p.coverage_factor = 2;
        p.phase_deg = -0.5 * axis;
        if (axis != 2) p.phase_expanded_deg = 0.1;  // one without: stored as NULL
        c.points.push_back(p);
    }
    return c;
}

TEST_P(store_test, assets_round_trip_and_list_in_id_order) {
    auto db = database::open(locator);
    lab::add_assets(*db, {make_asset("B-2"), make_asset("A-1", "reference")});
    const auto all = lab::list_assets(*db);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].id, "A-1");
    EXPECT_EQ(all[0].kind, "reference");
    EXPECT_EQ(all[1].serial, "SN-B-2");
    EXPECT_EQ(all[1].interval_days, 365);
    EXPECT_EQ(all[1].interval_policy, R"({"policy":"fixed","interval_days":365})");
    ASSERT_TRUE(all[1].nominal_sensitivity);
    EXPECT_DOUBLE_EQ(*all[1].nominal_sensitivity, 0.102);
    EXPECT_FALSE(all[1].retired);
    lab::asset_filter f;
    f.kind = "reference";
    EXPECT_EQ(lab::list_assets(*db, f).size(), 1u);
    f.kind.clear();
    f.owner = "nobody";
    EXPECT_TRUE(lab::list_assets(*db, f).empty());

    lab::retire_asset(*db, "B-2", "broken cable");
    EXPECT_EQ(lab::list_assets(*db).size(), 1u);
    lab::asset_filter with_retired;
    with_retired.include_retired = true;
    const auto both = lab::list_assets(*db, with_retired);
    ASSERT_EQ(both.size(), 2u);
    EXPECT_TRUE(both[1].retired);
    EXPECT_EQ(both[1].retired_reason, "broken cable");
    EXPECT_THROW(lab::retire_asset(*db, "B-2", ""), error);
}

TEST_P(store_test, a_batch_with_one_bad_or_existing_asset_writes_none) {
    auto db = database::open(locator);
    lab::add_asset(*db, make_asset("A-1"));
    lab::asset bad = make_asset("C-3");
    bad.kind = "sensor";
    EXPECT_THROW(lab::add_assets(*db, {make_asset("B-2"), bad}), error);
    EXPECT_EQ(count_rows(*db, "assets"), 1);
    try {
        lab::add_assets(*db, {make_asset("B-2"), make_asset("A-1")});
        FAIL();
    } catch (const error& e) {
        EXPECT_STREQ(e.what(), "asset A-1 exists already; nothing added");
    }
    EXPECT_EQ(count_rows(*db, "assets"), 1);  // B-2, inserted first, was rolled back
}

TEST_P(store_test, an_unknown_asset_is_named_with_the_closest_id) {
    auto db = database::open(locator);
    lab::add_asset(*db, make_asset("MEMS-0001"));
    try {
        lab::require_asset(*db, "MEMS-0002");
        FAIL();
    } catch (const error& e) {
        EXPECT_STREQ(e.what(), "no asset \"MEMS-0002\" in the store; did you mean \"MEMS-0001\"?");
    }
    EXPECT_THROW(lab::record_calibration(*db, make_calibration("MEMS-0002", 1, "2026-01-01T00:00:00Z", 0.1, 0.01)),
                 error);
    EXPECT_EQ(count_rows(*db, "calibrations"), 0);
    EXPECT_EQ(count_rows(*db, "calibration_points"), 0);
}

TEST_P(store_test, a_calibration_round_trips_with_its_points_and_is_recorded_once) {
    auto db = database::open(locator);
    lab::add_asset(*db, make_asset("D-1"));
    const auto c = make_calibration("D-1", 7, "2026-03-01T12:00:00Z", 0.1015, 0.012);
    const long long id = lab::record_calibration(*db, c);
    EXPECT_GT(id, 0);
    const auto back = lab::calibrations_of(*db, "D-1");
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].id, id);
    EXPECT_EQ(back[0].state, "as-found");
    EXPECT_EQ(back[0].bench_id, "bench-1");
    EXPECT_EQ(back[0].results_sha256, "sha-D-1-7");
    ASSERT_EQ(back[0].points.size(), 3u);
    for (int axis = 0; axis < 3; ++axis) {
        const auto& p = back[0].points[axis];
        EXPECT_EQ(p.axis, axis);
        EXPECT_DOUBLE_EQ(p.frequency_hz, 10);
        EXPECT_DOUBLE_EQ(p.sensitivity, 0.1015 + 0.001 * axis);
        EXPECT_DOUBLE_EQ(p.expanded_relative.value(), 0.012);
        EXPECT_DOUBLE_EQ(p.phase_deg.value(), -0.5 * axis);
        EXPECT_EQ(p.phase_expanded_deg.has_value(), axis != 2);
    }
    try {
        lab::record_calibration(*db, c);
        FAIL() << "the same results were recorded twice";
    } catch (const error& e) {
        EXPECT_NE(std::string(e.what()).find("recorded already, as calibration " + std::to_string(id)),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(count_rows(*db, "calibrations"), 1);
    EXPECT_EQ(count_rows(*db, "calibration_points"), 3);
}

TEST_P(store_test, a_retired_asset_records_nothing) {
    auto db = database::open(locator);
    lab::add_asset(*db, make_asset("R-1"));
    lab::retire_asset(*db, "R-1", "");
    EXPECT_THROW(lab::record_calibration(*db, make_calibration("R-1", 1, "2026-01-01T00:00:00Z", 0.1, 0.01)),
                 error);
    EXPECT_EQ(count_rows(*db, "calibrations"), 0);
}

TEST_P(store_test, certificate_numbers_are_one_sequence_and_mark_their_calibration) {
    auto db = database::open(locator);
    lab::add_asset(*db, make_asset("D-1"));
    const long long id = lab::record_calibration(*db, make_calibration("D-1", 1, "2026-01-01T00:00:00Z", 0.1, 0.01));
    const std::string a = lab::issue_certificate_number(*db, "bench-a");
    const std::string b = lab::issue_certificate_number(*db, "bench-b", id);
    const std::string year = store::now_utc().substr(0, 4);
    EXPECT_EQ(a, "TXC-" + year + "-000001");
    EXPECT_EQ(b, "TXC-" + year + "-000002");
    EXPECT_EQ(lab::calibrations_of(*db, "D-1")[0].certificate_number, b);
    // A calibration numbered already keeps its number; the failed issue leaves no row.
    EXPECT_THROW(lab::issue_certificate_number(*db, "bench-a", id), error);
    EXPECT_EQ(count_rows(*db, "certificate_numbers"), 2);
}

TEST_P(store_test, two_processes_recording_at_once_lose_and_duplicate_nothing) {
    {
        auto db = database::open(locator);  // migrated before the writers start
        lab::add_asset(*db, make_asset("D-1"));
    }
    constexpr int per_process = 25;
    std::vector<pid_t> children;
    for (int process = 0; process < 2; ++process) {
        const pid_t pid = fork();
        if (pid == 0) {
            int status = 0;
            try {
                auto db = database::open(locator);
                for (int i = 0; i < per_process; ++i) {
                    const int n = process * per_process + i;
                    const long long id = lab::record_calibration(
                        *db, make_calibration("D-1", n, "2026-01-01T00:00:00Z", 0.1, 0.01));
                    lab::issue_certificate_number(*db, "bench-" + std::to_string(process), id);
                }
            } catch (const std::exception& e) {
                std::fprintf(stderr, "writer %d: %s\n", process, e.what());
                status = 1;
            }
            _exit(status);
        }
        children.push_back(pid);
    }
    for (pid_t pid : children) {
        int status = 0;
        waitpid(pid, &status, 0);
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a writer failed";
    }
    auto db = database::open(locator);
    const auto cals = lab::calibrations_of(*db, "D-1");
    ASSERT_EQ(cals.size(), 2u * per_process);
    std::set<std::string> results, numbers;
    for (const auto& c : cals) {
        results.insert(c.results_sha256);
        numbers.insert(c.certificate_number);
        EXPECT_EQ(c.points.size(), 3u);
    }
    EXPECT_EQ(results.size(), 2u * per_process);
    EXPECT_EQ(numbers.size(), 2u * per_process);
    EXPECT_EQ(count_rows(*db, "certificate_numbers"), 2 * per_process);
}

TEST_P(store_test, a_recording_killed_before_commit_leaves_no_row) {
    {
        auto db = database::open(locator);
        lab::add_asset(*db, make_asset("D-1"));
    }
    const pid_t pid = fork();
    if (pid == 0) {
        auto db = database::open(locator);
        // Killed inside the transaction, after the calibration and all its points were written.
        lab::record_calibration(*db, make_calibration("D-1", 1, "2026-01-01T00:00:00Z", 0.1, 0.01),
                                [] { raise(SIGKILL); });
        _exit(0);  // not reached
    }
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    auto db = database::open(locator);  // the server (or SQLite's journal) rolled it back
    EXPECT_EQ(count_rows(*db, "calibrations"), 0);
    EXPECT_EQ(count_rows(*db, "calibration_points"), 0);
    // The store takes the same calibration afterwards.
    lab::record_calibration(*db, make_calibration("D-1", 1, "2026-01-01T00:00:00Z", 0.1, 0.01));
    EXPECT_EQ(count_rows(*db, "calibration_points"), 3);
}

TEST_P(store_test, history_of_the_stored_calibrations_gives_the_weighted_drift) {
    auto db = database::open(locator);
    lab::add_asset(*db, make_asset("D-1"));
    // S_xx 0.100, 0.101, 0.102 one year apart (365.25 d), U = 2 % (k = 2), so u = 1 % of S.
    const char* when[] = {"2024-01-01T00:00:00Z", "2024-12-31T06:00:00Z", "2025-12-31T12:00:00Z"};
    for (int i = 0; i < 3; ++i)
        lab::record_calibration(*db, make_calibration("D-1", i, when[i], 0.100 + 0.001 * i, 0.02));
    const auto series = lab::asset_history(lab::calibrations_of(*db, "D-1"));
    ASSERT_EQ(series.size(), 3u);
    const auto& s = series[0];
    EXPECT_EQ(s.axis, 0);
    ASSERT_EQ(s.entries.size(), 3u);
    EXPECT_NEAR(*s.entries[1].expanded, 0.02 * 0.101, 1e-15);
    ASSERT_TRUE(s.drift);
    // Exact line: b = 0.001 per year. With u_i = 0.01·S_i, Σw = Σ1/u_i², Δ = Σw·Σw t'² − (Σw t')²
    // (t' centred), u(b) = √(Σw/Δ): computed by hand below from the three u_i.
    EXPECT_NEAR(s.drift->per_year, 0.001, 1e-12);
    const double u[] = {0.001, 0.00101, 0.00102}, t[] = {-1, 0, 1};
    double sw = 0, swt = 0, swtt = 0;
    for (int i = 0; i < 3; ++i) {
        const double w = 1 / (u[i] * u[i]);
        sw += w, swt += w * t[i], swtt += w * t[i] * t[i];
    }
    EXPECT_NEAR(s.drift->standard, std::sqrt(sw / (sw * swtt - swt * swt)), 1e-12);
    EXPECT_NEAR(s.drift->birge_ratio, 0, 1e-6);  // the points lie on the line
}

INSTANTIATE_TEST_SUITE_P(engines, store_test,
                         testing::Values(engine_param::sqlite, engine_param::postgresql),
                         engine_name);

}  // namespace
}  // namespace triaxcal::test
