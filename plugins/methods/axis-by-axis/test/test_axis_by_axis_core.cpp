// The axis-by-axis estimator core on amplitudes generated from a known truth.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "axis_by_axis_core.hpp"
#include "synthetic_records.hpp"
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

group make_group(const dut_truth& truth, const std::vector<mounting>& positions, double f,
                 int repeats = 1, std::mt19937_64* rng = nullptr) {
    group g;
    for (const mounting& m : positions)
        for (int r = 0; r < repeats; ++r) {
            g.amplitudes.push_back(synthetic_amplitudes(truth, m, f, {}, 10000, rng));
            g.mountings.push_back(m);
        }
    return g;
}

std::vector<mounting> three_axes() {
    return {axis_mounting("x", "z"), axis_mounting("y", "z"), axis_mounting("z", "x")};
}

axis_by_axis_estimate estimate(const group& g, const record_set_header& h, double f) {
    axis_by_axis_estimate e;
    estimate_axis_by_axis(g.amplitudes, g.mountings, h, f, e);
    return e;
}

std::string refusal(const group& g, const record_set_header& h) {
    try {
        estimate(g, h, 2.0);
    } catch (const analysis_error& e) {
        return e.what();
    }
    return "(not refused)";
}

// Noise-free: the nine entries (main and transverse) exactly, to 1e-9; gravity and offsets
// (DC levels) do not enter Method 1.
TEST(AxisByAxisCore, NoiseFreeMemsRecoversMainAndTransverse) {
    const dut_truth truth = mems_truth();
    const auto h = testing::header_for(truth, 1.0);
    const axis_by_axis_estimate e = estimate(make_group(truth, three_axes(), 1.0, 2), h, 1.0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            EXPECT_NEAR(e.sensitivity[i][j].real(), truth.sensitivity[i][j], 1e-9) << i << j;
            EXPECT_NEAR(e.sensitivity[i][j].imag(), 0.0, 1e-9) << i << j;
        }
    EXPECT_EQ(e.records, 6);
    EXPECT_EQ(e.dof, 3);  // 6 rows per output axis, 3 unknowns
    EXPECT_LT(e.residual_rms, 1e-12);
    const calibration_point p = to_calibration_point(e);
    EXPECT_NEAR(*p.sensitivity[0][2], -0.006, 1e-9);  // signed modulus of a negative entry
    EXPECT_NEAR(*p.phase_deg[0][2], 0.0, 1e-6);
    EXPECT_FALSE(p.offset);
    EXPECT_EQ(p.condition_number, 1);
    EXPECT_EQ(p.parameters.size(), 9u);  // dof > 0: the (zero) scatter scales the covariance
}

// A −j mounting measures column j too (its motion component −1 flips the sign back); all
// six half-axes together are a least-squares fit over ±j.
TEST(AxisByAxisCore, PlusAndMinusMountingsBothCount) {
    const dut_truth truth = mems_truth();
    const auto h = testing::header_for(truth, 1.0);
    const std::vector<mounting> six = {axis_mounting("x"), axis_mounting("-x"), axis_mounting("y"),
                                       axis_mounting("-y"), axis_mounting("z", "x"),
                                       axis_mounting("-z", "x")};
    const axis_by_axis_estimate e = estimate(make_group(truth, six, 2.0), h, 2.0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(e.sensitivity[i][j].real(), truth.sensitivity[i][j], 1e-9);
    EXPECT_EQ(e.dof, 3);
}

// AC-coupled piezo: S·jω/(jω+ω_h); |H| = f/√(f²+f_h²), arg H = atan(f_h/f) at 0.2 and 0.5 Hz.
TEST(AxisByAxisCore, PiezoHighPassMagnitudeAndPhaseRecovered) {
    const dut_truth truth = piezo_truth();
    const auto h = testing::header_for(truth, 10.0);
    for (const double f : {0.2, 0.5}) {
        const calibration_point p = to_calibration_point(estimate(make_group(truth, three_axes(), f), h, f));
        const double gain = f / std::hypot(f, 0.08);
        const double phase = std::atan2(0.08, f) * 180 / std::numbers::pi;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                EXPECT_NEAR(*p.sensitivity[i][j], truth.sensitivity[i][j] * gain, 1e-9) << f;
                EXPECT_NEAR(*p.phase_deg[i][j], phase, 1e-6) << f;
            }
    }
}

// σ = 0.02 m/s², N = 10000 (10 periods at 1 Hz, 1 kHz), 1 m/s², 2 repeats: each entry is the
// mean of two phasor quadratures of sd σ√(2/N) = 2.83e-4, so u(S_ij) = 2.0e-4. The 0.3 % main
// and 0.003 transverse limits are 15σ; the noise-derived check is 5σ = 1.0e-3.
TEST(AxisByAxisCore, NoisyMemsWithinNoiseDerivedTolerance) {
    dut_truth truth = mems_truth();
    truth.noise_rms = 0.02;
    const auto h = testing::header_for(truth, 1.0);
    std::mt19937_64 rng(1);
    const axis_by_axis_estimate e = estimate(make_group(truth, three_axes(), 1.0, 2, &rng), h, 1.0);
    const double u = 0.02 * std::sqrt(2.0 / 10000) / std::sqrt(2.0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const double err = e.sensitivity[i][j].real() - truth.sensitivity[i][j];
            if (i == j) EXPECT_LT(std::abs(err) / truth.sensitivity[i][i], 0.003);
            else EXPECT_LT(std::abs(err), 0.003);
            EXPECT_LT(std::abs(err), 5 * u) << i << j;
            EXPECT_LT(std::abs(e.sensitivity[i][j].imag()), 5 * u) << i << j;
        }
    ASSERT_TRUE(e.has_covariance);
}

TEST(AxisByAxisCore, RefusesAnAxisNeverExcited) {
    const dut_truth truth = mems_truth();
    const std::string msg = refusal(make_group(truth, {axis_mounting("x"), axis_mounting("y")}, 2.0, 2),
                                    testing::header_for(truth, 1.0));
    EXPECT_THAT(msg, HasSubstr("axis-by-axis at 2 Hz: no record excites DUT axis z"));
    EXPECT_THAT(msg, HasSubstr("(S_xz, S_yz, S_zz) cannot be determined"));
}

// A record without reference motion excites nothing: z is then not excited either.
TEST(AxisByAxisCore, RefusesWhenTheOnlyRecordOfAnAxisHasNoMotion) {
    const dut_truth truth = mems_truth();
    group g = make_group(truth, three_axes(), 2.0);
    g.amplitudes[2].reference_accel = 0;
    EXPECT_THAT(refusal(g, testing::header_for(truth, 1.0)), HasSubstr("no record excites DUT axis z"));
}

TEST(AxisByAxisCore, RefusesAnInclinedMounting) {
    const dut_truth truth = mems_truth();
    auto positions = three_axes();
    positions.push_back(clamp_mounting(35, 45));
    const std::string msg = refusal(make_group(truth, positions, 2.0), testing::header_for(truth, 1.0));
    EXPECT_THAT(msg, HasSubstr("record 3 was taken at a mounting whose motion"));
    EXPECT_THAT(msg, HasSubstr("is not along a DUT axis"));
}

}  // namespace
}  // namespace triaxcal::methods
