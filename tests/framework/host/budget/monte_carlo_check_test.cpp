// The Monte Carlo check of a point (budget/monte_carlo_check.cpp) against the GUM evaluation of
// the same point: exact geometry first, then the same model on synthetic points whose noise
// figures are stated, so every tolerance follows from the number of trials.
#include "budget/monte_carlo_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "budget/derivatives.hpp"
#include "estimators.hpp"
#include "triaxcal/method_support.hpp"

namespace triaxcal::budget {
namespace {

using test::axis_by_axis_estimator;
using test::matrix_lsq_estimator;
using test::tilted_clamp_estimator;
constexpr double deg = std::numbers::pi / 180.0;

// The trial's in-place perturbation is the geometry the GUM side differentiates
// (clamp_mounting, then rotated()): equal to rounding, 1e-15 on unit vectors.
TEST(monte_carlo_check, perturbed_mounting_is_clamp_mounting_then_rotated) {
    const mounting nominal = clamp_mounting(35, 135);
    const std::array<double, 5> d{0.01, -0.02, 0.003, -0.004, 0.005};
    const mounting expect =
        rotated(clamp_mounting(35 - 0.02 / deg, 135 + 0.01 / deg), {0.003, -0.004, 0.005});
    mounting got = nominal;
    perturb_mounting(nominal, d, got);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(got.motion[k], expect.motion[k], 1e-15);
        EXPECT_NEAR(got.up[k], expect.up[k], 1e-15);
    }
    const mounting axis = axis_mounting("y", "z");
    perturb_mounting(axis, d, got);  // α and θ do not apply to an axis fixture
    const mounting r = rotated(axis, {0.003, -0.004, 0.005});
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got.motion[k], r.motion[k], 1e-15);
}

/// A DUT's complex sensitivity with offsets: a MEMS-like S (transverse terms up to 1.4 %), or
/// a piezo whose response leads by `phase_deg` (AC-coupled, below its high-pass corner).
point_estimate truth(double phase_deg, bool offsets) {
    const double s[3][3] = {{1.012, 0.011, -0.006}, {-0.008, 0.987, 0.014}, {0.005, -0.012, 1.021}};
    const std::complex<double> rot = std::polar(1.0, phase_deg * deg);
    point_estimate e;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const std::complex<double> c = s[i][j] * rot;
            e.sensitivity[i][j] = c.real();
            e.quadrature[i][j] = c.imag();
            e.determined[i][j] = true;
        }
    if (offsets) e.offset = {0.12, -0.08, 0.25};
    e.has_offset = offsets;
    return e;
}

/// Noise-free records at the budget's mountings from `truth`, stating a white noise of `rms`
/// over `samples` samples per channel (the GUM's noise row and the Monte Carlo's drawn noise
/// both start from these figures).
point_data synthetic_point(const method_budget& b, const point_estimate& t, bool dc, double rms) {
    point_data d = nominal_point(b, 2.0);
    d.header.dc_response = dc;
    for (record_amplitudes& a : d.amplitudes) {
        a.dut_residual_rms = {rms, rms, rms};
        a.dut_samples = 5000;
    }
    synthesize(d, t, d.mountings, d.amplitudes);
    return d;
}

method_budget misalignment_budget(std::vector<mounting> ms) {
    method_budget b;
    b.misalignment = angle_tolerance{0.05};
    b.misalignment->between_mountings = angle_correlation::independent;
    relative_contribution transverse;
    transverse.source = "bench transverse motion";
    transverse.range = {0.001, 0.001, 0.001};
    transverse.shape = uncertainty::distribution::rectangular;
    transverse.divisor = std::sqrt(3.0);
    b.contributions.push_back(transverse);
    b.mountings = std::move(ms);
    return b;
}

std::vector<mounting> four_clamp_positions() {
    return {clamp_mounting(35, 45), clamp_mounting(35, 135), clamp_mounting(35, 225),
            clamp_mounting(35, 315)};
}

std::vector<mounting> three_axes() {
    return {axis_mounting("x", "z"), axis_mounting("y", "z"), axis_mounting("z", "x")};
}

struct checked {
    point_uncertainty u;
    point_estimate e0;
};

