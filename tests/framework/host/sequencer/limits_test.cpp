// Limits give the verdict: main sensitivity against the nominal, transverse against the main.
#include <gtest/gtest.h>

#include <cmath>

#include "sequencer/analysis.hpp"
#include "sequencer/conformity.hpp"

using namespace triaxcal;

namespace {
calibration_result one_point(double sxx, double syx) {
    calibration_result r;
    calibration_point p;
    p.frequency_hz = 1;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) p.sensitivity[i][j] = i == j ? 1.0 : 0.0;
    p.sensitivity[0][0] = sxx;
    p.sensitivity[1][0] = syx;
    r.points.push_back(p);
    return r;
}
}  // namespace

TEST(limits, verdict_from_main_and_transverse_limits) {
    procedure::limits_spec l;
    l.main_tolerance_percent = 5;
    l.transverse_max_percent = 5;
    auto ok = one_point(1.049, 0.049);
    sequencer::apply_limits(ok, l, 1.0);
    EXPECT_EQ(ok.outcome, verdict::pass);
    EXPECT_TRUE(ok.notes.empty());

    auto main_out = one_point(1.051, 0.0);
    sequencer::apply_limits(main_out, l, 1.0);
    EXPECT_EQ(main_out.outcome, verdict::fail);
    ASSERT_EQ(main_out.notes.size(), 1u);
    EXPECT_NE(main_out.notes[0].find("S_xx"), std::string::npos);

    // |S_yx / S_xx| = 0.06 / 1.2 = 5 % is on the limit (pass); 0.061 / 1.2 is over it.
    auto on_limit = one_point(1.2, 0.06);
    procedure::limits_spec t;
    t.transverse_max_percent = 5;
    sequencer::apply_limits(on_limit, t, 1.0);
    EXPECT_EQ(on_limit.outcome, verdict::pass);
    auto over = one_point(1.2, 0.061);
    sequencer::apply_limits(over, t, 1.0);
    EXPECT_EQ(over.outcome, verdict::fail);
    EXPECT_NE(over.notes.at(0).find("S_yx / S_xx"), std::string::npos);

    auto none = one_point(2.0, 1.0);
    sequencer::apply_limits(none, {}, 1.0);
    EXPECT_EQ(none.outcome, verdict::not_set);
}

TEST(limits, a_limit_on_undetermined_entries_is_inconclusive_not_pass) {
    // e.g. tilted-clamp, which does not determine transverse sensitivities, under a transverse
    // limit: nothing shows the limit is met, so the verdict is not "pass".
    procedure::limits_spec l;
    l.transverse_max_percent = 1;
    auto r = one_point(1.0, 0.0);
    r.points[0].sensitivity[1][0].reset();
    r.points[0].sensitivity[2][1].reset();
    sequencer::apply_limits(r, l, 1.0);
    EXPECT_EQ(r.outcome, verdict::inconclusive);
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_EQ(r.notes[0], "inconclusive: 1 Hz: transverse_max_percent not checked: the method does "
                          "not determine S_yx, S_zy");
    EXPECT_STREQ(to_string(r.outcome), "inconclusive");

    // A main sensitivity the method leaves undetermined, under the main tolerance: the same.
    procedure::limits_spec m;
    m.main_tolerance_percent = 5;
    auto no_main = one_point(1.0, 0.0);
    no_main.points[0].sensitivity[2][2].reset();
    sequencer::apply_limits(no_main, m, 1.0);
    EXPECT_EQ(no_main.outcome, verdict::inconclusive);
    EXPECT_NE(no_main.notes.at(0).find("main_tolerance_percent not checked"), std::string::npos);

    // A failure outranks it (verdicts are ordered: pass < inconclusive < fail).
    auto failing = one_point(1.2, 0.0);
    failing.points[0].sensitivity[1][0].reset();
    procedure::limits_spec both = l;
    both.main_tolerance_percent = 5;
    sequencer::apply_limits(failing, both, 1.0);
    EXPECT_EQ(failing.outcome, verdict::fail);
}

