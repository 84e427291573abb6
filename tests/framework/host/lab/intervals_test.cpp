// The interval policies (lab/intervals.hpp) against hand-computed histories: each policy and
// each branch (lengthen, shorten, clamp at min and at max, control chart with drift reaching the
// tolerance, with no drift, with too few points, in-use by runs, by hours, calendar cap), and
// the policy JSON refused with a message naming the field.
#include <gtest/gtest.h>

#include "lab/assets.hpp"
#include "lab/history.hpp"
#include "lab/intervals.hpp"

namespace triaxcal::test {
namespace {

using lab::calibration_record;
using lab::compute_due;
using lab::parse_interval_policy;

constexpr double day = 86400;

calibration_record cal(long long id, const std::string& when, const std::string& state = "as-found",
                       const std::string& verdict = "pass", std::vector<double> s = {},
                       std::optional<double> u_rel = 2e-5) {
    calibration_record c;
    c.id = id;
    c.asset_id = "A";
    c.state = state;
    c.verdict = verdict;
    c.started_utc = c.finished_utc = when;
    for (std::size_t i = 0; i < s.size(); ++i) {
        lab::calibration_point_row p;
        p.frequency_hz = 10;
        p.axis = static_cast<int>(i);
        p.sensitivity = s[i];
        p.expanded_relative = u_rel;
        if (u_rel) p.coverage_factor = 2;
        c.points.push_back(p);
    }
    return c;
}

lab::due_decision due(const std::string& policy, const std::vector<calibration_record>& h,
                      std::optional<long long> asset_days = std::nullopt,
                      const std::vector<lab::usage_run>& usage = {}) {
    const auto p = parse_interval_policy(policy, asset_days);
    EXPECT_TRUE(p.has_value());
    const auto d = compute_due(*p, asset_days, h, usage);
    EXPECT_TRUE(d.has_value());
    return d.value_or(lab::due_decision{});
}

double t(const std::string& iso) { return lab::utc_seconds(iso); }

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// --- fixed -------------------------------------------------------------------------------

TEST(fixed_policy, is_the_last_calibration_plus_the_interval) {
    const auto d = due(R"({"policy":"fixed","interval_days":365})",
                       {cal(1, "2025-03-01T08:00:00Z"), cal(2, "2026-01-10T08:00:00Z")});
    EXPECT_EQ(lab::utc_text(d.due_s), "2027-01-10T08:00:00Z");
    EXPECT_EQ(d.policy, "fixed");
    EXPECT_EQ(d.calibration_id, 2);
    EXPECT_EQ(d.reason, "fixed: 365 d after the calibration of 2026-01-10T08:00:00Z");
}

TEST(fixed_policy, without_a_policy_is_the_assets_interval_days) {
    const auto d = due("", {cal(1, "2026-01-10T08:00:00Z")}, 180);
    EXPECT_EQ(lab::utc_text(d.due_s), "2026-07-09T08:00:00Z");  // 21+28+31+30+31+30+9 days
    EXPECT_TRUE(has(d.reason, "the asset's interval_days"));
    EXPECT_FALSE(parse_interval_policy("", std::nullopt).has_value());  // no interval at all
}

TEST(fixed_policy, no_calibration_gives_no_due_date) {
    const auto p = parse_interval_policy(R"({"policy":"fixed","interval_days":30})", std::nullopt);
    EXPECT_FALSE(compute_due(*p, std::nullopt, {}).has_value());
}

// --- staircase ---------------------------------------------------------------------------

const std::string stairs =
    R"({"policy":"staircase","initial_days":365,"lengthen_factor":1.25,"shorten_factor":0.5,)"
    R"("min_days":90,"max_days":730})";

TEST(staircase_policy, the_first_calibration_starts_at_the_initial_interval) {
    const auto d = due(stairs, {cal(1, "2026-01-01T00:00:00Z")});
    EXPECT_EQ(d.due_s, t("2026-01-01T00:00:00Z") + 365 * day);
    EXPECT_TRUE(has(d.reason, "first calibration (as-found pass on 2026-01-01T00:00:00Z), initial 365 d"))
        << d.reason;
}

TEST(staircase_policy, an_in_tolerance_as_found_result_lengthens) {
    for (const std::string v : {"pass", "conditional-pass"}) {
        const auto d = due(stairs, {cal(1, "2025-01-01T00:00:00Z"), cal(2, "2026-01-01T00:00:00Z", "as-found", v)});
        EXPECT_EQ(d.due_s, t("2026-01-01T00:00:00Z") + 456 * day) << v;  // 365 × 1.25 = 456.25
        EXPECT_TRUE(has(d.reason, "(in tolerance), 365 d × 1.25 = 456 d; due 456 d")) << d.reason;
    }
}

TEST(staircase_policy, an_out_of_tolerance_as_found_result_shortens) {
    for (const std::string v : {"fail", "conditional-fail"}) {
        const auto d = due(stairs, {cal(1, "2025-01-01T00:00:00Z"), cal(2, "2026-01-01T00:00:00Z", "as-found", v)});
        EXPECT_EQ(d.due_s, t("2026-01-01T00:00:00Z") + 183 * day) << v;  // 182.5, half up
        EXPECT_TRUE(has(d.reason, "(out of tolerance), 365 d × 0.5 = 183 d")) << d.reason;
    }
}

TEST(staircase_policy, lengthening_is_clamped_at_the_maximum) {
    // 365 → 456 → 570 → 713 (712.5) → 891, clamped to 730.
    std::vector<calibration_record> h = {cal(1, "2020-01-01T00:00:00Z")};
    for (int i = 0; i < 4; ++i) h.push_back(cal(2 + i, "202" + std::to_string(1 + i) + "-01-01T00:00:00Z"));
    const auto d = due(stairs, h);
    EXPECT_EQ(d.due_s, t("2024-01-01T00:00:00Z") + 730 * day);
    EXPECT_TRUE(has(d.reason, "713 d × 1.25 = 891 d, clamped to the maximum 730 d")) << d.reason;
    h.pop_back();
    EXPECT_EQ(due(stairs, h).due_s, t("2023-01-01T00:00:00Z") + 713 * day);
}

TEST(staircase_policy, shortening_is_clamped_at_the_minimum) {
    // 365 → 183 → 92 (91.5) → 46, raised to 90.
    const auto d = due(stairs, {cal(1, "2020-01-01T00:00:00Z"), cal(2, "2020-06-01T00:00:00Z", "as-found", "fail"),
                                cal(3, "2020-09-01T00:00:00Z", "as-found", "fail"),
                                cal(4, "2020-12-01T00:00:00Z", "as-found", "fail")});
    EXPECT_EQ(d.due_s, t("2020-12-01T00:00:00Z") + 90 * day);
    EXPECT_TRUE(has(d.reason, "92 d × 0.5 = 46 d, raised to the minimum 90 d")) << d.reason;
}

TEST(staircase_policy, an_as_left_or_undecided_result_leaves_the_interval) {
    // Found out of tolerance, adjusted and found good as left: 183 d from the as-left time.
    auto d = due(stairs, {cal(1, "2025-01-01T00:00:00Z"), cal(2, "2026-01-01T00:00:00Z", "as-found", "fail"),
                          cal(3, "2026-01-01T10:00:00Z", "as-left", "pass")});
    EXPECT_EQ(d.due_s, t("2026-01-01T10:00:00Z") + 183 * day);
    EXPECT_EQ(d.calibration_id, 3);
    EXPECT_TRUE(has(d.reason, "365 d × 0.5 = 183 d; unchanged by the as-left pass")) << d.reason;
    d = due(stairs, {cal(1, "2025-01-01T00:00:00Z"), cal(2, "2026-01-01T00:00:00Z", "as-found", "inconclusive")});
    EXPECT_EQ(d.due_s, t("2026-01-01T00:00:00Z") + 365 * day);
    EXPECT_TRUE(has(d.reason, "(no tolerance decision)")) << d.reason;
}

TEST(staircase_policy, takes_the_assets_interval_days_as_initial) {
    const auto d = due(R"({"policy":"staircase","lengthen_factor":2,"shorten_factor":0.5,"min_days":30,"max_days":400})",
                       {cal(1, "2025-01-01T00:00:00Z"), cal(2, "2025-03-01T00:00:00Z")}, 100);
    EXPECT_EQ(d.due_s, t("2025-03-01T00:00:00Z") + 200 * day);
}

// --- control chart -----------------------------------------------------------------------

// Three calibrations 365.25 d apart: t = 0, 1, 2 years from 2020-01-01.
const char* const year0 = "2020-01-01T00:00:00Z";
const char* const year1 = "2020-12-31T06:00:00Z";
const char* const year2 = "2021-12-31T12:00:00Z";

std::string chart(double tolerance_percent, const std::string& extra = "") {
    return R"({"policy":"control-chart","tolerance_percent":)" + std::to_string(tolerance_percent) +
           R"(,"min_days":90,"max_days":730)" + extra + "}";
}

TEST(control_chart_policy, a_drift_reaches_the_tolerance) {
    // S = 0.1 + 0.0003·t, u = U/k = 2e-5·S/2 ≈ 1e-6: deviation from the first value 0.0003·t
    // plus U(t) = 2·√(u²/3 + (t − 1)²·u²/2) reaches 1 % of 0.1 at t ≈ 3.3217 years, i.e.
    // 1.3217 years = 482.8 d after the last calibration: due on the 483rd day.
    const auto d = due(chart(1), {cal(1, year0, "as-found", "pass", {0.1}), cal(2, year1, "as-found", "pass", {0.1003}),
                                  cal(3, year2, "as-found", "pass", {0.1006})});
    EXPECT_EQ(d.due_s, t(year2) + 483 * day) << d.reason;
    EXPECT_TRUE(has(d.reason, "S_xx at 10 Hz (drift 0.299 %/year over 3 calibrations) reaches ±1 % 483 d"))
        << d.reason;
}

TEST(control_chart_policy, the_earliest_series_decides) {
    // S_yy drifts 0.0004 a year: 0.0004·t + U(t) reaches 0.001 at t ≈ 2.4940 years, 180.4 d
    // after the last calibration (S_xx, as above, after 482.8 d).
    const auto d = due(chart(1), {cal(1, year0, "as-found", "pass", {0.1, 0.1}),
                                  cal(2, year1, "as-found", "pass", {0.1003, 0.1004}),
                                  cal(3, year2, "as-found", "pass", {0.1006, 0.1008})});
    EXPECT_EQ(d.due_s, t(year2) + 181 * day) << d.reason;
    EXPECT_TRUE(has(d.reason, "S_yy at 10 Hz (drift 0.398 %/year over 3 calibrations) reaches ±1 % 181 d"))
        << d.reason;
}

TEST(control_chart_policy, a_date_before_min_days_is_raised_to_it) {
    // With a 0.65 % tolerance S_xx reaches it at t ≈ 2.1600 years, 58.4 d after the last one.
    const auto d = due(chart(0.65), {cal(1, year0, "as-found", "pass", {0.1}),
                                     cal(2, year1, "as-found", "pass", {0.1003}),
                                     cal(3, year2, "as-found", "pass", {0.1006})});
    EXPECT_EQ(d.due_s, t(year2) + 90 * day);
    EXPECT_TRUE(has(d.reason, "reaches ±0.65 % 59 d after the last calibration, raised to the minimum 90 d"))
        << d.reason;
}

TEST(control_chart_policy, no_drift_stays_within_the_tolerance_up_to_max_days) {
    const auto d = due(chart(1), {cal(1, year0, "as-found", "pass", {0.1}), cal(2, year1, "as-found", "pass", {0.1}),
                                  cal(3, year2, "as-found", "pass", {0.1})});
    EXPECT_EQ(d.due_s, t(year2) + 730 * day);
    EXPECT_TRUE(has(d.reason, "stays within ±1 % up to the maximum 730 d")) << d.reason;
}

TEST(control_chart_policy, too_few_points_fall_back_saying_so) {
    const std::vector<calibration_record> two = {cal(1, year0, "as-found", "pass", {0.1}),
                                                 cal(2, year1, "as-found", "pass", {0.1003})};
    auto d = due(chart(1), two, 365);
    EXPECT_EQ(d.due_s, t(year1) + 365 * day);
    EXPECT_TRUE(has(d.reason, "2 calibrations, fewer than the 3 the chart needs; fallback 365 d "
                              "(the asset's interval_days)"))
        << d.reason;
    d = due(chart(1, R"(,"fallback_days":1000)"), two);
    EXPECT_EQ(d.due_s, t(year1) + 730 * day);
    EXPECT_TRUE(has(d.reason, "fallback 1000 d (fallback_days), clamped to 730 d")) << d.reason;
    d = due(chart(1), two);
    EXPECT_EQ(d.due_s, t(year1) + 90 * day);  // no fallback at all: the shortest interval
    // min_points 2: two calibrations are a chart.
    d = due(chart(1, R"(,"min_points":2)"), two);
    EXPECT_TRUE(has(d.reason, "(drift 0.3 %/year over 2 calibrations)")) << d.reason;
}

TEST(control_chart_policy, values_without_an_uncertainty_fall_back_naming_the_reason) {
    const auto d = due(chart(1, R"(,"fallback_days":200)"),
                       {cal(1, year0, "as-found", "pass", {0.1}, std::nullopt),
                        cal(2, year1, "as-found", "pass", {0.1003}, std::nullopt),
                        cal(3, year2, "as-found", "pass", {0.1006}, std::nullopt)});
    EXPECT_EQ(d.due_s, t(year2) + 200 * day);
    EXPECT_TRUE(has(d.reason, "no drift to chart (S_xx at 10 Hz: a calibration without an uncertainty)"))
        << d.reason;
}

TEST(control_chart_policy, scatter_beyond_the_uncertainties_brings_the_date_forward) {
    // The same drift with the middle value off the line by 20 u: the Birge ratio widens U.
    const auto clean = due(chart(1), {cal(1, year0, "as-found", "pass", {0.1}), cal(2, year1, "as-found", "pass", {0.1003}),
                                      cal(3, year2, "as-found", "pass", {0.1006})});
    const auto noisy = due(chart(1), {cal(1, year0, "as-found", "pass", {0.1}), cal(2, year1, "as-found", "pass", {0.10032}),
                                      cal(3, year2, "as-found", "pass", {0.1006})});
    EXPECT_LT(noisy.due_s, clean.due_s);
    EXPECT_TRUE(has(noisy.reason, "Birge ratio")) << noisy.reason;
}

// --- in use ------------------------------------------------------------------------------

std::vector<lab::usage_run> runs_of_hours(const std::string& from, int n, double hours) {
    std::vector<lab::usage_run> v;
    for (int i = 0; i < n; ++i) {
        const double start = t(from) + i * day;
        v.push_back({start, start + hours * 3600});
    }
    return v;
}

TEST(in_use_policy, is_due_when_the_run_limit_is_reached) {
    auto usage = runs_of_hours("2026-02-01T08:00:00Z", 4, 1);
    usage.push_back({t("2025-12-01T08:00:00Z"), t("2025-12-01T09:00:00Z")});  // before: not counted
    const auto d = due(R"({"policy":"in-use","max_runs":3})", {cal(1, "2026-01-01T00:00:00Z")}, {}, usage);
    EXPECT_EQ(lab::utc_text(d.due_s), "2026-02-03T09:00:00Z");  // the third run's end
    EXPECT_TRUE(has(d.reason, "run 3 since the calibration of 2026-01-01T00:00:00Z ended "
                              "2026-02-03T09:00:00Z (limit 3 runs)"))
        << d.reason;
}

TEST(in_use_policy, is_due_when_the_hours_of_use_are_reached) {
    // Runs of 4 h: 4, 8, then 10 h two hours into the third.
    const auto d = due(R"({"policy":"in-use","max_hours":10,"max_runs":50})", {cal(1, "2026-01-01T00:00:00Z")}, {},
                       runs_of_hours("2026-02-01T08:00:00Z", 5, 4));
    EXPECT_EQ(lab::utc_text(d.due_s), "2026-02-03T10:00:00Z");
    EXPECT_TRUE(has(d.reason, "10 h of use since the calibration of 2026-01-01T00:00:00Z reached "
                              "2026-02-03T10:00:00Z, during run 3"))
        << d.reason;
}

TEST(in_use_policy, the_calendar_cap_comes_first_when_use_is_light) {
    const auto d = due(R"({"policy":"in-use","max_runs":50,"max_hours":100,"max_days":30})",
                       {cal(1, "2026-01-01T00:00:00Z")}, {}, runs_of_hours("2026-01-05T08:00:00Z", 2, 1.5));
    EXPECT_EQ(lab::utc_text(d.due_s), "2026-01-31T00:00:00Z");
    EXPECT_TRUE(d.by_date);
    EXPECT_EQ(d.reason, "in-use: 2 of 50 runs, 3 of 100 h used since the calibration of "
                        "2026-01-01T00:00:00Z; calendar cap 30 d");
    // The run limit before the cap: the run decides.
    const auto e = due(R"({"policy":"in-use","max_runs":2,"max_days":30})", {cal(1, "2026-01-01T00:00:00Z")}, {},
                       runs_of_hours("2026-01-05T08:00:00Z", 2, 1.5));
    EXPECT_EQ(lab::utc_text(e.due_s), "2026-01-06T09:30:00Z");
}

TEST(in_use_policy, below_its_limits_and_without_a_cap_has_no_date) {
    const auto d = due(R"({"policy":"in-use","max_runs":5})", {cal(1, "2026-01-01T00:00:00Z")}, {},
                       runs_of_hours("2026-01-05T08:00:00Z", 1, 1));
    EXPECT_FALSE(d.by_date);
    EXPECT_EQ(d.due_s, lab::no_due_date_s);
    EXPECT_EQ(lab::utc_text(d.due_s), "9999-12-31T23:59:59Z");
    EXPECT_TRUE(has(d.reason, "1 of 5 runs used since the calibration of 2026-01-01T00:00:00Z; due when a limit is reached (no calendar cap)")) << d.reason;
}

// --- the JSON, refused ----------------------------------------------------------------------

TEST(interval_policy_json, bad_policies_are_refused_naming_the_field) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"nonsense", "is not JSON text"},
        {"[1]", "must be a JSON object"},
        {R"({"days":3})", "needs \"policy\""},
        {R"({"policy":"stair-case"})", "did you mean \"staircase\"?"},
        {R"({"policy":"fixed","interval_days":"365"})", "\"interval_days\" must be a whole number of days from 1 to 36500, got \"365\""},
        {R"({"policy":"fixed","interval_days":365.5})", "\"interval_days\" must be a whole number"},
        {R"({"policy":"fixed","interval_days":0})", "from 1 to 36500, got 0"},
        {R"({"policy":"fixed","interval_days":1e30})", "\"interval_days\" must be a whole number"},
        {R"({"policy":"fixed","interval_days":18446744073709551615})", "\"interval_days\" must be a whole number"},
        {R"({"policy":"fixed","days":365})", "fixed: unknown field \"days\""},
        {R"({"policy":"fixed"})", "fixed: needs \"interval_days\""},
        {R"({"policy":"staircase","initial_days":365,"lenghten_factor":1.2,"shorten_factor":0.5,"min_days":90,"max_days":730})",
         "did you mean \"lengthen_factor\"?"},
        {R"({"policy":"staircase","initial_days":365,"lengthen_factor":1.2,"shorten_factor":1.5,"min_days":90,"max_days":730})",
         "staircase: \"shorten_factor\" must be a number in (0, 1], got 1.5"},
        {R"({"policy":"staircase","initial_days":365,"lengthen_factor":1.2,"shorten_factor":0.5,"min_days":900,"max_days":730})",
         "\"min_days\" (900) must not exceed \"max_days\" (730)"},
        {R"({"policy":"staircase","initial_days":50,"lengthen_factor":1.2,"shorten_factor":0.5,"min_days":90,"max_days":730})",
         "the initial interval (50 d) must be within"},
        {R"({"policy":"staircase","initial_days":365,"shorten_factor":0.5,"min_days":90,"max_days":730})",
         "staircase: needs \"lengthen_factor\""},
        {R"({"policy":"control-chart","min_days":90,"max_days":730})", "control-chart: needs \"tolerance_percent\""},
        {R"({"policy":"control-chart","tolerance_percent":-1,"min_days":90,"max_days":730})",
         "\"tolerance_percent\" must be a number in (0, 100)"},
        {R"({"policy":"control-chart","tolerance_percent":true,"min_days":90,"max_days":730})",
         "\"tolerance_percent\" must be a number"},
        {R"({"policy":"control-chart","tolerance_percent":1,"min_days":90,"max_days":730,"min_points":1})",
         "\"min_points\" must be a whole number of calibrations from 2"},
        {R"({"policy":"in-use","max_days":30})", "in-use: needs \"max_runs\" or \"max_hours\""},
        {R"({"policy":"in-use","max_runs":-3})", "\"max_runs\" must be a whole number of runs"},
    };
    for (const auto& [text, expected] : cases) {
        const std::string p = lab::interval_policy_problem(text, std::nullopt);
        EXPECT_NE(p.find(expected), std::string::npos) << text << " gave: " << p;
        try {
            parse_interval_policy(text, std::nullopt);
            ADD_FAILURE() << text << " was accepted";
        } catch (const error& e) {
            EXPECT_NE(std::string(e.what()).find("interval_policy: "), std::string::npos) << e.what();
        }
    }
    // The asset's interval_days stands in for a missing interval.
    EXPECT_EQ(lab::interval_policy_problem(R"({"policy":"fixed"})", 365), "");
}