/// GUM evaluation, then the Monte Carlo check with a fixed number of trials (so the tolerances
/// below can be stated) on both cores.
checked check(const point_data& d, const estimator_function& f, const method_budget& b,
              const calibration_point& point, std::size_t trials) {
    checked c;
    f(d, d.amplitudes, d.mountings, c.e0);
    c.u = evaluate_point(d, f, &b, point, {});
    monte_carlo_settings s;
    s.trials = trials;
    s.seed = 7;
    check_by_monte_carlo(d, f, &b, point, {}, s, c.u);
    return c;
}

calibration_point matrix_lsq_point(const point_data& d) {
    methods::matrix_lsq_estimate e;
    methods::estimate_matrix_lsq(d.amplitudes, d.mountings, d.header, d.frequency_hz, {}, e);
    return methods::to_calibration_point(e);
}

// The MC standard uncertainty of M trials scatters by u/√(2M) (normal-like output): 0.22 % of u
// at M = 10⁵. 1.5 % is 7 of those, and still far below what counting the misalignment twice
// gave (the issue: 0.098 % against 0.081 %, +21 %).
constexpr std::size_t trials = 100000;
constexpr double u_tolerance = 0.015;

/// P(|R + N| ≤ h) for R rectangular with standard deviation `ur` and N normal with `un`:
/// the mean over r ∈ [−a, a] (a = √3·ur) of Φ((h − r)/un) − Φ((−h − r)/un), by Simpson's rule.
double rectangular_plus_normal_coverage(double ur, double un, double h) {
    const int n = 2000;
    const double a = std::sqrt(3.0) * ur, step = 2 * a / n;
    auto phi = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
    double sum = 0;
    for (int k = 0; k <= n; ++k) {
        const double r = -a + k * step;
        sum += (k == 0 || k == n ? 1 : k % 2 ? 4 : 2) * (phi((h - r) / un) - phi((-h - r) / un));
    }
    return sum * step / 3 / (2 * a);
}

/// The half-width of the 95.45 % interval of that sum, by bisection.
double rectangular_plus_normal_half_width(double ur, double un) {
    double lo = 0, hi = 10 * (ur + un);
    for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (rectangular_plus_normal_coverage(ur, un, mid) < 0.9545 ? lo : hi) = mid;
    }
    return lo;
}

// matrix-lsq on a MEMS (the first case): the misalignment is drawn once, at the
// positions, through the estimator; it is not also a relative effect on the output. Monte Carlo
// and GUM then agree on u. The bench's transverse motion is a rectangular row holding about half
// the variance, so the output is not normal and its 95.45 % interval is ±1.95·u: Welch–
// Satterthwaite's ±2·u is 2.5 % of U too long, far beyond the δ of two significant digits
// (0.3 % of U). The GUM's k comes from the distribution of the linear model (every row with its
// PDF), and it is that half-width — the exact one of rectangular + normal, and Monte Carlo's.
TEST(monte_carlo_check, matrix_lsq_mems_draws_the_misalignment_once) {
    const method_budget b = misalignment_budget(four_clamp_positions());
    const point_data d = synthetic_point(b, truth(0, true), true, 0.02);
    const checked c = check(d, matrix_lsq_estimator(), b, matrix_lsq_point(d), trials);
    for (std::size_t i = 0; i < 3; ++i) {
        ASSERT_TRUE(c.u.monte_carlo[i]);
        const auto& mc = *c.u.monte_carlo[i];
        const double ug = c.u.main[i]->relative_standard;
        EXPECT_NEAR(mc.relative_standard / ug, 1.0, u_tolerance) << i;
        // The misalignment row is large enough that drawing it twice would show: √(1 + m²/u²)
        // with m > 0.4·u is more than 8 % high.
        double m = 0;
        for (const budget_row& r : c.u.budget)
            if (r.source == "mounting misalignment") m = r.axes[i]->relative_standard;
        EXPECT_GT(m, 0.4 * ug) << i;
        const double ur = 0.001 / std::sqrt(3.0);  // the bench transverse row
        const double exact = rectangular_plus_normal_half_width(ur, std::sqrt(ug * ug - ur * ur));
        const double s = signed_modulus(c.e0, static_cast<int>(i), static_cast<int>(i));
        const double half = 0.5 * (mc.high - mc.low) / std::abs(s);
        // An endpoint of M = 10⁵ trials scatters by √(p(1−p)/M)/f ≈ 0.9 % of u (f the density
        // there, ≈ 0.054/u); the half-width by 0.65 % of u, 0.33 % of itself. 1.2 % is 3.6 of
        // those.
        EXPECT_NEAR(half / exact, 1.0, 0.012) << i;
        EXPECT_NEAR(c.u.main[i]->expanded_relative / exact, 1.0, 0.003) << i;
        EXPECT_NEAR(half / c.u.main[i]->expanded_relative, 1.0, 0.012) << i;
        EXPECT_GT(2 * ug, 1.015 * half) << i;   // what t_p(ν_eff = ∞) would have claimed
        EXPECT_LT(c.u.main[i]->coverage_factor, 1.97) << i;
    }
}

