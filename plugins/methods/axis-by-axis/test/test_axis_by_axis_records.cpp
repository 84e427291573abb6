// The axis-by-axis plugin, loaded as the host loads it, on synthetic records (samples) from a
// known truth.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "method_under_test.hpp"
#include "synthetic_records.hpp"

namespace triaxcal::methods {
namespace {

using ::testing::HasSubstr;
using testing::mems_truth;
using testing::piezo_truth;
using testing::synthetic_record_set;

testing::method_under_test& plugin() {
    static testing::method_under_test m(TRIAXCAL_PLUGIN_UNDER_TEST_DIR, "axis-by-axis");
    return m;
}

/// The axis fixtures of procedures/method1-axis.yaml.
std::vector<mounting> three_axes() {
    return {axis_mounting("x", "z"), axis_mounting("y", "z"), axis_mounting("z", "x")};
}

TEST(AxisByAxisPlugin, ManifestDeclaresWhatTheMethodNeeds) {
    const registry::manifest& m = plugin().manifest();
    EXPECT_EQ(m.kind, "method");
    EXPECT_EQ(m.version, "1.0.0");
    EXPECT_EQ(m.library, "triaxcal_axis_by_axis");
    EXPECT_EQ(m.mountings.min_count, 3);
    EXPECT_EQ(m.mountings.motion_rank, 3);
    EXPECT_TRUE(m.mountings.axis_aligned);
    ASSERT_EQ(m.parameters.size(), 1u);
    EXPECT_EQ(m.parameters[0].name, "estimator");
}

// Noise-free records at 1 and 2 Hz, two repeats: main and transverse to 1e-9, phases 0.
TEST(AxisByAxisPlugin, NoiseFreeMemsRecordsRecoverMainAndTransverse) {
    const dut_truth truth = mems_truth();
    const auto points = plugin().analyze(synthetic_record_set(truth, 1.0, three_axes(), {1, 2}, 2, {}, 1));
    ASSERT_EQ(points.size(), 2u);
    for (const calibration_point& p : points) {
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                EXPECT_NEAR(*p.sensitivity[i][j], truth.sensitivity[i][j], 1e-9) << i << j;
                EXPECT_NEAR(*p.phase_deg[i][j], 0.0, 1e-6) << i << j;
            }
        EXPECT_EQ(p.records, 6);
        EXPECT_FALSE(p.offset);
    }
}

// σ = 0.02 m/s², 1 m/s², 1000 Hz, 10 periods at 1 Hz (N = 10000), 2 repeats: u(S_ij) =
// σ√(2/N)/√2 = 2.0e-4 on the in-phase part; the 0.3 % / 0.003 limits are 15σ, the
// noise-derived check 5σ on Re S = modulus·cos(phase).
TEST(AxisByAxisPlugin, NoisyMemsRecordsWithinNoiseDerivedTolerance) {
    dut_truth truth = mems_truth();
    truth.noise_rms = 0.02;
    const calibration_point p = plugin().analyze(synthetic_record_set(truth, 1.0, three_axes(), {1}, 2, {}, 2)).at(0);
    const double u = 0.02 * std::sqrt(2.0 / 10000) / std::sqrt(2.0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const double re = *p.sensitivity[i][j] * std::cos(*p.phase_deg[i][j] * std::numbers::pi / 180);
            const double err = re - truth.sensitivity[i][j];
            if (i == j) EXPECT_LT(std::abs(err) / truth.sensitivity[i][i], 0.003);
            else EXPECT_LT(std::abs(err), 0.003);
            EXPECT_LT(std::abs(err), 5 * u) << i << j;
        }
    EXPECT_EQ(p.parameters.size(), 9u);
    EXPECT_EQ(p.dof, 3);
}

// The piezo: |H| and arg H of the 0.08 Hz high-pass at 0.2 and 0.5 Hz, from noise-free records.
TEST(AxisByAxisPlugin, PiezoRecordsRecoverTheHighPass) {
    const dut_truth truth = piezo_truth();
    const auto points = plugin().analyze(synthetic_record_set(truth, 10.0, three_axes(), {0.2, 0.5}, 1, {}, 3));
    ASSERT_EQ(points.size(), 2u);
    for (const calibration_point& p : points) {
        const double f = p.frequency_hz;
        const double gain = f / std::hypot(f, 0.08), phase = std::atan2(0.08, f) * 180 / std::numbers::pi;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                EXPECT_NEAR(*p.sensitivity[i][j], truth.sensitivity[i][j] * gain, 1e-9) << f;
                EXPECT_NEAR(*p.phase_deg[i][j], phase, 1e-6) << f;
            }
    }
}

// Own clock (400 Hz, 45 ppm, 12.3 ms offset): amplitudes and signs between axes, no phases.
// Noise-free: exact to 1e-9. With σ = 0.02 at N = 4000 and one repeat, u = σ√(2/N) = 4.5e-4:
// every entry within 5σ and of the truth's sign (the smallest, 0.005, is 11σ from zero).
TEST(AxisByAxisPlugin, OwnClockMemsAmplitudesAndSignsNoPhases) {
    dut_truth truth = mems_truth();
    truth.synchronized = false;
    truth.clock_error_ppm = 45;
    truth.clock_offset_s = 0.0123;
    const calibration_point exact = plugin().analyze(synthetic_record_set(truth, 1.0, three_axes(), {1}, 1, {}, 4)).at(0);
    truth.noise_rms = 0.02;
    const calibration_point noisy = plugin().analyze(synthetic_record_set(truth, 1.0, three_axes(), {1}, 1, {}, 5)).at(0);
    const double u = 0.02 * std::sqrt(2.0 / 4000);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            EXPECT_NEAR(*exact.sensitivity[i][j], truth.sensitivity[i][j], 1e-9) << i << j;
            EXPECT_FALSE(exact.phase_deg[i][j].has_value());
            EXPECT_EQ(std::signbit(*noisy.sensitivity[i][j]), std::signbit(truth.sensitivity[i][j])) << i << j;
            EXPECT_LT(std::abs(*noisy.sensitivity[i][j] - truth.sensitivity[i][j]), 5 * u) << i << j;
            EXPECT_FALSE(noisy.phase_deg[i][j].has_value());
        }
}

TEST(AxisByAxisPlugin, RefusesAnAxisNeverExcited) {
    const dut_truth truth = mems_truth();
    const record_set rs = synthetic_record_set(truth, 1.0, {axis_mounting("x"), axis_mounting("-y")}, {2}, 1, {}, 6);
    try {
        plugin().analyze(rs);
        FAIL() << "a set without z accepted";
    } catch (const analysis_error& e) {
        EXPECT_THAT(e.what(), HasSubstr("no record excites DUT axis z"));
    }
}

}  // namespace
}  // namespace triaxcal::methods
