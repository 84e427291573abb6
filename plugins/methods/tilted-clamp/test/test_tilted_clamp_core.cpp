// The tilted-clamp estimator core on amplitudes generated from a known truth.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "synthetic_records.hpp"
#include "tilted_clamp_core.hpp"
#include "triaxcal/error.hpp"

namespace triaxcal::methods {
namespace {

using ::testing::HasSubstr;
using testing::mems_truth;
using testing::piezo_truth;
using testing::synthetic_amplitudes;

struct group {
    std::vector<record_amplitudes> amplitudes;
    std::vector<mounting> mountings;
};

group make_group(const dut_truth& truth, const mounting& m, double f, int repeats = 1,
                 std::mt19937_64* rng = nullptr) {
    group g;
    for (int r = 0; r < repeats; ++r) {
        g.amplitudes.push_back(synthetic_amplitudes(truth, m, f, {}, 10000, rng));
        g.mountings.push_back(m);
    }
    return g;
}

tilted_clamp_estimate estimate(const group& g, const record_set_header& h, double f) {
    tilted_clamp_estimate e;
    estimate_tilted_clamp(g.amplitudes, g.mountings, h, f, e);
    return e;
}

std::string refusal(const group& g, const record_set_header& h) {
    try {
        estimate(g, h, 1.0);
    } catch (const analysis_error& e) {
        return e.what();
    }
    return "(not refused)";
}

/// What Method 2 measures (Eq. 19 with the real projections): S_ii + Σ_{j≠i} S_ij·m_j/m_i.
complex geometry_predicted(const std::array<std::array<complex, 3>, 3>& s, const vec3& m, int i) {
    complex v = 0;
    for (int j = 0; j < 3; ++j) v += s[i][j] * m[j];
    return v / m[i];
}

const mounting clamp = clamp_mounting(35, 45);

// NOTES.md: the projections at θ = 35°, α = 45° are 0.5792, 0.5792, 0.5736 (not equal).
TEST(TiltedClampCore, UsesTheRealProjections) {
    EXPECT_NEAR(clamp.motion[0], -0.5792, 5e-5);
    EXPECT_NEAR(clamp.motion[1], -0.5792, 5e-5);
    EXPECT_NEAR(clamp.motion[2], 0.5736, 5e-5);
    const dut_truth truth = mems_truth();
    const tilted_clamp_estimate e = estimate(make_group(truth, clamp, 1.0), testing::header_for(truth, 1.0), 1.0);
    EXPECT_EQ(e.motion, clamp.motion);
}

// Noise-free: exactly the geometry-predicted value (to 1e-9), transverse bias included; the
// bias itself is of the size of the transverse terms (here up to 1.8e-2), so a test against the
// true S_ii alone would fail.
TEST(TiltedClampCore, NoiseFreeReproducesTheGeometryPredictedValue) {
    const dut_truth truth = mems_truth();
    const auto s = testing::complex_sensitivity(truth, 1.0);
    const tilted_clamp_estimate e = estimate(make_group(truth, clamp, 1.0, 3), testing::header_for(truth, 1.0), 1.0);
    double largest_bias = 0;
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(std::abs(e.main[i] - geometry_predicted(s, clamp.motion, i)), 0.0, 1e-9) << i;
        largest_bias = std::max(largest_bias, std::abs(e.main[i].real() - truth.sensitivity[i][i]));
    }
    EXPECT_GT(largest_bias, 1e-2);
    EXPECT_EQ(e.records, 3);
    EXPECT_EQ(e.dof, 2);
    const calibration_point p = to_calibration_point(e);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            EXPECT_EQ(p.sensitivity[i][j].has_value(), i == j) << i << j;
            EXPECT_EQ(p.phase_deg[i][j].has_value(), i == j) << i << j;
        }
    EXPECT_NEAR(*p.phase_deg[1][1], 0.0, 1e-6);
    EXPECT_FALSE(p.offset);
    EXPECT_EQ(p.parameters, (std::vector<std::string>{"S_xx", "S_yy", "S_zz"}));
}