// --- decision rules (ILAC-G8:09/2019 §4.2, JCGM 106 §7) ------------------------------------------
//
// One run, S_xx = 1.02 with U = 0.01 (k = 2, so u = 0.005) against a nominal of 1, checked against
// tolerances it passes, straddles, fails and meets only inside the guard band. Each bound is a
// whole number of u from the value, so p_c is a difference of Φ at integers; the expected Φ values
// are from mpmath (30 digits), independent of std::erfc. Tolerance 1e-9: the limits are computed
// as nominal·(1 ± tol/100), a few ulps from the decimal, and Φ' ≤ 0.4.
namespace {

calibration_result measured(double sxx, double U_xx, double syx = 0, double U_yx = 0) {
    calibration_result r = one_point(sxx, syx);
    r.unit = "V per m/s^2";
    point_uncertainty u;
    u.main[0] = axis_uncertainty{U_xx / 2 / std::abs(sxx), 0, 2, U_xx / std::abs(sxx)};
    // S_yy = S_zz = 1 ± 0.001: inside every tolerance below with its interval (pass).
    u.main[1] = u.main[2] = axis_uncertainty{0.0005, 0, 2, 0.001};
    if (U_yx > 0) u.transverse[1][0] = entry_uncertainty{U_yx / 2, 0, 2, U_yx};
    r.points[0].uncertainty = u;
    return r;
}

procedure::limits_spec main_limit(double tol_percent, bool guarded = false, double r = 1) {
    procedure::limits_spec l;
    l.main_tolerance_percent = tol_percent;
    l.rule = guarded ? procedure::decision_rule::guarded : procedure::decision_rule::simple;
    l.guard_factor = guarded ? r : 0;
    return l;
}

/// The check of S_xx (the others, S_yy and S_zz, pass).
const conformity_check& only_check(const calibration_result& r) {
    EXPECT_EQ(r.conformity.size(), 3u);
    for (const auto& c : r.conformity)
        if (c.quantity != "S_xx") {
            EXPECT_EQ(c.outcome, verdict::pass) << c.quantity;
        }
    return r.conformity.at(0);
}

bool says(const calibration_result& r, const std::string& text) {
    return r.decision && r.decision->statement.find(text) != std::string::npos;
}

}  // namespace

TEST(decision_rules, simple_acceptance_passes_when_value_and_interval_are_inside) {
    auto r = measured(1.02, 0.01);
    sequencer::apply_limits(r, main_limit(5), 1.0);  // [0.95, 1.05]
    EXPECT_EQ(r.outcome, verdict::pass);
    const conformity_check& c = only_check(r);
    EXPECT_EQ(c.quantity, "S_xx");
    EXPECT_EQ(c.unit, "V per m/s^2");
    EXPECT_NEAR(c.value, 1.02, 1e-15);
    EXPECT_NEAR(c.expanded, 0.01, 1e-15);
    EXPECT_EQ(c.coverage_factor, 2);
    EXPECT_NEAR(*c.lower, 0.95, 1e-15);
    EXPECT_NEAR(*c.upper, 1.05, 1e-15);
    EXPECT_EQ(*c.accept_lower, *c.lower);  // simple acceptance: w = 0
    EXPECT_EQ(*c.accept_upper, *c.upper);
    // Φ(6) − Φ(−14)
    EXPECT_NEAR(c.probability_of_conformity, 0.999999999013412354962301859299, 1e-9);
    EXPECT_EQ(c.outcome, verdict::pass);
    ASSERT_TRUE(r.decision);
    EXPECT_EQ(r.decision->rule, "simple-acceptance");
    EXPECT_EQ(r.decision->guard_factor, 0);
    EXPECT_TRUE(says(r, "simple acceptance (ILAC-G8:09/2019 §4.2.1, w = 0"));
    EXPECT_TRUE(says(r, "§4.2.3 with w = U"));
    EXPECT_TRUE(says(r, "JCGM 106:2012 §7"));
    EXPECT_TRUE(says(r, "Statement: pass: every checked quantity (3) lies inside its tolerance "
                        "limits together with its expanded-uncertainty interval"));
    EXPECT_TRUE(r.notes.empty());
}

TEST(decision_rules, simple_acceptance_straddling_an_upper_limit_is_a_conditional_pass) {
    auto r = measured(1.02, 0.01);
    sequencer::apply_limits(r, main_limit(2.5), 1.0);  // [0.975, 1.025]: 1.02 + 0.01 is beyond
    EXPECT_EQ(r.outcome, verdict::conditional_pass);
    const conformity_check& c = only_check(r);
    // Φ(1) − Φ(−9)
    EXPECT_NEAR(c.probability_of_conformity, 0.841344746068542948472373705037, 1e-9);
    EXPECT_TRUE(says(r, "Statement: conditional pass: every checked value lies inside its "
                        "tolerance limits, but for 1 of 3 quantities the expanded-uncertainty "
                        "interval extends beyond a limit"));
    EXPECT_TRUE(says(r, "the lowest probability of conformity is p_c = 0.8413 (S_xx at 1 Hz)"));
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_EQ(r.notes[0].rfind("conditional-pass: 1 Hz: S_xx = 1.02 ± 0.01 (k = 2.00)", 0), 0u)
        << r.notes[0];
}

