// Due dates in the store, on both engines: written by record_calibration in its transaction
// (with the policy and the reason), read back by current_due (the newest row, or the
// documented derivation without one), selected by due_assets (window, overdue, retired assets
// excluded), an in-use reference's date moved by the runs that name it.
#include <gtest/gtest.h>
#include <soci/soci.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include "lab/assets.hpp"
#include "lab/calibrations.hpp"
#include "lab/due.hpp"
#include "lab/history.hpp"
#include "lab/intervals.hpp"
#include "store/database.hpp"
#include "store/migrations.hpp"
#include "store_fixture.hpp"

namespace triaxcal::test {
namespace {

using store::database;

class due_store : public store_test {};

long long count_rows(database& db, const std::string& table) {
    long long n = -1;
    db.session() << ("SELECT count(*) FROM " + table), soci::into(n);
    return n;
}

lab::asset asset_of(const std::string& id, const std::string& policy, std::optional<long long> days = 365,
                    const std::string& kind = "dut") {
    lab::asset a;
    a.id = id;
    a.serial = "SN-" + id;
    a.model = "MEMS-3";
    a.kind = kind;
    a.manufacturer = "Acme";
    a.owner = "plant-1";
    a.location = "hall-2";
    a.interval_days = days;
    a.interval_policy = policy;
    return a;
}

lab::calibration_record calibration(const std::string& asset, const std::string& when,
                                    const std::string& verdict = "pass",
                                    const std::string& instruments = "{}",
                                    const std::string& started = "") {
    static int n = 0;
    ++n;
    lab::calibration_record c;
    c.asset_id = asset;
    c.started_utc = started.empty() ? when : started;
    c.finished_utc = when;
    c.method = "method3-matrix";
    c.verdict = verdict;
    c.unit = "V per m/s^2";
    c.procedure_file = "inputs/procedure.yaml";
    c.inputs = "[]";
    c.plugins = "{}";
    c.bench_id = "bench";
    c.instruments = instruments;
    c.operator_name = "tester";
    c.environment = "{}";
    c.record_set_path = "/runs/" + std::to_string(n);
    c.record_set_sha256 = std::string(64, 'b');
    c.results_path = "/runs/" + std::to_string(n) + "/results.json";
    c.results_json = "{}";
    c.results_sha256 = "sha-" + std::to_string(getpid()) + "-" + std::to_string(n);
    c.triaxcal_version = "test";
    lab::calibration_point_row p;
    p.frequency_hz = 10;
    p.sensitivity = 0.1;
    p.expanded_relative = 0.01;
    p.coverage_factor = 2;
    c.points.push_back(p);
    return c;
}

std::chrono::sys_seconds at(const std::string& iso) {
    return std::chrono::sys_seconds(std::chrono::seconds(static_cast<long long>(lab::utc_seconds(iso))));
}

constexpr std::chrono::seconds days(long long n) { return std::chrono::seconds(n * 86400); }

std::vector<std::string> ids_of(const std::vector<lab::due_item>& items) {
    std::vector<std::string> v;
    for (const auto& i : items) v.push_back(i.asset_id);
    return v;
}

TEST_P(due_store, record_calibration_stores_the_due_date_with_its_policy_and_reason) {
    auto db = database::open(locator);
    lab::add_asset(*db, asset_of("S-1",
                                 R"({"policy":"staircase","initial_days":365,"lengthen_factor":1.25,)"
                                 R"("shorten_factor":0.5,"min_days":90,"max_days":730})"));
    EXPECT_FALSE(lab::current_due(*db, "S-1"));  // no calibration, no due date
    const long long first = lab::record_calibration(*db, calibration("S-1", "2025-01-01T00:00:00Z"));
    auto d = lab::current_due(*db, "S-1");
    ASSERT_TRUE(d);
    EXPECT_TRUE(d->stored);
    EXPECT_EQ(d->due_utc, "2026-01-01T00:00:00Z");
    EXPECT_EQ(d->policy, "staircase");
    EXPECT_EQ(d->calibration_id, first);
    const long long second = lab::record_calibration(*db, calibration("S-1", "2026-01-01T00:00:00Z"));
    d = lab::current_due(*db, "S-1");
    ASSERT_TRUE(d);
    EXPECT_EQ(d->due_utc, "2027-04-02T00:00:00Z");  // 456 d after 2026-01-01
    EXPECT_EQ(d->calibration_id, second);
    EXPECT_NE(d->reason.find("365 d × 1.25 = 456 d"), std::string::npos) << d->reason;
    EXPECT_EQ(count_rows(*db, "due_dates"), 2);
    // The asset carries its current row (the one `due` selects by).
    std::string current_due;
    long long current_id = 0;
    db->session() << "SELECT current_due_id, current_due_utc FROM assets WHERE id = 'S-1'",
        soci::into(current_id), soci::into(current_due);
    EXPECT_EQ(current_id, d->id);
    EXPECT_EQ(current_due, d->due_utc);
    // Recomputed: a new row, the same date.
    const auto again = lab::recompute_due(*db, "S-1");
    ASSERT_TRUE(again);
    EXPECT_EQ(again->due_utc, d->due_utc);
    EXPECT_EQ(count_rows(*db, "due_dates"), 3);
    EXPECT_EQ(lab::current_due(*db, "S-1")->id, again->id);
}

TEST_P(due_store, an_asset_without_an_interval_gets_no_due_date) {
    auto db = database::open(locator);
    lab::add_asset(*db, asset_of("N-1", "", std::nullopt));
    lab::record_calibration(*db, calibration("N-1", "2025-01-01T00:00:00Z"));
    EXPECT_EQ(count_rows(*db, "due_dates"), 0);
    EXPECT_FALSE(lab::current_due(*db, "N-1"));
    EXPECT_TRUE(lab::due_assets(*db, at("2030-01-01T00:00:00Z"), days(0)).empty());
}

TEST_P(due_store, a_recording_killed_before_commit_leaves_no_due_date) {
    {
        auto db = database::open(locator);
        lab::add_asset(*db, asset_of("K-1", ""));
    }
    const pid_t pid = fork();
    if (pid == 0) {
        auto db = database::open(locator);
        lab::record_calibration(*db, calibration("K-1", "2025-01-01T00:00:00Z"), [] { raise(SIGKILL); });
        _exit(0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    auto db = database::open(locator);
    EXPECT_EQ(count_rows(*db, "due_dates"), 0);
    EXPECT_FALSE(lab::current_due(*db, "K-1"));
}

TEST_P(due_store, without_a_stored_row_the_due_date_is_the_last_calibration_plus_interval_days) {
    auto db = database::open(locator);
    lab::add_asset(*db, asset_of("L-1", "", 100));
    lab::record_calibration(*db, calibration("L-1", "2025-01-01T00:00:00Z"));
    // As a store recorded before schema version 2 left it: a calibration, no due row.
    db->session() << "UPDATE assets SET current_due_id = NULL, current_due_utc = NULL";
    db->session() << "DELETE FROM due_dates";
    const auto d = lab::current_due(*db, "L-1");
    ASSERT_TRUE(d);
    EXPECT_FALSE(d->stored);
    EXPECT_EQ(d->due_utc, "2025-04-11T00:00:00Z");
    EXPECT_NE(d->reason.find("no due date stored"), std::string::npos);
    auto items = lab::due_assets(*db, at("2025-04-01T00:00:00Z"), days(0));
    EXPECT_TRUE(items.empty());
    items = lab::due_assets(*db, at("2025-04-01T00:00:00Z"), days(10));
    ASSERT_EQ(items.size(), 1u);
    EXPECT_EQ(items[0].due_utc, "2025-04-11T00:00:00Z");
    EXPECT_FALSE(items[0].stored);
    EXPECT_FALSE(items[0].overdue);
}

TEST_P(due_store, due_assets_selects_by_window_marks_overdue_and_leaves_out_retired_ones) {
    auto db = database::open(locator);
    const std::string fixed = R"({"policy":"fixed","interval_days":365})";
    lab::add_assets(*db, {asset_of("A-over", fixed), asset_of("B-soon", fixed), asset_of("C-later", fixed),
                          asset_of("D-retired", fixed), asset_of("E-new", fixed),
                          asset_of("F-unscheduled", "", std::nullopt)});
    // now = 2026-06-01: A due 2026-03-01 (overdue), B 2026-06-21, C 2026-09-09, D overdue.
    lab::record_calibration(*db, calibration("A-over", "2025-03-01T00:00:00Z", "fail"));
    lab::record_calibration(*db, calibration("B-soon", "2025-06-21T00:00:00Z"));
    lab::record_calibration(*db, calibration("C-later", "2025-09-09T00:00:00Z"));
    lab::record_calibration(*db, calibration("D-retired", "2024-01-01T00:00:00Z"));
    lab::issue_certificate_number(*db, "bench", lab::calibrations_of(*db, "A-over").back().id);
    lab::retire_asset(*db, "D-retired", "scrapped");
    const auto now = at("2026-06-01T00:00:00Z");
    auto items = lab::due_assets(*db, now, days(0));
    EXPECT_EQ(ids_of(items), (std::vector<std::string>{"E-new", "A-over"}));
    ASSERT_EQ(items.size(), 2u);
    EXPECT_TRUE(items[0].overdue);
    EXPECT_EQ(items[0].due_utc, "");
    EXPECT_EQ(items[0].calibration_id, 0);
    EXPECT_EQ(items[0].reason, "no calibration recorded in the store: due now");
    EXPECT_TRUE(items[1].overdue);
    EXPECT_EQ(items[1].due_utc, "2026-03-01T00:00:00Z");
    EXPECT_EQ(items[1].policy, "fixed");
    EXPECT_EQ(items[1].reason, "fixed: 365 d after the calibration of 2025-03-01T00:00:00Z");
    EXPECT_EQ(items[1].last_verdict, "fail");
    EXPECT_EQ(items[1].last_state, "as-found");
    EXPECT_EQ(items[1].last_finished_utc, "2025-03-01T00:00:00Z");
    EXPECT_EQ(items[1].last_certificate.rfind("TXC-", 0), 0u) << items[1].last_certificate;
    items = lab::due_assets(*db, now, days(30));
    EXPECT_EQ(ids_of(items), (std::vector<std::string>{"E-new", "A-over", "B-soon"}));
    EXPECT_FALSE(items[2].overdue);
    items = lab::due_assets(*db, now, days(100));
    EXPECT_EQ(ids_of(items), (std::vector<std::string>{"E-new", "A-over", "B-soon", "C-later"}));
    // The boundary: due exactly at now + within is due.
    items = lab::due_assets(*db, now, days(20));
    EXPECT_EQ(ids_of(items), (std::vector<std::string>{"E-new", "A-over", "B-soon"}));
    items = lab::due_assets(*db, now, days(20) - std::chrono::seconds(1));
    EXPECT_EQ(ids_of(items), (std::vector<std::string>{"E-new", "A-over"}));
}

TEST_P(due_store, an_in_use_reference_falls_due_with_the_runs_that_name_it) {
    auto db = database::open(locator);
    lab::add_asset(*db, asset_of("REF-1", R"({"policy":"in-use","max_runs":2,"max_days":365})", std::nullopt,
                                 "reference"));
    lab::add_asset(*db, asset_of("DUT-1", ""));
    lab::record_calibration(*db, calibration("REF-1", "2026-01-01T00:00:00Z"));
    auto d = lab::current_due(*db, "REF-1");
    ASSERT_TRUE(d);
    EXPECT_EQ(d->due_utc, "2027-01-01T00:00:00Z");  // the calendar cap, no run yet
    EXPECT_NE(d->reason.find("0 of 2 runs"), std::string::npos) << d->reason;
    const std::string used = R"({"reference":"sim-vibrometer: REF-1","daq":"sim-daq: D9"})";
    lab::record_calibration(*db, calibration("DUT-1", "2026-02-01T10:00:00Z", "pass", used,
                                             "2026-02-01T09:00:00Z"));
    // A run naming another instrument whose id merely contains REF-1 does not count.
    lab::record_calibration(*db, calibration("DUT-1", "2026-02-02T10:00:00Z", "pass",
                                             R"({"reference":"sim-vibrometer: REF-10"})"));
    d = lab::current_due(*db, "REF-1");
    EXPECT_EQ(d->due_utc, "2027-01-01T00:00:00Z");
    EXPECT_NE(d->reason.find("1 of 2 runs"), std::string::npos) << d->reason;
    lab::record_calibration(*db, calibration("DUT-1", "2026-02-03T10:00:00Z", "pass", used));
    d = lab::current_due(*db, "REF-1");
    EXPECT_EQ(d->due_utc, "2026-02-03T10:00:00Z");
    EXPECT_NE(d->reason.find("run 2 since the calibration of 2026-01-01T00:00:00Z"), std::string::npos)
        << d->reason;
    const auto items = lab::due_assets(*db, at("2026-02-04T00:00:00Z"), days(0));
    ASSERT_EQ(items.size(), 1u);
    EXPECT_EQ(items[0].asset_id, "REF-1");
    EXPECT_TRUE(items[0].overdue);
    EXPECT_EQ(items[0].policy, "in-use");
}

TEST_P(due_store, a_stored_policy_that_no_longer_parses_does_not_stop_a_recording) {
    auto db = database::open(locator);
    lab::add_asset(*db, asset_of("O-1", "", 30));
    // As a version-1 store could hold it (any JSON was accepted then).
    db->session() << "UPDATE assets SET interval_policy = '{\"policy\":\"fixed\",\"days\":30}'";
    lab::record_calibration(*db, calibration("O-1", "2025-01-01T00:00:00Z"));
    const auto d = lab::current_due(*db, "O-1");
    ASSERT_TRUE(d);
    EXPECT_EQ(d->due_utc, "2025-01-31T00:00:00Z");
    EXPECT_NE(d->reason.find("(the stored policy is not valid, interval_days stands in: "
                             "interval_policy: fixed: unknown field \"days\")"),
              std::string::npos)
        << d->reason;
}

TEST_P(due_store, a_version_1_store_migrated_to_2_derives_due_dates_until_the_next_calibration) {
    {
        auto db = database::open(locator, store::schema_check::none);
        store::migrate(*db, 1);
        EXPECT_EQ(store::schema_version(*db), 1);
        lab::add_asset(*db, asset_of("V-1", "", 100));
        // A calibration as version 1 recorded it: no due row.
        db->session() << "INSERT INTO calibrations (asset_id, state, started_utc, finished_utc, "
                         "recorded_utc, method, verdict, unit, procedure_file, inputs, plugins, "
                         "bench_id, instruments, operator_name, environment, record_set_path, "
                         "record_set_sha256, results_path, results_sha256, results_json, "
                         "triaxcal_version) VALUES ('V-1', 'as-found', '2025-01-01T00:00:00Z', "
                         "'2025-01-01T00:00:00Z', '2025-01-01T00:00:00Z', 'm', 'pass', 'u', 'p', "
                         "'[]', '{}', 'b', '{}', 'o', '{}', '/r', 'x', '/r/results.json', 'v1', "
                         "'{}', 'old')";
        EXPECT_THROW(database::open(locator), store::store_error);  // older: migrate first
        EXPECT_EQ(store::migrate(*db).size(),
                  static_cast<std::size_t>(store::latest_schema_version() - 1));  // 2, 3, …
    }
    auto db = database::open(locator);
    const auto d = lab::current_due(*db, "V-1");
    ASSERT_TRUE(d);
    EXPECT_FALSE(d->stored);
    EXPECT_EQ(d->due_utc, "2025-04-11T00:00:00Z");
    const auto items = lab::due_assets(*db, at("2025-05-01T00:00:00Z"), days(0));
    ASSERT_EQ(items.size(), 1u);
    EXPECT_TRUE(items[0].overdue);
    EXPECT_EQ(items[0].reason, "fixed: no due date stored; 100 d (the asset's interval_days) after "
                               "the calibration of 2025-01-01T00:00:00Z");
    lab::record_calibration(*db, calibration("V-1", "2025-05-02T00:00:00Z"));
    EXPECT_TRUE(lab::current_due(*db, "V-1")->stored);
    EXPECT_EQ(lab::current_due(*db, "V-1")->due_utc, "2025-08-10T00:00:00Z");
}

TEST_P(due_store, a_control_chart_is_drawn_from_the_stored_points) {
    auto db = database::open(locator);
    lab::add_asset(*db, asset_of("C-1", R"({"policy":"control-chart","tolerance_percent":1,"min_days":90,"max_days":730})"));
    const char* when[] = {"2020-01-01T00:00:00Z", "2020-12-31T06:00:00Z", "2021-12-31T12:00:00Z"};
    for (int i = 0; i < 3; ++i) {
        auto c = calibration("C-1", when[i]);
        c.points[0].sensitivity = 0.1 + 0.0003 * i;
        c.points[0].expanded_relative = 2e-5;
        lab::record_calibration(*db, c);
        const auto d = lab::current_due(*db, "C-1");
        ASSERT_TRUE(d);
        EXPECT_EQ(d->policy, "control-chart");
        if (i < 2) {
            EXPECT_NE(d->reason.find("fewer than the 3 the chart needs"), std::string::npos)
                << d->reason;
        }
    }
    // As the pure function gives it (intervals_test): 483 d after the last calibration.
    const auto d = lab::current_due(*db, "C-1");
    EXPECT_EQ(d->due_utc, lab::utc_text(lab::utc_seconds(when[2]) + 483 * 86400.0)) << d->reason;
}

TEST(instrument_asset_ids, takes_each_identity_and_its_part_after_the_plugin) {
    EXPECT_EQ(lab::instrument_asset_ids(R"({"a":"sim-vibrometer: REF-1","b":"REF-2","c":3})"),
              (std::vector<std::string>{"REF-1", "REF-2", "sim-vibrometer: REF-1"}));
    EXPECT_TRUE(lab::instrument_asset_ids("not json").empty());
    EXPECT_TRUE(lab::instrument_asset_ids("[]").empty());
}

INSTANTIATE_TEST_SUITE_P(engines, due_store,
                         testing::Values(engine_param::sqlite, engine_param::postgresql), engine_name);

}  // namespace
}  // namespace triaxcal::test