// An AC-coupled piezo with a 12° phase lead (the second case): the results report the
// signed modulus |S|, so the Monte Carlo values are moduli and their interval contains the
// reported value; before, it was centred on |S|·cos φ, 2.2 % low. (Whether it validates is the
// rectangular row's business, as for the MEMS above.)
TEST(monte_carlo_check, piezo_interval_is_of_the_reported_modulus) {
    struct method_case {
        const char* name;
        estimator_function f;
        std::vector<mounting> ms;
    };
    const method_case cases[] = {{"axis-by-axis", axis_by_axis_estimator(), three_axes()},
                                 {"matrix-lsq", matrix_lsq_estimator(), four_clamp_positions()}};
    for (const method_case& m : cases) {
        const method_budget b = misalignment_budget(m.ms);
        const point_estimate t = truth(12, false);
        const point_data d = synthetic_point(b, t, false, 0.005);
        const calibration_point point =
            std::string(m.name) == "matrix-lsq" ? matrix_lsq_point(d) : calibration_point{};
        const checked c = check(d, m.f, b, point, trials);
        for (int i = 0; i < 3; ++i) {
            const double modulus =
                std::abs(std::complex<double>(t.sensitivity[i][i], t.quadrature[i][i]));
            // Noise-free records of the truth: the estimator returns it exactly.
            EXPECT_NEAR(signed_modulus(c.e0, i, i), modulus, 1e-12) << m.name;
            const auto& mc = *c.u.monte_carlo[static_cast<std::size_t>(i)];
            EXPECT_LT(mc.low, modulus) << m.name << " axis " << i;
            EXPECT_GT(mc.high, modulus) << m.name << " axis " << i;
            EXPECT_NEAR(0.5 * (mc.low + mc.high) / modulus, 1.0, 2e-4) << m.name;
            EXPECT_NEAR(
                mc.relative_standard / c.u.main[static_cast<std::size_t>(i)]->relative_standard,
                1.0, u_tolerance)
                << m.name << " axis " << i;
        }
    }
}

