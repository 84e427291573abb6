#pragma once
// The checks every method's one-record updater must pass (the axis-by-axis and tilted-clamp
// tests instantiate them; matrix-lsq's updater test has its own, with its options and static
// fit): an update equals the full estimate of the changed records, what the sums cannot follow
// is refused, and the host path (estimate_for_host) follows the record_perturbation the host
// declares. A method supplies a traits struct:
//
//   struct traits {
//       using estimate = …; using updater = …;
//       static void full(amplitudes, mountings, header, frequency_hz, estimate&);
//       static void host(amplitudes, mountings, header, frequency_hz, estimate&);
//       static void expect_same(const estimate&, const estimate&, double tolerance);
//   };
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "triaxcal/method_support.hpp"

namespace triaxcal::testing {

struct record_group {
    std::vector<record_amplitudes> amplitudes;
    std::vector<mounting> mountings;
    record_set_header header;
};

/// The perturbations the host's difference quotients make to one record, 10³ times as large.
inline std::vector<record_amplitudes> perturbed(const record_amplitudes& a) {
    std::vector<record_amplitudes> out;
    const double h = 1e-3 * std::abs(a.reference_accel);
    for (const complex d : {complex(h, 0), complex(0, -h)}) {
        out.push_back(a);
        out.back().reference_accel += d;
    }
    for (int i = 0; i < 3; ++i) {
        const double v = 1e-3 * std::max(std::abs(a.dut[i]), 1e-3);
        for (const complex d : {complex(v, 0), complex(0, v)}) {
            out.push_back(a);
            out.back().dut[i] += d;
        }
    }
    return out;
}

constexpr double updater_frequency_hz = 2.0;

/// Every record, every perturbation: the update gives the full estimate to `tolerance`, and the
/// base is the full estimate itself.
template <class Traits>
void expect_updates_equal_full_estimates(const record_group& g, double tolerance) {
    const double f = updater_frequency_hz;
    typename Traits::updater updater;
    typename Traits::estimate base, full;
    updater.set_base(g.amplitudes, g.mountings, g.header, f, base);
    Traits::full(g.amplitudes, g.mountings, g.header, f, full);
    Traits::expect_same(base, full, 0.0);
    ASSERT_EQ(updater.records(), g.amplitudes.size());
    for (std::size_t k = 0; k < g.amplitudes.size(); ++k)
        for (const record_amplitudes& changed : perturbed(g.amplitudes[k])) {
            std::vector<record_amplitudes> a = g.amplitudes;
            a[k] = changed;
            typename Traits::estimate updated;
            ASSERT_TRUE(updater.update(k, changed, updated)) << k;
            Traits::full(a, g.mountings, g.header, f, full);
            Traits::expect_same(updated, full, tolerance);
        }
}

/// Refused: no base, another noise figure, another clock, reference motion vanishing, a record
/// index past the end; accepted: an unchanged record. `g` needs at least two records.
template <class Traits>
void expect_refusals(const record_group& g) {
    ASSERT_GE(g.amplitudes.size(), 2u);
    typename Traits::updater updater;
    typename Traits::estimate e;
    EXPECT_FALSE(updater.update(0, g.amplitudes[0], e));
    updater.set_base(g.amplitudes, g.mountings, g.header, updater_frequency_hz, e);
    record_amplitudes noisier = g.amplitudes[1];
    noisier.dut_residual_rms[2] *= 2;
    EXPECT_FALSE(updater.update(1, noisier, e));
    record_amplitudes own_clock = g.amplitudes[1];
    own_clock.synchronized = false;
    EXPECT_FALSE(updater.update(1, own_clock, e));
    record_amplitudes still = g.amplitudes[1];
    still.reference_accel = 0;
    EXPECT_FALSE(updater.update(1, still, e));
    EXPECT_FALSE(updater.update(g.amplitudes.size(), g.amplitudes[0], e));
    EXPECT_TRUE(updater.update(1, g.amplitudes[1], e));
}

/// Inside a record_perturbation_scope the first call is the base and later calls updates of it
/// (records `changed`, each altered then restored); outside any scope every call is a full
/// estimate, and a base from a closed scope (`g`'s) is never used for `other`.
template <class Traits>
void expect_host_path_follows_the_perturbation(const record_group& g, const record_group& other,
                                               std::initializer_list<std::size_t> changed) {
    const double f = updater_frequency_hz;
    std::vector<record_amplitudes> a = g.amplitudes;
    typename Traits::estimate host, full;
    {
        record_perturbation_scope scope;
        Traits::host(a, g.mountings, g.header, f, host);
        for (std::size_t k : changed) {
            ASSERT_LT(k, a.size());
            scope.perturb(k);
            a[k].dut[1] += complex(1e-3, -2e-3);
            a[k].reference_accel *= complex(1.0, 1e-3);
            Traits::host(a, g.mountings, g.header, f, host);
            Traits::full(a, g.mountings, g.header, f, full);
            Traits::expect_same(host, full, 1e-12);
            a[k] = g.amplitudes[k];
        }
    }
    EXPECT_EQ(current_record_perturbation().scope, 0u);
    Traits::host(other.amplitudes, other.mountings, other.header, f, host);
    Traits::full(other.amplitudes, other.mountings, other.header, f, full);
    Traits::expect_same(host, full, 0.0);
    EXPECT_EQ(host.dof, full.dof);
    EXPECT_EQ(host.variance, full.variance);  // a full estimate, statistics and all
}

}  // namespace triaxcal::testing