TEST(decision_rules, simple_acceptance_outside_with_the_interval_reaching_in_is_a_conditional_fail) {
    auto r = measured(1.02, 0.01);
    sequencer::apply_limits(r, main_limit(1.5), 1.0);  // [0.985, 1.015]: 1.02 − 0.01 is inside
    EXPECT_EQ(r.outcome, verdict::conditional_fail);
    // Φ(−1) − Φ(−7)
    EXPECT_NEAR(only_check(r).probability_of_conformity, 0.158655253930177238870881619364, 1e-9);
    EXPECT_TRUE(says(r, "Statement: conditional fail: 1 of 3 values lie outside their tolerance "
                        "limits, within their expanded uncertainty of them"));
}

TEST(decision_rules, simple_acceptance_wholly_outside_fails) {
    auto r = measured(1.02, 0.01);
    sequencer::apply_limits(r, main_limit(0.5), 1.0);  // [0.995, 1.005]
    EXPECT_EQ(r.outcome, verdict::fail);
    // Φ(−3) − Φ(−5)
    EXPECT_NEAR(only_check(r).probability_of_conformity, 0.00134961138005821533274014101526, 1e-9);
    EXPECT_TRUE(says(r, "Statement: fail: 1 of 3 quantities lie outside their tolerance limits "
                        "together with their expanded-uncertainty interval"));
}

TEST(decision_rules, guarded_acceptance_fails_a_value_inside_the_guard_band) {
    // Tolerance [0.975, 1.025] again: simple acceptance gave a conditional pass; with the guard
    // band w = 1·U the acceptance limits are [0.985, 1.015] and 1.02 lies beyond them.
    auto r = measured(1.02, 0.01);
    sequencer::apply_limits(r, main_limit(2.5, true), 1.0);
    EXPECT_EQ(r.outcome, verdict::fail);
    const conformity_check& c = only_check(r);
    EXPECT_NEAR(*c.accept_lower, 0.985, 1e-12);
    EXPECT_NEAR(*c.accept_upper, 1.015, 1e-12);
    EXPECT_NEAR(c.probability_of_conformity, 0.841344746068542948472373705037, 1e-9);  // the same p_c
    ASSERT_TRUE(r.decision);
    EXPECT_EQ(r.decision->rule, "guarded-acceptance");
    EXPECT_EQ(r.decision->guard_factor, 1);
    EXPECT_TRUE(says(r, "guarded acceptance, a binary statement with a guard band "
                        "(ILAC-G8:09/2019 §4.2.2): w = r·U with r = 1"));
    EXPECT_TRUE(says(r, "Statement: fail: 1 of 3 values lie outside their acceptance limits"));

    // A smaller guard band (r = 0.4, w = 0.004: acceptance up to 1.021) accepts it.
    auto narrow = measured(1.02, 0.01);
    sequencer::apply_limits(narrow, main_limit(2.5, true, 0.4), 1.0);
    EXPECT_EQ(narrow.outcome, verdict::pass);
    EXPECT_NEAR(*only_check(narrow).accept_upper, 1.021, 1e-12);
    EXPECT_TRUE(says(narrow, "r = 0.4"));
    EXPECT_TRUE(says(narrow, "Statement: pass: every checked value (3) lies inside its acceptance limits"));

    // And the tolerance it passes under simple acceptance passes guarded too.
    auto wide = measured(1.02, 0.01);
    sequencer::apply_limits(wide, main_limit(5, true), 1.0);
    EXPECT_EQ(wide.outcome, verdict::pass);
}