// The phase of the piezo's S_ii (12° lead) from the same trials: its Monte Carlo values are the
// reported phase (the interval contains it, centred on it), and their spread is the GUM's u(φ).
// With a declared ±2 µs inter-channel delay at 2 Hz (rectangular, ±0.00144°) beside the noise,
// the phase is not normal: the GUM k comes from the linear model's own distribution, and the
// Monte Carlo half-width agrees with it (endpoint scatter as for the magnitude above).
TEST(monte_carlo_check, phase_is_checked_from_the_same_trials) {
    struct method_case {
        const char* name;
        estimator_function f;
        std::vector<mounting> ms;
    };
    const method_case cases[] = {{"axis-by-axis", axis_by_axis_estimator(), three_axes()},
                                 {"matrix-lsq", matrix_lsq_estimator(), four_clamp_positions()},
                                 {"tilted-clamp", tilted_clamp_estimator(), {clamp_mounting(35, 45)}}};
    for (const method_case& m : cases) {
        method_budget b = misalignment_budget(m.ms);
        phase_contribution delay;
        delay.source = "DAQ inter-channel delay";
        delay.delay_s = 2e-6;
        delay.shape = uncertainty::distribution::rectangular;
        delay.divisor = std::sqrt(3.0);
        b.phase.push_back(delay);
        const point_data d = synthetic_point(b, truth(12, false), false, 0.005);
        const calibration_point point =
            std::string(m.name) == "matrix-lsq" ? matrix_lsq_point(d) : calibration_point{};
        const checked c = check(d, m.f, b, point, trials);
        for (std::size_t i = 0; i < 3; ++i) {
            ASSERT_TRUE(c.u.phase[i]) << m.name;
            ASSERT_TRUE(c.u.monte_carlo_phase[i]) << m.name;
            const auto& mc = *c.u.monte_carlo_phase[i];
            const auto& g = *c.u.phase[i];
            EXPECT_NEAR(main_phases(c.e0)[i], 12.0, 1e-9) << m.name;
            EXPECT_LT(mc.low, 12.0) << m.name;
            EXPECT_GT(mc.high, 12.0) << m.name;
            EXPECT_NEAR(mc.relative_standard / g.standard_deg, 1.0, u_tolerance) << m.name << i;
            EXPECT_NEAR(0.5 * (mc.high - mc.low) / g.expanded_deg, 1.0, 0.012) << m.name << i;
            EXPECT_NEAR(0.5 * (mc.high + mc.low), 12.0, 0.05 * g.standard_deg) << m.name << i;
            EXPECT_LT(g.coverage_factor, 2.0) << m.name << i;   // a rectangular share
            EXPECT_FALSE(mc.within_precision) << m.name;       // fixed trials: never claimed
        }
    }
}

// Adaptive trials (the CLI's --monte-carlo): where a check misses by less than 2δ it says so in
// within_precision (not validated, not shown wrong), for the magnitude and the phase alike;
// where it passes the flag is false.
TEST(monte_carlo_check, within_precision_is_set_only_between_delta_and_two_delta) {
    const method_budget b = misalignment_budget(four_clamp_positions());
    const point_data d = synthetic_point(b, truth(12, false), false, 0.005);
    point_estimate e0;
    matrix_lsq_estimator()(d, d.amplitudes, d.mountings, e0);
    point_uncertainty u = evaluate_point(d, matrix_lsq_estimator(), &b, matrix_lsq_point(d), {});
    monte_carlo_settings s;
    s.seed = 3;
    check_by_monte_carlo(d, matrix_lsq_estimator(), &b, matrix_lsq_point(d), {}, s, u);
    int checks = 0;
    for (std::size_t i = 0; i < 3; ++i)
        for (const auto& c : {u.monte_carlo[i], u.monte_carlo_phase[i]}) {
            ASSERT_TRUE(c);
            ++checks;
            const double dmax = std::max(c->d_low, c->d_high);
            EXPECT_EQ(c->within_precision, !c->passed && dmax <= 2 * c->delta) << i;
            if (c->passed) {
                EXPECT_FALSE(c->within_precision);
            }
        }
    EXPECT_EQ(checks, 6);
}

// tilted-clamp: one position, main sensitivities only; the same model on both sides.
TEST(monte_carlo_check, tilted_clamp_validates) {
    const method_budget b = misalignment_budget({clamp_mounting(35, 45)});
    const point_data d = synthetic_point(b, truth(0, true), true, 0.02);
    const checked c = check(d, tilted_clamp_estimator(), b, calibration_point{}, trials);
    for (std::size_t i = 0; i < 3; ++i) {
        const auto& mc = *c.u.monte_carlo[i];
        EXPECT_NEAR(mc.relative_standard / c.u.main[i]->relative_standard, 1.0, u_tolerance) << i;
        EXPECT_TRUE(mc.passed) << i;
    }
}

