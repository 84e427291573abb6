// The tilted-clamp plugin, loaded as the host loads it, on synthetic records (samples) from a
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
    static testing::method_under_test m(TRIAXCAL_PLUGIN_UNDER_TEST_DIR, "tilted-clamp");
    return m;
}

const mounting clamp = clamp_mounting(35, 45);

/// What Method 2 measures with the real projections (Eq. 19): S_ii + Σ_{j≠i} S_ij·m_j/m_i.
double geometry_predicted(const dut_truth& t, int i) {
    double v = 0;
    for (int j = 0; j < 3; ++j) v += t.sensitivity[i][j] * clamp.motion[j];
    return v / clamp.motion[i];
}

TEST(TiltedClampPlugin, ManifestDeclaresWhatTheMethodNeeds) {
    const registry::manifest& m = plugin().manifest();
    EXPECT_EQ(m.kind, "method");
    EXPECT_EQ(m.version, "1.0.0");
    EXPECT_EQ(m.library, "triaxcal_tilted_clamp");
    EXPECT_EQ(m.mountings.min_count, 1);
    EXPECT_EQ(m.mountings.max_count, 1);
    EXPECT_TRUE(m.mountings.all_axes_excited);
}

// Noise-free records, 3 repeats at 1 and 2 Hz: the geometry-predicted value to 1e-9.
TEST(TiltedClampPlugin, NoiseFreeRecordsReproduceTheGeometryPredictedValue) {
    const dut_truth truth = mems_truth();
    const auto points = plugin().analyze(synthetic_record_set(truth, 1.0, {clamp}, {1, 2}, 3, {}, 1));
    ASSERT_EQ(points.size(), 2u);
    for (const calibration_point& p : points) {
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(*p.sensitivity[i][i], geometry_predicted(truth, i), 1e-9) << i;
            EXPECT_NEAR(*p.phase_deg[i][i], 0.0, 1e-6);
            for (int j = 0; j < 3; ++j)
                if (j != i) EXPECT_FALSE(p.sensitivity[i][j].has_value());
        }
        EXPECT_EQ(p.records, 3);
        EXPECT_FALSE(p.offset);
    }
}

// σ = 0.02 m/s², N = 10000, 3 repeats: u(S_ii) = σ√(2/N)/(|m_i|√3) = 2.8e-4; within 5σ of
// the geometry-predicted value (and 0.3 %).
TEST(TiltedClampPlugin, NoisyMemsRecordsWithinNoiseDerivedTolerance) {
    dut_truth truth = mems_truth();
    truth.noise_rms = 0.02;
    const calibration_point p = plugin().analyze(synthetic_record_set(truth, 1.0, {clamp}, {1}, 3, {}, 2)).at(0);
    for (int i = 0; i < 3; ++i) {
        const double u = 0.02 * std::sqrt(2.0 / 10000) / (std::abs(clamp.motion[i]) * std::sqrt(3.0));
        const double re = *p.sensitivity[i][i] * std::cos(*p.phase_deg[i][i] * std::numbers::pi / 180);
        EXPECT_LT(std::abs(re - geometry_predicted(truth, i)) / geometry_predicted(truth, i), 0.003);
        EXPECT_LT(std::abs(re - geometry_predicted(truth, i)), 5 * u) << i;
    }
    EXPECT_EQ(p.parameters, (std::vector<std::string>{"S_xx", "S_yy", "S_zz"}));
}

// The piezo: the measured main sensitivities carry |H| and arg H of the 0.08 Hz high-pass.
TEST(TiltedClampPlugin, PiezoRecordsRecoverTheHighPass) {
    const dut_truth truth = piezo_truth();
    const auto points = plugin().analyze(synthetic_record_set(truth, 10.0, {clamp}, {0.2, 0.5}, 1, {}, 3));
    ASSERT_EQ(points.size(), 2u);
    for (const calibration_point& p : points) {
        const double f = p.frequency_hz;
        const double gain = f / std::hypot(f, 0.08), phase = std::atan2(0.08, f) * 180 / std::numbers::pi;
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(*p.sensitivity[i][i], geometry_predicted(truth, i) * gain, 1e-9) << f;
            EXPECT_NEAR(*p.phase_deg[i][i], phase, 1e-6) << f;
        }
    }
}

// Own clock (400 Hz, 45 ppm, 12.3 ms offset): amplitudes and signs, no phases; noise-free to
// 1e-9. The clamp's motion has x and y negative, so the raw outputs of x and y are opposite
// in sign to z: the alignment must keep that, or S_xx, S_yy would come out negative.
TEST(TiltedClampPlugin, OwnClockMemsAmplitudesAndSignsNoPhases) {
    dut_truth truth = mems_truth();
    truth.synchronized = false;
    truth.clock_error_ppm = 45;
    truth.clock_offset_s = 0.0123;
    const calibration_point p = plugin().analyze(synthetic_record_set(truth, 1.0, {clamp}, {1}, 2, {}, 4)).at(0);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(*p.sensitivity[i][i], geometry_predicted(truth, i), 1e-9) << i;
        EXPECT_GT(*p.sensitivity[i][i], 0.9);
        EXPECT_FALSE(p.phase_deg[i][i].has_value());
    }
}

TEST(TiltedClampPlugin, RefusesTwoMountingsAndAnUnexcitedAxis) {
    const dut_truth truth = mems_truth();
    try {
        plugin().analyze(synthetic_record_set(truth, 1.0, {clamp, clamp_mounting(35, 135)}, {1}, 1, {}, 5));
        FAIL() << "two mountings accepted";
    } catch (const analysis_error& e) {
        EXPECT_THAT(e.what(), HasSubstr("the records come from more than one mounting"));
    }
    try {
        plugin().analyze(synthetic_record_set(truth, 1.0, {axis_mounting("z", "x")}, {1}, 1, {}, 6));
        FAIL() << "an axis fixture accepted";
    } catch (const analysis_error& e) {
        EXPECT_THAT(e.what(), HasSubstr("has no x component, so DUT axis x is not excited"));
    }
}

}  // namespace
}  // namespace triaxcal::methods