TEST(interval_policy_json, asset_problem_names_the_interval_policy_field) {
    lab::asset a;
    a.id = "A";
    a.serial = a.model = a.manufacturer = a.owner = a.location = "x";
    a.kind = "dut";
    a.interval_policy = R"({"policy":"in-use"})";
    std::string field;
    EXPECT_EQ(lab::asset_problem(a, &field), "in-use: needs \"max_runs\" or \"max_hours\" (or both)");
    EXPECT_EQ(field, "interval_policy");
    a.interval_policy = R"({"policy":"in-use","max_hours":12.5})";
    EXPECT_EQ(lab::asset_problem(a, &field), "");
}

TEST(interval_policy_json, verdicts_in_and_out_of_tolerance) {
    EXPECT_EQ(lab::verdict_in_tolerance("pass"), true);
    EXPECT_EQ(lab::verdict_in_tolerance("conditional-pass"), true);
    EXPECT_EQ(lab::verdict_in_tolerance("fail"), false);
    EXPECT_EQ(lab::verdict_in_tolerance("conditional-fail"), false);
    EXPECT_FALSE(lab::verdict_in_tolerance("inconclusive").has_value());
    EXPECT_FALSE(lab::verdict_in_tolerance("not-set").has_value());
}

}  // namespace
}  // namespace triaxcal::test
