#pragma once
// Evaluation of linear images of the table motion (a vibrometer channel, the three outputs of a
// DUT) at many sample times: one sin/cos per sample, the harmonics by complex powers, no
// allocation in the loop.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "triaxcal/sim/table.hpp"

namespace triaxcal::sim::detail {

/// One output channel for one run: with E = e^{jω(t − t_on)},
/// value(t) = e·Re Σ k0[n]·E^(n+1) + e'·Re Σ k1[n]·E^(n+1) + e''·Re Σ k2[n]·E^(n+1).
struct channel_phasors {
    std::array<complex, harmonic_count> k0{}, k1{}, k2{};
};

enum class motion_quantity { displacement, velocity, acceleration };

/// The channel whose steady-state acceleration phasors (harmonic n at index n−1) are `w`, read
/// as displacement, velocity or acceleration: x = e·x_ss, v = e'·x_ss + e·v_ss,
/// a = e''·x_ss + 2e'·v_ss + e·a_ss, with v_ss = a_ss/(jnω) and x_ss = a_ss/(jnω)² per harmonic.
inline channel_phasors image(const std::array<complex, harmonic_count>& w, double omega,
                             motion_quantity q) {
    channel_phasors c;
    for (int n = 0; n < harmonic_count; ++n) {
        const complex jnw(0.0, (n + 1) * omega);
        const complex v = w[n] / jnw;
        const complex x = v / jnw;
        switch (q) {
            case motion_quantity::acceleration:
                c.k0[n] = w[n];
                c.k1[n] = 2.0 * v;
                c.k2[n] = x;
                break;
            case motion_quantity::velocity:
                c.k0[n] = v;
                c.k1[n] = x;
                break;
            case motion_quantity::displacement:
                c.k0[n] = x;
                break;
        }
    }
    return c;
}

inline double real_sum(const std::array<complex, harmonic_count>& k, const complex& e1,
                       const complex& e2, const complex& e3) {
    return k[0].real() * e1.real() - k[0].imag() * e1.imag() + k[1].real() * e2.real() -
           k[1].imag() * e2.imag() + k[2].real() * e3.real() - k[2].imag() * e3.imag();
}

/// Write N channels at the `count` times `t` into `out[c][k]` (zero where the table is at rest).
/// `project(run)` returns the N channel_phasors of a run; it is called once per run met.
template <std::size_t N, class Project>
void evaluate(const std::vector<table_run>& runs, const double* t, std::size_t count,
              Project&& project, const std::array<double*, N>& out) {
    const std::size_t none = runs.size();
    std::size_t r = none;
    std::array<channel_phasors, N> ph{};
    for (std::size_t k = 0; k < count; ++k) {
        const double tk = t[k];
        if (r == none || tk < runs[r].t_on || tk >= runs[r].end()) {
            const auto it =
                std::upper_bound(runs.begin(), runs.end(), tk,
                                 [](double v, const table_run& run) { return v < run.t_on; });
            const std::size_t idx =
                it == runs.begin() ? none : static_cast<std::size_t>(it - runs.begin()) - 1;
            if (idx == none || tk >= runs[idx].end()) {
                for (std::size_t c = 0; c < N; ++c) out[c][k] = 0.0;
                continue;
            }
            if (idx != r) {
                r = idx;
                ph = project(runs[r]);
            }
        }
        const table_run& run = runs[r];
        const envelope env = run.envelope_at(tk);
        const double phase = run.omega * (tk - run.t_on);
        const complex e1(std::cos(phase), std::sin(phase));
        const complex e2 = e1 * e1;
        const complex e3 = e2 * e1;
        for (std::size_t c = 0; c < N; ++c) {
            double v = env.e * real_sum(ph[c].k0, e1, e2, e3);
            if (env.de != 0.0 || env.d2e != 0.0)
                v += env.de * real_sum(ph[c].k1, e1, e2, e3) +
                     env.d2e * real_sum(ph[c].k2, e1, e2, e3);
            out[c][k] = v;
        }
    }
}

}  // namespace triaxcal::sim::detail