// With no transverse sensitivity there is no bias: the true S_ii to 1e-9.
TEST(TiltedClampCore, DiagonalTruthHasNoBias) {
    dut_truth truth = mems_truth();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (i != j) truth.sensitivity[i][j] = 0;
    const tilted_clamp_estimate e = estimate(make_group(truth, clamp, 1.0), testing::header_for(truth, 1.0), 1.0);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(e.main[i].real(), truth.sensitivity[i][i], 1e-9);
}

// AC-coupled piezo: the measured main sensitivities carry H = jω/(jω+ω_h) (S(ω) = S·H, so the
// geometry-predicted value is that of S times H): |H| and arg H at 0.2 and 0.5 Hz.
TEST(TiltedClampCore, PiezoHighPassMagnitudeAndPhaseRecovered) {
    const dut_truth truth = piezo_truth();
    const auto h = testing::header_for(truth, 10.0);
    std::array<std::array<complex, 3>, 3> s0{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) s0[i][j] = truth.sensitivity[i][j];
    for (const double f : {0.2, 0.5}) {
        const calibration_point p = to_calibration_point(estimate(make_group(truth, clamp, f), h, f));
        const double gain = f / std::hypot(f, 0.08);
        const double phase = std::atan2(0.08, f) * 180 / std::numbers::pi;
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(*p.sensitivity[i][i], geometry_predicted(s0, clamp.motion, i).real() * gain, 1e-9);
            EXPECT_NEAR(*p.phase_deg[i][i], phase, 1e-6);
        }
    }
}

// σ = 0.02 m/s², N = 10000, 1 m/s², 3 repeats: u(S_ii) = σ√(2/N)/(|m_i|·√3) = 2.8e-4 (≈ 0.03 %),
// so the 0.3 % limit is 10σ and the noise-derived check is 5σ around the geometry-predicted
// value.
TEST(TiltedClampCore, NoisyMemsWithinNoiseDerivedTolerance) {
    dut_truth truth = mems_truth();
    truth.noise_rms = 0.02;
    const auto s = testing::complex_sensitivity(truth, 1.0);
    std::mt19937_64 rng(3);
    const tilted_clamp_estimate e = estimate(make_group(truth, clamp, 1.0, 3, &rng), testing::header_for(truth, 1.0), 1.0);
    for (int i = 0; i < 3; ++i) {
        const double predicted = geometry_predicted(s, clamp.motion, i).real();
        const double u = 0.02 * std::sqrt(2.0 / 10000) / (std::abs(clamp.motion[i]) * std::sqrt(3.0));
        EXPECT_LT(std::abs(e.main[i].real() - predicted) / predicted, 0.003) << i;
        EXPECT_LT(std::abs(e.main[i].real() - predicted), 5 * u) << i;
        EXPECT_LT(std::abs(e.main[i].imag()), 5 * u) << i;
    }
    ASSERT_TRUE(e.has_covariance);
}

TEST(TiltedClampCore, RefusesMoreThanOneMounting) {
    const dut_truth truth = mems_truth();
    group g = make_group(truth, clamp, 1.0);
    const group other = make_group(truth, clamp_mounting(35, 135), 1.0);
    g.amplitudes.push_back(other.amplitudes[0]);
    g.mountings.push_back(other.mountings[0]);
    const std::string msg = refusal(g, testing::header_for(truth, 1.0));
    EXPECT_THAT(msg, HasSubstr("tilted-clamp at 1 Hz: the records come from more than one mounting"));
    EXPECT_THAT(msg, HasSubstr("alpha=135"));
}

// θ = 0, α = 0: motion (0, −1, 0) excites y only.
TEST(TiltedClampCore, RefusesAnAxisNotExcited) {
    const dut_truth truth = mems_truth();
    const std::string msg = refusal(make_group(truth, clamp_mounting(0, 0), 1.0), testing::header_for(truth, 1.0));
    EXPECT_THAT(msg, HasSubstr("has no x component, so DUT axis x is not excited"));
    EXPECT_THAT(msg, HasSubstr("S_xx cannot be determined"));
}

}  // namespace
}  // namespace triaxcal::methods
