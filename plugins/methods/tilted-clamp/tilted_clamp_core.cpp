#include "tilted_clamp_core.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "triaxcal/error.hpp"
#include "triaxcal/method_support.hpp"

namespace triaxcal::methods {

namespace {

constexpr const char* axis_names[] = {"x", "y", "z"};

std::string prefix(double frequency_hz) { return analysis_context("tilted-clamp", frequency_hz); }

std::string describe(const mounting& m) {
    std::ostringstream o;
    o << "motion (" << m.motion[0] << ", " << m.motion[1] << ", " << m.motion[2] << ")";
    if (!m.label.empty()) o << " [" << m.label << "]";
    return o.str();
}

/// A motion component below this (of a unit vector) leaves its axis unexcited: dividing by it
/// would turn rounding into a sensitivity.
constexpr double min_projection = 1e-6;

}  // namespace

void estimate_tilted_clamp(std::span<const record_amplitudes> amplitudes,
                           std::span<const mounting> mountings, const record_set_header& header,
                           double frequency_hz, tilted_clamp_estimate& out) {
    require_mounting_per_record("tilted-clamp", frequency_hz, amplitudes.size(), mountings.size());
    out = tilted_clamp_estimate{};
    out.frequency_hz = frequency_hz;
    out.records = static_cast<int>(amplitudes.size());
    const mounting& clamp = mountings.front();
    out.motion = clamp.motion;
    for (const mounting& m : mountings) {
        double d = 0;
        for (int i = 0; i < 3; ++i) d += std::abs(m.motion[i] - clamp.motion[i]);
        if (d > 1e-9)
            throw analysis_error(prefix(frequency_hz) + "the records come from more than one mounting (" +
                                 describe(clamp) + " and " + describe(m) +
                                 "); tilted-clamp uses exactly one inclined mounting (use matrix-lsq "
                                 "for several positions)");
    }
    for (int i = 0; i < 3; ++i)
        if (!(std::abs(clamp.motion[i]) > min_projection))
            throw analysis_error(prefix(frequency_hz) + "the mounting's " + describe(clamp) +
                                 " has no " + axis_names[i] + " component, so DUT axis " +
                                 axis_names[i] + " is not excited and S_" + axis_names[i] +
                                 axis_names[i] + " cannot be determined; tilted-clamp needs a "
                                 "motion with three non-zero components");
    out.phase_determined = true;
    for (const record_amplitudes& a : amplitudes) out.phase_determined &= a.synchronized;

    const std::array<bool, 3> weighted = noise_weighted_axes(amplitudes);
    const auto weight = [&](const record_amplitudes& a, int i) {
        const double s = phasor_sigma(a.dut_residual_rms[i], a.dut_samples);
        return weighted[i] ? 1 / (s * s) : 1.0;
    };

    // Rows |A_k|·W_ik = |A_k|·m_i·S_ii: one unknown per output axis, least squares over repeats.
    std::array<double, 3> sxx{0, 0, 0};
    std::array<complex, 3> sxy{};
    int rows = 0;
    for (std::size_t k = 0; k < amplitudes.size(); ++k) {
        const record_amplitudes& a = amplitudes[k];
        const double amp = std::abs(a.reference_accel);
        if (!(amp > 0)) continue;
        ++rows;
        const std::array<complex, 3> v = referred_phasors(a, clamp, header.nominal_sensitivity);
        for (int i = 0; i < 3; ++i) {
            const double x = amp * clamp.motion[i], w = weight(a, i);
            sxx[i] += w * x * x;
            sxy[i] += w * x * v[i];
        }
    }
    if (rows == 0)
        throw analysis_error(prefix(frequency_hz) + "none of the " + std::to_string(out.records) +
                             " records has reference motion (|a| = 0): nothing can be determined");
    for (int i = 0; i < 3; ++i) {
        out.main[i] = sxy[i] / sxx[i];
        if (!out.phase_determined) out.main[i].imag(0);
    }

    std::array<double, 3> chi2{0, 0, 0};
    double sum_sq = 0;
    int count = 0;
    for (std::size_t k = 0; k < amplitudes.size(); ++k) {
        const record_amplitudes& a = amplitudes[k];
        const double amp = std::abs(a.reference_accel);
        if (!(amp > 0)) continue;
        const std::array<complex, 3> v = referred_phasors(a, clamp, header.nominal_sensitivity);
        for (int i = 0; i < 3; ++i) {
            const complex r = v[i] - amp * clamp.motion[i] * out.main[i];
            chi2[i] += weight(a, i) * r.real() * r.real();
            sum_sq += r.real() * r.real() + (out.phase_determined ? r.imag() * r.imag() : 0.0);
            count += out.phase_determined ? 2 : 1;
        }
    }
    out.residual_rms = count > 0 ? std::sqrt(sum_sq / count) : 0;
    out.dof = rows - 1;

    // Variance 1/Σw·x², scaled by the reduced chi-square over the repeats when there are any
    // (the weights see within-record noise; the repeats show the rest). Without residual freedom
    // unit weights (noise-free data) give no covariance.
    out.has_covariance = true;
    for (int i = 0; i < 3; ++i) {
        if (out.dof <= 0 && !weighted[i]) out.has_covariance = false;
        out.variance[i] = (out.dof > 0 ? chi2[i] / out.dof : 1.0) / sxx[i];
    }
    if (!out.has_covariance) out.variance.fill(0);
}

struct tilted_clamp_updater::base {
    std::vector<record_amplitudes> amplitudes;
    mounting clamp;
    double nominal_sensitivity = 1;
    std::array<bool, 3> weighted{};
    std::array<double, 3> sxx{};
    std::array<complex, 3> sxy{};
    tilted_clamp_estimate estimate;
};

tilted_clamp_updater::tilted_clamp_updater() = default;
tilted_clamp_updater::~tilted_clamp_updater() = default;

std::size_t tilted_clamp_updater::records() const { return base_ ? base_->amplitudes.size() : 0; }

void tilted_clamp_updater::set_base(std::span<const record_amplitudes> amplitudes,
                                    std::span<const mounting> mountings,
                                    const record_set_header& header, double frequency_hz,
                                    tilted_clamp_estimate& out) {
    base_.reset();
    estimate_tilted_clamp(amplitudes, mountings, header, frequency_hz, out);  // throws if unusable
    auto b = std::make_unique<base>();
    b->amplitudes.assign(amplitudes.begin(), amplitudes.end());
    b->clamp = mountings.front();
    b->nominal_sensitivity = header.nominal_sensitivity;
    b->weighted = noise_weighted_axes(amplitudes);
    b->estimate = out;
    // The same sums as estimate_tilted_clamp, kept (it leaves them on its stack).
    for (const record_amplitudes& a : amplitudes) {
        const double amp = std::abs(a.reference_accel);
        if (!(amp > 0)) continue;
        const std::array<complex, 3> v = referred_phasors(a, b->clamp, header.nominal_sensitivity);
        for (int i = 0; i < 3; ++i) {
            const double x = amp * b->clamp.motion[i];
            const double sg = phasor_sigma(a.dut_residual_rms[i], a.dut_samples);
            const double w = b->weighted[i] ? 1 / (sg * sg) : 1.0;
            b->sxx[i] += w * x * x;
            b->sxy[i] += w * x * v[i];
        }
    }
    base_ = std::move(b);
}

bool tilted_clamp_updater::update(std::size_t k, const record_amplitudes& changed,
                                  tilted_clamp_estimate& out) const {
    if (!base_ || k >= base_->amplitudes.size()) return false;
    const base& b = *base_;
    const record_amplitudes& old = b.amplitudes[k];
    // The weights, the phase determination and the row count must stay as the base's.
    const double amp_old = std::abs(old.reference_accel), amp_new = std::abs(changed.reference_accel);
    if (changed.synchronized != old.synchronized || changed.dut_samples != old.dut_samples ||
        changed.dut_residual_rms != old.dut_residual_rms || (amp_old > 0) != (amp_new > 0))
        return false;
    out = b.estimate;
    if (!(amp_old > 0)) return true;  // a record without reference motion takes no part in the fit
    const std::array<complex, 3> v_old = referred_phasors(old, b.clamp, b.nominal_sensitivity);
    const std::array<complex, 3> v_new = referred_phasors(changed, b.clamp, b.nominal_sensitivity);
    for (int i = 0; i < 3; ++i) {
        const double x_old = amp_old * b.clamp.motion[i], x_new = amp_new * b.clamp.motion[i];
        const double sg = phasor_sigma(old.dut_residual_rms[i], old.dut_samples);
        const double w = b.weighted[i] ? 1 / (sg * sg) : 1.0;
        const double sxx = b.sxx[i] + w * (x_new * x_new - x_old * x_old);
        const complex sxy = b.sxy[i] + w * (x_new * v_new[i] - x_old * v_old[i]);
        out.main[i] = sxy / sxx;
        if (!out.phase_determined) out.main[i].imag(0);
    }
    return true;
}

void estimate_for_host(std::span<const record_amplitudes> amplitudes,
                       std::span<const mounting> mountings, const record_set_header& header,
                       double frequency_hz, tilted_clamp_estimate& out) {
    thread_local tilted_clamp_updater updater;
    thread_local std::uint64_t updater_scope = 0;
    if (estimate_through_updater(updater, updater_scope, amplitudes, [&] {
            updater.set_base(amplitudes, mountings, header, frequency_hz, out);
        }, out))
        return;
    estimate_tilted_clamp(amplitudes, mountings, header, frequency_hz, out);
}

calibration_point to_calibration_point(const tilted_clamp_estimate& e) {
    point_estimate p;
    to_point_estimate(e, p);
    return triaxcal::to_calibration_point(p, e.frequency_hz);
}

}  // namespace triaxcal::methods

namespace triaxcal::methods {

void to_point_estimate(const tilted_clamp_estimate& e, point_estimate& out) {
    out = point_estimate{};
    for (int i = 0; i < 3; ++i) {
        out.sensitivity[i][i] = e.main[i].real();
        out.quadrature[i][i] = e.main[i].imag();
        out.determined[i][i] = true;
    }
    out.phase_determined = e.phase_determined;
    out.residual_rms = e.residual_rms;
    out.condition_number = 1;  // each main sensitivity is a one-unknown fit
    out.records = e.records;
    out.dof = e.dof;
    out.has_covariance = e.has_covariance;
    if (e.has_covariance)
        for (int i = 0; i < 3; ++i) out.covariance[static_cast<std::size_t>(4 * i * 12 + 4 * i)] = e.variance[i];
}

}  // namespace triaxcal::methods
