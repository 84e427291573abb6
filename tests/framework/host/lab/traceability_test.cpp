// The traceability guard's rule (lab/traceability.hpp) against hand-made store contents: each
// problem and each branch of the last-calibration and due-date rules; then the same read from a
// store on both engines (due_dates rows chosen by set_utc, then id).
#include <gtest/gtest.h>
#include <soci/soci.h>

#include <nlohmann/json.hpp>

#include "lab/assets.hpp"
#include "lab/calibrations.hpp"
#include "lab/traceability.hpp"
#include "store/database.hpp"
#include "store_fixture.hpp"

namespace triaxcal::test {
namespace {

using lab::reference_problem;

lab::bench_reference ref(const std::string& asset,
                         std::optional<procedure::reference_certificate> cert = std::nullopt) {
    lab::bench_reference r;
    r.role = "reference";
    r.plugin = "sim-vibrometer";
    r.asset = asset;
    r.asset_where = {"bench.yaml", 12, 12};
    r.certificate = std::move(cert);
    return r;
}

procedure::reference_certificate cert(const std::string& date) {
    return {"PTB-1", "PTB", date, "the SI", {}};
}

lab::asset asset_of(const std::string& id, std::optional<long long> interval = 365) {
    lab::asset a;
    a.id = id;
    a.serial = "SN-" + id;
    a.model = "LDV-5000";
    a.kind = "reference";
    a.manufacturer = "Acme";
    a.owner = "lab";
    a.location = "bench 1";
    a.interval_days = interval;
    return a;
}

lab::calibration_record cal(long long id, const std::string& finished, const std::string& verdict,
                            const std::string& number = "") {
    lab::calibration_record c;
    c.id = id;
    c.finished_utc = finished;
    c.verdict = verdict;
    c.certificate_number = number;
    c.bench_id = "bench-0";
    return c;
}

lab::reference_check judge(const lab::bench_reference& r, const std::optional<lab::asset>& a,
                           const std::vector<lab::calibration_record>& cals,
                           const std::optional<lab::due_row>& due, const std::string& now) {
    return lab::judge_reference(r, a, cals, due, now, "lab.db");
}

TEST(traceability_rule, times_are_normalised_and_days_added_across_a_leap_day) {
    EXPECT_EQ(lab::normalised_utc("2027-03-01", true), "2027-03-01T23:59:59Z");
    EXPECT_EQ(lab::normalised_utc("2027-03-01", false), "2027-03-01T00:00:00Z");
    EXPECT_EQ(lab::normalised_utc("2027-03-01T10:11:12.5Z", true), "2027-03-01T10:11:12Z");
    EXPECT_EQ(lab::normalised_utc("2027-03-01 10:11:12+00:00", true), "2027-03-01T10:11:12Z");
    EXPECT_EQ(lab::normalised_utc("2027-02-29", true), "");  // not a day of 2027
    EXPECT_EQ(lab::normalised_utc("soon", true), "");
    EXPECT_EQ(lab::add_days("2027-02-28T12:00:00Z", 1), "2027-03-01T12:00:00Z");
    EXPECT_EQ(lab::add_days("2028-02-28T12:00:00Z", 1), "2028-02-29T12:00:00Z");
    EXPECT_EQ(lab::add_days("2026-03-02T00:00:00Z", 730), "2028-03-01T00:00:00Z");
}

TEST(traceability_rule, unknown_and_retired_assets) {
    auto c = judge(ref("LDV-1"), std::nullopt, {}, std::nullopt, "2027-01-01T00:00:00Z");
    EXPECT_EQ(c.problem, reference_problem::unknown);
    EXPECT_EQ(c.message, "LDV-1 is not an asset of lab.db");
    lab::asset a = asset_of("LDV-1");
    a.retired = true;
    a.retired_utc = "2026-06-01T00:00:00Z";
    a.retired_reason = "dropped";
    c = judge(ref("LDV-1", cert("2026-05-01")), a, {}, std::nullopt, "2027-01-01T00:00:00Z");
    EXPECT_EQ(c.problem, reference_problem::retired);
    EXPECT_EQ(c.message, "LDV-1 was retired on 2026-06-01T00:00:00Z (dropped)");
}

TEST(traceability_rule, a_valid_calibration_is_the_newest_one_and_not_failed) {
    const lab::asset a = asset_of("LDV-1");
    const std::string now = "2026-12-01T00:00:00Z";
    // Nothing at all.
    auto c = judge(ref("LDV-1"), a, {}, std::nullopt, now);
    EXPECT_EQ(c.problem, reference_problem::no_valid_calibration);
    EXPECT_EQ(c.message, "LDV-1 has no valid calibration: none in lab.db, and the bench file "
                         "states no certificate for it");
    // The newest failed (an older pass does not count).
    c = judge(ref("LDV-1"), a,
              {cal(1, "2026-01-01T00:00:00Z", "pass"), cal(2, "2026-06-01T00:00:00Z", "fail", "TXC-2")},
              std::nullopt, now);
    EXPECT_EQ(c.problem, reference_problem::no_valid_calibration);
    EXPECT_EQ(c.message, "LDV-1 has no valid calibration: its last, calibration #2 of "
                         "2026-06-01T00:00:00Z (certificate TXC-2, verdict fail), did not pass");
    c = judge(ref("LDV-1"), a, {cal(2, "2026-06-01T00:00:00Z", "conditional-fail")}, std::nullopt, now);
    EXPECT_EQ(c.problem, reference_problem::no_valid_calibration);
    // As-found fail, then as-left pass: valid.
    c = judge(ref("LDV-1"), a,
              {cal(2, "2026-06-01T00:00:00Z", "fail"), cal(3, "2026-06-01T10:00:00Z", "pass")},
              std::nullopt, now);
    EXPECT_EQ(c.problem, reference_problem::none) << c.message;
    ASSERT_TRUE(c.last);
    EXPECT_EQ(c.last->id, 3);
    EXPECT_EQ(c.due.utc, "2027-06-01T10:00:00Z");
    // Every other verdict is valid (no limits: not-set).
    for (const char* v : {"conditional-pass", "inconclusive", "not-set"})
        EXPECT_EQ(judge(ref("LDV-1"), a, {cal(4, "2026-06-01T00:00:00Z", v)}, std::nullopt, now).problem,
                  reference_problem::none) << v;
    // A certificate in the bench file newer than the failed store calibration: the certificate.
    c = judge(ref("LDV-1", cert("2026-07-01")), a, {cal(2, "2026-06-01T00:00:00Z", "fail")},
              std::nullopt, now);
    EXPECT_EQ(c.problem, reference_problem::none) << c.message;
    EXPECT_FALSE(c.last->from_store);
    EXPECT_EQ(c.last->certificate_number, "PTB-1");
    EXPECT_EQ(c.due.utc, "2027-07-01T00:00:00Z");
    EXPECT_EQ(c.due.basis, "last calibration 2026-07-01 + interval of 365 days");
    // An older certificate does not hide a newer failed calibration.
    c = judge(ref("LDV-1", cert("2026-05-01")), a, {cal(2, "2026-06-01T00:00:00Z", "fail")},
              std::nullopt, now);
    EXPECT_EQ(c.problem, reference_problem::no_valid_calibration);
}

TEST(traceability_rule, the_due_date_is_the_newest_row_else_the_interval) {
    const lab::asset a = asset_of("LDV-1", 730);
    const auto r = ref("LDV-1", cert("2026-03-02"));
    // Interval: due 2028-03-01T00:00:00Z; that very second is not past it, the next one is.
    EXPECT_EQ(judge(r, a, {}, std::nullopt, "2028-03-01T00:00:00Z").problem, reference_problem::none);
    auto c = judge(r, a, {}, std::nullopt, "2028-03-01T00:00:01Z");
    EXPECT_EQ(c.problem, reference_problem::overdue);
    EXPECT_EQ(c.message, "LDV-1 is past its due date: due 2028-03-01T00:00:00Z (last calibration "
                         "2026-03-02 + interval of 730 days); last calibrated: certificate PTB-1 "
                         "of 2026-03-02 (issued by PTB, stated in the bench file)");
    // A due_dates row wins both ways: earlier than the interval's date ...
    const lab::due_row early{7, "2027-01-01", "staircase", "shortened after an out-of-tolerance as-found",
                             "2026-09-01T00:00:00Z"};
    c = judge(r, a, {}, early, "2027-01-02T00:00:00Z");
    EXPECT_EQ(c.problem, reference_problem::overdue);
    EXPECT_EQ(c.due.utc, "2027-01-01T23:59:59Z");  // a date alone: through that day
    EXPECT_EQ(c.due.basis, "due_dates row 7, policy staircase, set 2026-09-01T00:00:00Z: shortened "
                           "after an out-of-tolerance as-found");
    EXPECT_EQ(judge(r, a, {}, early, "2027-01-01T23:00:00Z").problem, reference_problem::none);
    // ... and later.
    const lab::due_row late{8, "2029-01-01T00:00:00Z", "fixed", "", "2026-09-01T00:00:00Z"};
    EXPECT_EQ(judge(r, a, {}, late, "2028-06-01T00:00:00Z").problem, reference_problem::none);
    // A due date that is not a time is not taken to lie ahead.
    const lab::due_row garbled{9, "next spring", "fixed", "", "2026-09-01T00:00:00Z"};
    c = judge(r, a, {}, garbled, "2026-10-01T00:00:00Z");
    EXPECT_EQ(c.problem, reference_problem::overdue);
    EXPECT_NE(c.message.find("has a due date that is not a date (\"next spring\""), std::string::npos);
    // Neither a row nor an interval: no due date, not refused, and said.
    c = judge(r, asset_of("LDV-1", std::nullopt), {}, std::nullopt, "2040-01-01T00:00:00Z");
    EXPECT_EQ(c.problem, reference_problem::none);
    // And that the certificate stands in for a calibration the store does not have.
    EXPECT_EQ(c.note, "LDV-1: no calibration of it is recorded in lab.db; the bench file's "
                      "certificate PTB-1 of 2026-03-02 is taken as its calibration (`triaxcal due` "
                      "reads the store alone and lists it as due); LDV-1 has no due date (no "
                      "due_dates row, no interval_days); last calibrated: certificate PTB-1 of "
                      "2026-03-02 (issued by PTB, stated in the bench file)");
}

TEST(traceability_rule, the_record_names_the_certificates_and_the_override) {
    const lab::asset a = asset_of("LDV-1", 30);
    const auto r = ref("LDV-1", cert("2026-03-02"));
    lab::bench_reference daq;
    daq.role = "daq";
    daq.plugin = "sim-daq";
    daq.certificate = procedure::reference_certificate{"E-7", "EVCL", "2026-11-20", "", {}};
    std::vector<lab::reference_check> checks{judge(r, a, {}, std::nullopt, "2026-12-01T00:00:00Z")};
    ASSERT_EQ(checks[0].problem, reference_problem::overdue);
    lab::traceability_override o{"the only vibrometer", "erika", "2026-12-01T00:00:00Z", {&checks[0]}};
    const std::string text =
        lab::traceability_json("b", {r, daq}, &checks, "lab.db", "2026-12-01T00:00:00Z", o);
    const auto j = nlohmann::json::parse(text);
    EXPECT_EQ(j["format"], "triaxcal-traceability/1");
    ASSERT_EQ(j["references"].size(), 2u);
    EXPECT_EQ(j["references"][0]["certificate"]["number"], "PTB-1");
    EXPECT_EQ(j["references"][0]["check"]["status"], "overridden");
    EXPECT_EQ(j["references"][0]["instrument"]["serial"], "SN-LDV-1");
    EXPECT_EQ(j["references"][1]["asset"], nullptr);
    EXPECT_EQ(j["references"][1]["check"]["status"], "no asset named");
    EXPECT_EQ(j["references"][1]["certificate"]["issued_by"], "EVCL");
    const auto back = lab::read_override(text, "t.json");
    ASSERT_TRUE(back);
    EXPECT_EQ(back->reason, "the only vibrometer");
    EXPECT_EQ(back->operator_name, "erika");
    EXPECT_EQ(back->assets, std::vector<std::string>{"LDV-1"});
    EXPECT_EQ(lab::override_note(o),
              "traceability guard overridden by erika at 2026-12-01T00:00:00Z: \"the only "
              "vibrometer\" — LDV-1 (reference): past its due date");
    EXPECT_FALSE(lab::read_override(lab::traceability_json("b", {r}, nullptr, "", "", std::nullopt), "t"));
    EXPECT_THROW(lab::read_override("{\"format\": \"other\"}", "t.json"), error);
    EXPECT_THROW(lab::read_override("{", "t.json"), error);
}

class traceability_store : public store_test {};

void add_due(store::database& db, const std::string& asset, const std::string& due,
             const std::string& policy, const std::string& set) {
    const std::string reason = "test";
    db.session() << "INSERT INTO due_dates (asset_id, due_utc, policy, reason, set_utc) VALUES "
                    "(:a, :d, :p, :r, :s)",
        soci::use(asset), soci::use(due), soci::use(policy), soci::use(reason), soci::use(set);
}

TEST_P(traceability_store, the_store_gives_each_asset_its_calibrations_and_newest_due_row) {
    auto db = store::database::open(locator);
    lab::add_asset(*db, asset_of("LDV-0001", 365));
    lab::add_asset(*db, asset_of("DAQ-0007", 365));
    // Two rows set at the same time: the later id wins; a row set earlier loses whatever its date.
    add_due(*db, "LDV-0001", "2030-01-01", "fixed", "2026-05-01T00:00:00Z");
    add_due(*db, "LDV-0001", "2026-06-01", "staircase", "2026-04-01T00:00:00Z");
    add_due(*db, "LDV-0001", "2026-07-01", "control-chart", "2026-05-01T00:00:00Z");
    const auto row = lab::newest_due_row(*db, "LDV-0001");
    ASSERT_TRUE(row);
    EXPECT_EQ(row->due_utc, "2026-07-01");
    EXPECT_EQ(row->policy, "control-chart");
    EXPECT_FALSE(lab::newest_due_row(*db, "DAQ-0007"));

    lab::bench_reference daq = ref("DAQ-0007");
    daq.role = "daq";
    const auto checks = lab::check_references(
        *db, {ref("LDV-0001", cert("2026-03-02")), daq, ref("LDV-0002")}, "2026-08-01T00:00:00Z");
    ASSERT_EQ(checks.size(), 3u);
    EXPECT_EQ(checks[0].problem, reference_problem::overdue);
    EXPECT_EQ(checks[0].due.utc, "2026-07-01T23:59:59Z");
    EXPECT_EQ(checks[1].problem, reference_problem::no_valid_calibration);
    EXPECT_EQ(checks[2].problem, reference_problem::unknown);
    EXPECT_NE(checks[2].message.find("; did you mean LDV-0001?"), std::string::npos) << checks[2].message;
}

INSTANTIATE_TEST_SUITE_P(engines, traceability_store,
                         testing::Values(engine_param::sqlite, engine_param::postgresql),
                         engine_name);

}  // namespace
}  // namespace triaxcal::test