TEST(decision_rules, a_transverse_ratio_is_one_sided) {
    // |S_yx / S_xx| = 0.025 with U = 0.01 (k = 2) against at most 3 %: 0.035 is beyond, so a
    // conditional pass with p_c = Φ((0.03 − 0.025)/0.005) = Φ(1); no lower limit.
    auto r = measured(1.0, 0.001, 0.025, 0.01);
    procedure::limits_spec l;
    l.transverse_max_percent = 3;
    sequencer::apply_limits(r, l, 1.0);
    const conformity_check* yx = nullptr;
    for (const auto& c : r.conformity)
        if (c.quantity == "S_yx/S_xx") yx = &c;
    ASSERT_NE(yx, nullptr);
    EXPECT_EQ(r.conformity.size(), 6u);  // every off-diagonal ratio
    EXPECT_FALSE(yx->lower);
    EXPECT_NEAR(*yx->upper, 0.03, 1e-15);
    EXPECT_EQ(yx->unit, "1");
    EXPECT_NEAR(yx->value, 0.025, 1e-15);
    EXPECT_NEAR(yx->expanded, 0.01, 1e-15);
    EXPECT_NEAR(yx->probability_of_conformity, 0.841344746068542948585232545632, 1e-9);
    EXPECT_EQ(yx->outcome, verdict::conditional_pass);
    EXPECT_EQ(r.outcome, verdict::conditional_pass);
    // The other ratios (0) have no uncertainty: decided on the value alone, p_c unknown.
    for (const auto& c : r.conformity)
        if (&c != yx) {
            EXPECT_TRUE(std::isnan(c.expanded));
            EXPECT_TRUE(std::isnan(c.probability_of_conformity));
            EXPECT_EQ(c.outcome, verdict::pass);
        }
    EXPECT_TRUE(says(r, "For 5 of 6 quantities the expanded uncertainty is not known: they are "
                        "decided on the measured value alone"));
}

TEST(decision_rules, without_uncertainty_the_verdict_is_on_the_value_alone) {
    auto r = one_point(1.02, 0);
    sequencer::apply_limits(r, main_limit(2.5, true), 1.0);
    EXPECT_EQ(r.outcome, verdict::pass);  // no U: no guard band can be applied
    const conformity_check& c = only_check(r);
    EXPECT_TRUE(std::isnan(c.probability_of_conformity));
    EXPECT_EQ(*c.accept_upper, *c.upper);
    EXPECT_TRUE(says(r, "For 3 of 3 quantities the expanded uncertainty is not known"));
}

TEST(decision_rules, normal_cdf_matches_tabulated_values) {
    EXPECT_NEAR(sequencer::normal_cdf(0), 0.5, 1e-15);
    EXPECT_NEAR(sequencer::normal_cdf(1), 0.841344746068542948585232545632, 1e-15);
    EXPECT_NEAR(sequencer::normal_cdf(-3), 0.0013498980316300945266518147676, 1e-15);
    EXPECT_NEAR(sequencer::normal_cdf(1.959963984540054), 0.975, 1e-15);
}

TEST(limits, offsets_are_checked_against_offset_max_with_the_fits_uncertainty) {
    procedure::limits_spec l;
    l.offset_max = 0.2;
    l.rule = procedure::decision_rule::guarded;
    l.guard_factor = 1;
    auto r = one_point(1.0, 0.0);
    r.unit = "V per m/s^2";
    auto& p = r.points[0];
    static_response s;
    s.offset = vec3{0.1, -0.15, 0.19};
    s.parameters = {"q_x", "q_y", "q_z"};
    // u(q_x) = 0.01, u(q_y) = 0.02, u(q_z) = 0.001: U = 0.02, 0.04, 0.002 (k = 2).
    s.covariance = {1e-4, 0, 0, 0, 4e-4, 0, 0, 0, 1e-6};
    p.static_fit = s;
    sequencer::apply_limits(r, l, 1.0);
    ASSERT_EQ(r.conformity.size(), 3u);
    EXPECT_EQ(r.conformity[0].quantity, "q_x");
    EXPECT_EQ(r.conformity[0].unit, "V");
    EXPECT_DOUBLE_EQ(r.conformity[0].expanded, 0.02);
    EXPECT_EQ(r.conformity[0].outcome, verdict::pass);  // 0.1 inside [-0.18, 0.18]
    // |−0.15| with U 0.04: acceptance [−0.16, 0.16] → pass; 0.19 with U 0.002: [−0.198, 0.198] → pass.
    EXPECT_EQ(r.conformity[1].outcome, verdict::pass);
    EXPECT_EQ(r.conformity[2].outcome, verdict::pass);
    EXPECT_EQ(r.outcome, verdict::pass);
    p.static_fit->offset = vec3{0.1, -0.17, 0.0};  // −0.17 beyond −0.16
    sequencer::apply_limits(r, l, 1.0);
    EXPECT_EQ(r.conformity[1].outcome, verdict::fail);
    EXPECT_EQ(r.outcome, verdict::fail);
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_NE(r.notes[0].find("q_y = -0.17"), std::string::npos) << r.notes[0];
    EXPECT_NE(r.notes[0].find("offset limit ±0.2 V"), std::string::npos) << r.notes[0];
    // No offset determined (an AC-coupled DUT): inconclusive, not pass.
    p.static_fit.reset();
    sequencer::apply_limits(r, l, 1.0);
    EXPECT_EQ(r.outcome, verdict::inconclusive);
    EXPECT_TRUE(r.conformity.empty());
}
