#include "budget/monte_carlo_check.hpp"

#include <cmath>
#include <numbers>

#include "budget/rows.hpp"
#include "triaxcal/error.hpp"
#include "triaxcal/method_support.hpp"

namespace triaxcal::budget {

namespace uq = uncertainty;

namespace {

constexpr double rad_to_deg = 180.0 / std::numbers::pi;

/// One angle quantity (α or θ) as the trials draw it.
struct angle_input {
    angle_kind kind;
    angle_correlation between;
    std::size_t first = 0;                   ///< index of its first input in x
    std::array<std::vector<double>, 3> sign; ///< bound: the pattern each axis is most sensitive to
};

/// The mounting with every drawn angle error applied: the clamp's α and θ first, then the
/// small rotations about the DUT axes.
mounting perturb(const mounting& m, const std::array<double, 5>& d) {
    mounting p = m;
    if (m.fixture == fixture_kind::clamp && (d[0] != 0 || d[1] != 0)) {
        p = clamp_mounting(m.theta_deg + d[1] * rad_to_deg, m.alpha_deg + d[0] * rad_to_deg);
        p.label = m.label;
    }
    if (d[2] != 0 || d[3] != 0 || d[4] != 0) p = rotated(p, {d[2], d[3], d[4]});
    return p;
}

}  // namespace

void check_by_monte_carlo(const point_data& data, const estimator_function& estimate,
                          const method_budget* b, const calibration_point& point,
                          const evaluation_options& options, const monte_carlo_settings& settings,
                          point_uncertainty& u) {
    if (options.coverage_factor) {
        u.notes.push_back("monte carlo: not run, the GUM result uses a fixed coverage factor");
        return;
    }
    point_estimate e0;
    estimate(data, data.amplitudes, data.mountings, e0);
    std::vector<uq::input_quantity> inputs;

    // Declared and Type A rows: relative effects on each main sensitivity.
    bool record_noise = false;
    std::array<std::vector<std::size_t>, 3> relative_inputs;
    for (const budget_row& r : u.budget) {
        if (r.source == "record noise" || r.source == "offset effect") {
            record_noise = true;   // drawn per record below, through the estimator
            continue;
        }
        if (r.evaluation == "model" && r.source.rfind("angle", 0) == 0) continue;
        for (std::size_t i = 0; i < 3; ++i) {
            if (!r.axes[i]) continue;
            const double s = r.axes[i]->relative_standard;
            uq::input_quantity q;
            if (r.evaluation == "type-a") q = uq::student_t_input(r.source, 0, s, r.dof);
            else if (r.distribution == "rectangular") q = uq::from_half_width(r.source, 0, s * std::sqrt(3.0), uq::distribution::rectangular);
            else if (r.distribution == "triangular") q = uq::from_half_width(r.source, 0, s * std::sqrt(6.0), uq::distribution::triangular);
            else if (r.distribution == "arcsine") q = uq::from_half_width(r.source, 0, s * std::sqrt(2.0), uq::distribution::arcsine);
            else q = uq::normal_input(r.source, 0, s);
            relative_inputs[i].push_back(inputs.size());
            inputs.push_back(q);
        }
    }
    // Angles: one input per clamp position (independent) or one for all (common, bound).
    int positions = 0;
    const std::vector<int> position = mounting_positions(data.mountings, positions);
    std::vector<angle_input> angles;
    auto add_angle = [&](const std::optional<angle_tolerance>& t, angle_kind kind) {
        if (!t || positions == 0) return;
        angle_input a{kind, t->between_mountings, inputs.size(), {}};
        const int n = t->between_mountings == angle_correlation::independent ? positions : 1;
        for (int k = 0; k < n; ++k)
            inputs.push_back(uq::from_half_width("angle", 0, t->tolerance_deg / rad_to_deg, t->shape));
        if (t->between_mountings == angle_correlation::bound) {
            const auto jac = angle_jacobians(data, estimate, e0, position, positions, kind);
            for (int i = 0; i < 3; ++i)
                for (int p = 0; p < positions; ++p)
                    a.sign[static_cast<std::size_t>(i)].push_back(jac[static_cast<std::size_t>(p)][static_cast<std::size_t>(4 * i)] < 0 ? -1.0 : 1.0);
        }
        angles.push_back(a);
    };
    if (b) {
        add_angle(b->alpha, angle_kind::alpha);
        add_angle(b->theta, angle_kind::theta);
        add_angle(b->misalignment, angle_kind::about_x);
        add_angle(b->misalignment, angle_kind::about_y);
        add_angle(b->misalignment, angle_kind::about_z);
    }
    // Record noise: real and imaginary parts of every DUT phasor and of the reference, and the
    // DUT mean levels, each with the standard deviation its fit residual gives.
    const std::size_t noise_first = inputs.size();
    if (record_noise)
        for (const record_amplitudes& a : data.amplitudes) {
            // The residual is in the reference's unit; a velocity phasor becomes acceleration ×ω.
            const double omega = data.header.reference == reference_quantity::velocity
                                     ? 2 * std::numbers::pi * data.frequency_hz : 1.0;
            const double sr = omega * phasor_sigma(a.reference_residual_rms, a.reference_samples);
            inputs.push_back(uq::normal_input("ref", 0, sr));
            inputs.push_back(uq::normal_input("ref", 0, sr));
            for (std::size_t i = 0; i < 3; ++i) {
                const double s = phasor_sigma(a.dut_residual_rms[i], a.dut_samples);
                inputs.push_back(uq::normal_input("dut", 0, s));
                inputs.push_back(uq::normal_input("dut", 0, s));
                inputs.push_back(uq::normal_input("dc", 0, data.header.dc_response ? mean_sigma(a.dut_residual_rms[i], a.dut_samples) : 0.0));
            }
        }
    const bool any_bound = [&] {
        for (const auto& a : angles)
            if (a.between == angle_correlation::bound) return true;
        return false;
    }();

    auto trial = [&](std::span<const double> x, std::span<double> y) {
        thread_local std::vector<mounting> actual;
        thread_local std::vector<record_amplitudes> synthetic;
        point_estimate e;
        for (int axis = 0; axis < (any_bound ? 3 : 1); ++axis) {
            actual.assign(data.mountings.begin(), data.mountings.end());
            for (std::size_t k = 0; k < actual.size(); ++k) {
                if (position[k] < 0) continue;
                std::array<double, 5> d{};
                for (const angle_input& a : angles) {
                    const std::size_t p = static_cast<std::size_t>(position[k]);
                    double v = a.between == angle_correlation::independent ? x[a.first + p] : x[a.first];
                    if (a.between == angle_correlation::bound) v *= a.sign[static_cast<std::size_t>(axis)][p];
                    d[static_cast<std::size_t>(a.kind)] += v;
                }
                actual[k] = perturb(data.mountings[k], d);
            }
            synthesize(data, e0, actual, synthetic);
            if (record_noise) {
                std::size_t n = noise_first;
                for (record_amplitudes& a : synthetic) {
                    // The DUT saw the true motion; the reference reports it with its own noise.
                    a.reference_accel += complex(x[n], x[n + 1]);
                    n += 2;
                    for (std::size_t i = 0; i < 3; ++i) {
                        a.dut[i] += complex(x[n], x[n + 1]);
                        a.dut_dc[i] += x[n + 2];
                        n += 3;
                    }
                }
            }
            estimate(data, synthetic, data.mountings, e);
            for (int i = 0; i < 3; ++i) {
                if (any_bound && i != axis) continue;
                double factor = 1;
                for (std::size_t q : relative_inputs[static_cast<std::size_t>(i)]) factor += x[q];
                y[static_cast<std::size_t>(i)] = e.sensitivity[i][i] * factor;
            }
        }
    };
    const uq::measurement_model model(
        inputs.size(), {"S_xx", "S_yy", "S_zz"}, trial,
        [](std::span<const uq::dual>, std::span<uq::dual>) {
            throw analysis_error("the Monte Carlo model of a point is evaluated on values only");
        });
    uq::monte_carlo_options mc;
    mc.coverage_probability = options.coverage_probability;
    mc.seed = settings.seed;
    mc.trials = settings.trials;
    mc.threads = settings.threads;
    mc.max_trials = 2'000'000;
    const uq::monte_carlo_result r = uq::monte_carlo(model, inputs, {}, mc);
    u.monte_carlo_trials = r.trials;
    if (!r.converged) u.notes.push_back("monte carlo: not converged within 2e6 trials");
    for (std::size_t i = 0; i < 3; ++i) {
        if (!u.main[i] || !e0.determined[i][i] || e0.sensitivity[i][i] == 0) continue;
        const double s = e0.sensitivity[i][i];
        uq::gum_output g;
        g.estimate = s;
        g.standard_uncertainty = u.main[i]->relative_standard * std::abs(s);
        g.coverage_factor = u.main[i]->coverage_factor;
        g.coverage_probability = options.coverage_probability;
        g.expanded_uncertainty = g.coverage_factor * g.standard_uncertainty;
        const uq::validation v = uq::validate(g, r.outputs[i], options.coverage_probability, 2);
        u.monte_carlo[i] = monte_carlo_check{r.outputs[i].standard_uncertainty / std::abs(s),
                                             r.outputs[i].symmetric.low, r.outputs[i].symmetric.high,
                                             v.delta, v.d_low, v.d_high, v.passed};
    }
    (void)point;
}

}  // namespace triaxcal::budget