/// P(|a·T₁ + σ·Z| ≤ h) for a standard Cauchy T₁ (Student-t, 1 dof) and a standard normal Z:
/// ∫ φ(z)·[F(( h − σz)/a) − F((−h − σz)/a)] dz with F(x) = ½ + atan(x)/π, by Simpson's rule
/// over ±12σ (the normal's tails beyond are below 1e-30).
double cauchy_plus_normal_coverage(double a, double sigma, double h) {
    const int n = 4000;
    const double lo = -12, step = 24.0 / n;
    double sum = 0;
    for (int k = 0; k <= n; ++k) {
        const double z = lo + k * step;
        const double phi = std::exp(-0.5 * z * z) / std::sqrt(2 * std::numbers::pi);
        const double inner =
            (std::atan((h - sigma * z) / a) - std::atan((-h - sigma * z) / a)) / std::numbers::pi;
        sum += (k == 0 || k == n ? 1 : k % 2 ? 4 : 2) * phi * inner;
    }
    return sum * step / 3;
}

// Where Welch–Satterthwaite truly fails: a Type A row from two repeats (ν = 1) beside a normal row
// of the same size. The model is linear (each repeat's estimate scales S), so this is not the
// linearisation. ν_eff = u_c⁴/(u_A⁴/1) = 4 would give k = 2.87 and U = 0.41 %, but the Type A
// input of JCGM 101 §6.4.9 with one degree of freedom is a Cauchy distribution (no variance at
// all), and the 95.45 % interval of Cauchy(0.1 %) + N(0.1 %) is ±1.4 %. The GUM's k now comes
// from that distribution (k ≈ 10), Monte Carlo finds the same interval — the exact quantile of
// the model, computed here by integration — and the point says why it is so wide.
TEST(monte_carlo_check, two_repeats_type_a_is_where_welch_satterthwaite_fails) {
    method_budget b;
    b.mountings = three_axes();
    relative_contribution declared;
    declared.source = "conditioner stability";
    declared.range = {0.001, 0.001, 0.001};
    declared.shape = uncertainty::distribution::normal;
    declared.divisor = 1;
    b.contributions.push_back(declared);
    // Two repeats whose estimates are S·(1 ± 0.001): s/√2 = 0.1 % of S exactly.
    const point_estimate t = truth(0, false);
    point_data d = nominal_point(b, 2.0);
    d.header.dc_response = false;
    point_data twice = d;
    for (int r = 0; r < 2; ++r) {
        point_estimate e = t;
        for (auto& row : e.sensitivity)
            for (double& v : row) v *= r == 0 ? 1.001 : 0.999;
        std::vector<record_amplitudes> a;
        synthesize(d, e, d.mountings, a);
        for (std::size_t k = 0; k < a.size(); ++k) {
            if (r == 0)
                twice.amplitudes[k] = a[k];
            else {
                twice.amplitudes.push_back(a[k]);
                twice.mountings.push_back(d.mountings[k]);
                twice.repeats.push_back(1);
            }
        }
    }
    const checked c = check(twice, axis_by_axis_estimator(), b, calibration_point{}, 400000);
    for (std::size_t i = 0; i < 3; ++i) {
        const axis_uncertainty& g = *c.u.main[i];
        EXPECT_NEAR(g.relative_standard, 0.001 * std::sqrt(2.0), 1e-12);
        EXPECT_NEAR(g.effective_dof, 4.0, 1e-9);
        EXPECT_GT(g.coverage_factor, 3 * 2.8693);   // not t_p(ν_eff = 4)
        // The exact half-width h of the model's 95.45 % interval, by bisection on the integral.
        double lo = 0.001, hi = 0.1;
        for (int k = 0; k < 60; ++k) {
            const double mid = 0.5 * (lo + hi);
            (cauchy_plus_normal_coverage(0.001, 0.001, mid) < 0.9545 ? lo : hi) = mid;
        }
        const double s = signed_modulus(c.e0, static_cast<int>(i), static_cast<int>(i));
        const auto& mc = *c.u.monte_carlo[i];
        // An endpoint at a Cauchy tail scatters by √(p(1−p)/M)/f ≈ 0.29·a at M = 4·10⁵, the
        // half-width by 0.2·a: 1.5 % of h ≈ 14·a. 8 % is five of those.
        EXPECT_NEAR(0.5 * (mc.high - mc.low) / std::abs(s) / lo, 1.0, 0.08) << i;
        EXPECT_NEAR(g.expanded_relative / lo, 1.0, 1e-4) << i;   // the GUM's k, of the same sum
    }
}

}  // namespace
}  // namespace triaxcal::budget
