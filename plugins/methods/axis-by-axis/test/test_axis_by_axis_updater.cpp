// The axis-by-axis updater: an estimate with one record changed, from the base records' sums
// (what the host's record-by-record differentiation asks for), against the full estimate of the
// changed records; and the host path (estimate_for_host) following the record_perturbation the
// host declares. The checks are the shared ones of updater_checks.hpp.
#include <gtest/gtest.h>

#include <random>

#include "axis_by_axis_core.hpp"
#include "synthetic_records.hpp"
#include "updater_checks.hpp"

namespace triaxcal::methods {
namespace {

using testing::mems_truth;
using testing::piezo_truth;
using testing::record_group;

struct traits {
    using estimate = axis_by_axis_estimate;
    using updater = axis_by_axis_updater;
    static void full(std::span<const record_amplitudes> a, std::span<const mounting> m,
                     const record_set_header& h, double f, estimate& out) {
        estimate_axis_by_axis(a, m, h, f, out);
    }
    static void host(std::span<const record_amplitudes> a, std::span<const mounting> m,
                     const record_set_header& h, double f, estimate& out) {
        estimate_for_host(a, m, h, f, out);
    }
    static void expect_same(const estimate& a, const estimate& b, double tolerance) {
        EXPECT_EQ(a.phase_determined, b.phase_determined);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                EXPECT_NEAR(a.sensitivity[i][j].real(), b.sensitivity[i][j].real(), tolerance) << i << j;
                EXPECT_NEAR(a.sensitivity[i][j].imag(), b.sensitivity[i][j].imag(), tolerance) << i << j;
            }
    }
};

/// The six ±axis mountings `repeats` times, noisy (σ = 0.02, 10⁴ samples): no two records alike.
record_group noisy_group(dut_truth truth, int repeats, std::uint64_t seed) {
    truth.noise_rms = 0.02;
    record_group g;
    g.header = testing::header_for(truth, 1.0);
    std::mt19937_64 rng(seed);
    const std::vector<mounting> positions = {axis_mounting("x", "z"), axis_mounting("-x", "z"),
                                             axis_mounting("y", "z"), axis_mounting("-y", "z"),
                                             axis_mounting("z", "x"), axis_mounting("-z", "x")};
    for (int r = 0; r < repeats; ++r)
        for (const mounting& m : positions) {
            g.amplitudes.push_back(testing::synthetic_amplitudes(
                truth, m, testing::updater_frequency_hz, {}, 10000, &rng));
            g.mountings.push_back(m);
        }
    return g;
}

// Every record of an 18-record MEMS set and of an AC-coupled piezo set, every perturbation: the
// update gives the full estimate's nine complex sensitivities to 1e-12 (they are O(1); both
// are one-unknown ratios exact to ~1e-15 and differ by the order of the sums).
TEST(AxisByAxisUpdater, OneRecordChangedGivesTheFullEstimate) {
    for (const dut_truth& truth : {mems_truth(), piezo_truth()})
        testing::expect_updates_equal_full_estimates<traits>(noisy_group(truth, 3, 5), 1e-12);
}

// What the sums cannot follow is refused, and the caller estimates in full.
TEST(AxisByAxisUpdater, RefusesWhatIsNotAnUpdateOfTheBase) {
    testing::expect_refusals<traits>(noisy_group(mems_truth(), 1, 7));
}

// The host path: inside a record_perturbation_scope the first call is the base and later calls
// updates of it; outside any scope every call is a full estimate; a stale base is never used.
TEST(AxisByAxisUpdater, HostPathFollowsTheDeclaredPerturbation) {
    testing::expect_host_path_follows_the_perturbation<traits>(
        noisy_group(mems_truth(), 2, 8), noisy_group(mems_truth(), 2, 9), {0u, 5u, 11u});
}

}  // namespace
}  // namespace triaxcal::methods
