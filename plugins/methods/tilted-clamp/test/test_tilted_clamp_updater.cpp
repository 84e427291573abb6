// The tilted-clamp updater: an estimate with one record changed, from the base records' sums
// (what the host's record-by-record differentiation asks for), against the full estimate of the
// changed records; and the host path (estimate_for_host) following the record_perturbation the
// host declares. The checks are the shared ones of updater_checks.hpp.
#include <gtest/gtest.h>

#include <random>

#include "synthetic_records.hpp"
#include "tilted_clamp_core.hpp"
#include "updater_checks.hpp"

namespace triaxcal::methods {
namespace {

using testing::mems_truth;
using testing::piezo_truth;
using testing::record_group;

struct traits {
    using estimate = tilted_clamp_estimate;
    using updater = tilted_clamp_updater;
    static void full(std::span<const record_amplitudes> a, std::span<const mounting> m,
                     const record_set_header& h, double f, estimate& out) {
        estimate_tilted_clamp(a, m, h, f, out);
    }
    static void host(std::span<const record_amplitudes> a, std::span<const mounting> m,
                     const record_set_header& h, double f, estimate& out) {
        estimate_for_host(a, m, h, f, out);
    }
    static void expect_same(const estimate& a, const estimate& b, double tolerance) {
        EXPECT_EQ(a.phase_determined, b.phase_determined);
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(a.main[i].real(), b.main[i].real(), tolerance) << i;
            EXPECT_NEAR(a.main[i].imag(), b.main[i].imag(), tolerance) << i;
        }
    }
};

/// The inclined clamp (θ = 35°, α = 45°) `records` times, noisy (σ = 0.02, 10⁴ samples).
record_group noisy_group(dut_truth truth, int records, std::uint64_t seed) {
    truth.noise_rms = 0.02;
    record_group g;
    g.header = testing::header_for(truth, 1.0);
    std::mt19937_64 rng(seed);
    const mounting clamp = clamp_mounting(35, 45);
    for (int r = 0; r < records; ++r) {
        g.amplitudes.push_back(testing::synthetic_amplitudes(
            truth, clamp, testing::updater_frequency_hz, {}, 10000, &rng));
        g.mountings.push_back(clamp);
    }
    return g;
}

// Every record of an 18-record MEMS set and of an AC-coupled piezo set, every perturbation: the
// update gives the full estimate's three complex main sensitivities to 1e-12 (they are O(1);
// both are one-unknown ratios exact to ~1e-15 and differ by the order of the sums).
TEST(TiltedClampUpdater, OneRecordChangedGivesTheFullEstimate) {
    for (const dut_truth& truth : {mems_truth(), piezo_truth()})
        testing::expect_updates_equal_full_estimates<traits>(noisy_group(truth, 18, 5), 1e-12);
}

// What the sums cannot follow is refused, and the caller estimates in full.
TEST(TiltedClampUpdater, RefusesWhatIsNotAnUpdateOfTheBase) {
    testing::expect_refusals<traits>(noisy_group(mems_truth(), 6, 7));
}

// The host path: inside a record_perturbation_scope the first call is the base and later calls
// updates of it; outside any scope every call is a full estimate; a stale base is never used.
TEST(TiltedClampUpdater, HostPathFollowsTheDeclaredPerturbation) {
    testing::expect_host_path_follows_the_perturbation<traits>(
        noisy_group(mems_truth(), 12, 8), noisy_group(mems_truth(), 12, 9), {0u, 5u, 11u});
}

}  // namespace
}  // namespace triaxcal::methods
