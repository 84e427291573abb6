#include "axis_by_axis_core.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "triaxcal/error.hpp"
#include "triaxcal/method_support.hpp"

namespace triaxcal::methods {

namespace {

constexpr const char* axis_names[] = {"x", "y", "z"};

std::string prefix(double frequency_hz) { return analysis_context("axis-by-axis", frequency_hz); }

/// The DUT axis (0–2) a nominal motion lies along, or −1. Nominal mountings are exact unit
/// vectors, so the tolerance only absorbs rounding (e.g. of a record set read back from text).
int aligned_axis(const vec3& motion) {
    for (int j = 0; j < 3; ++j) {
        const bool along = std::abs(std::abs(motion[j]) - 1) < 1e-9 &&
                           std::abs(motion[(j + 1) % 3]) < 1e-9 && std::abs(motion[(j + 2) % 3]) < 1e-9;
        if (along) return j;
    }
    return -1;
}

}  // namespace

void estimate_axis_by_axis(std::span<const record_amplitudes> amplitudes,
                           std::span<const mounting> mountings, const record_set_header& header,
                           double frequency_hz, axis_by_axis_estimate& out) {
    require_mounting_per_record("axis-by-axis", frequency_hz, amplitudes.size(), mountings.size());
    out = axis_by_axis_estimate{};
    out.frequency_hz = frequency_hz;
    out.records = static_cast<int>(amplitudes.size());
    out.phase_determined = true;
    for (const record_amplitudes& a : amplitudes) out.phase_determined &= a.synchronized;

    // Unit weights for an output axis where some record reports no residual (noise-free data).
    const std::array<bool, 3> weighted = noise_weighted_axes(amplitudes);
    const auto weight = [&](const record_amplitudes& a, int i) {
        const double s = phasor_sigma(a.dut_residual_rms[i], a.dut_samples);
        return weighted[i] ? 1 / (s * s) : 1.0;
    };

    // Rows |A_k|·W_ik = V_ik·|A|/A = |A_k|·m_kj·S_ij, one unknown per (i, j): accumulate
    // Σ w·x² and Σ w·x·y with x = |A_k|·m_kj (signed: a −j mounting counts as well as +j).
    std::array<std::array<double, 3>, 3> sxx{};
    std::array<std::array<complex, 3>, 3> sxy{};
    std::array<int, 3> rows{0, 0, 0};
    for (std::size_t k = 0; k < amplitudes.size(); ++k) {
        const int j = aligned_axis(mountings[k].motion);
        if (j < 0) {
            std::ostringstream o;
            const vec3& m = mountings[k].motion;
            o << prefix(frequency_hz) << "record " << k << " was taken at a mounting whose motion ("
              << m[0] << ", " << m[1] << ", " << m[2] << ")"
              << (mountings[k].label.empty() ? "" : " [" + mountings[k].label + "]")
              << " is not along a DUT axis; axis-by-axis needs every mounting to move the table "
                 "along ±x, ±y or ±z (use matrix-lsq for inclined positions)";
            throw analysis_error(o.str());
        }
        const record_amplitudes& a = amplitudes[k];
        const double x = std::abs(a.reference_accel) * mountings[k].motion[j];
        if (x == 0) continue;
        ++rows[j];
        const std::array<complex, 3> v = referred_phasors(a, mountings[k], header.nominal_sensitivity);
        for (int i = 0; i < 3; ++i) {
            const double w = weight(a, i);
            sxx[i][j] += w * x * x;
            sxy[i][j] += w * x * v[i];
        }
    }
    for (int j = 0; j < 3; ++j) {
        if (rows[j] > 0) continue;
        throw analysis_error(prefix(frequency_hz) + "no record excites DUT axis " + axis_names[j] +
                             " (no mounting moves the table along ±" + axis_names[j] +
                             " with reference motion): column " + axis_names[j] +
                             " of the sensitivity matrix (S_x" + axis_names[j] + ", S_y" +
                             axis_names[j] + ", S_z" + axis_names[j] + ") cannot be determined");
    }
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            out.sensitivity[i][j] = sxy[i][j] / sxx[i][j];
            if (!out.phase_determined) out.sensitivity[i][j].imag(0);
        }

    std::array<double, 3> chi2{0, 0, 0};
    double sum_sq = 0;
    int count = 0;
    for (std::size_t k = 0; k < amplitudes.size(); ++k) {
        const record_amplitudes& a = amplitudes[k];
        const int j = aligned_axis(mountings[k].motion);
        const double x = std::abs(a.reference_accel) * mountings[k].motion[j];
        if (x == 0) continue;
        const std::array<complex, 3> v = referred_phasors(a, mountings[k], header.nominal_sensitivity);
        for (int i = 0; i < 3; ++i) {
            const complex r = v[i] - x * out.sensitivity[i][j];
            chi2[i] += weight(a, i) * r.real() * r.real();
            sum_sq += r.real() * r.real() + (out.phase_determined ? r.imag() * r.imag() : 0.0);
            count += out.phase_determined ? 2 : 1;
        }
    }
    out.residual_rms = count > 0 ? std::sqrt(sum_sq / count) : 0;
    out.dof = rows[0] + rows[1] + rows[2] - 3;

    // Variance 1/Σw·x², scaled by the reduced chi-square of the output axis when there are
    // residual degrees of freedom: the weights come from within-record noise, the scaling lets
    // the scatter between repeats and mountings decide the level (see matrix-lsq). Without
    // residual freedom unit weights (noise-free data) give no covariance.
    out.has_covariance = true;
    for (int i = 0; i < 3; ++i) {
        if (out.dof <= 0 && !weighted[i]) out.has_covariance = false;
        const double scale = out.dof > 0 ? chi2[i] / out.dof : 1.0;
        for (int j = 0; j < 3; ++j) out.variance[3 * i + j] = scale / sxx[i][j];
    }
    if (!out.has_covariance) out.variance.fill(0);
}

struct axis_by_axis_updater::base {
    std::vector<record_amplitudes> amplitudes;
    std::vector<mounting> mountings;
    std::vector<int> column;  ///< the DUT axis each record's mounting moves along
    double nominal_sensitivity = 1;
    std::array<bool, 3> weighted{};
    std::array<std::array<double, 3>, 3> sxx{};
    std::array<std::array<complex, 3>, 3> sxy{};
    axis_by_axis_estimate estimate;
};

axis_by_axis_updater::axis_by_axis_updater() = default;
axis_by_axis_updater::~axis_by_axis_updater() = default;

std::size_t axis_by_axis_updater::records() const { return base_ ? base_->amplitudes.size() : 0; }

void axis_by_axis_updater::set_base(std::span<const record_amplitudes> amplitudes,
                                    std::span<const mounting> mountings,
                                    const record_set_header& header, double frequency_hz,
                                    axis_by_axis_estimate& out) {
    base_.reset();
    estimate_axis_by_axis(amplitudes, mountings, header, frequency_hz, out);  // throws if unusable
    auto b = std::make_unique<base>();
    b->amplitudes.assign(amplitudes.begin(), amplitudes.end());
    b->mountings.assign(mountings.begin(), mountings.end());
    b->nominal_sensitivity = header.nominal_sensitivity;
    b->weighted = noise_weighted_axes(amplitudes);
    b->estimate = out;
    // The same sums as estimate_axis_by_axis, kept (it leaves them on its stack).
    for (std::size_t k = 0; k < amplitudes.size(); ++k) {
        const int j = aligned_axis(mountings[k].motion);
        b->column.push_back(j);
        const record_amplitudes& a = amplitudes[k];
        const double x = std::abs(a.reference_accel) * mountings[k].motion[j];
        if (x == 0) continue;
        const std::array<complex, 3> v = referred_phasors(a, mountings[k], header.nominal_sensitivity);
        for (int i = 0; i < 3; ++i) {
            const double sg = phasor_sigma(a.dut_residual_rms[i], a.dut_samples);
            const double w = b->weighted[i] ? 1 / (sg * sg) : 1.0;
            b->sxx[i][j] += w * x * x;
            b->sxy[i][j] += w * x * v[i];
        }
    }
    base_ = std::move(b);
}

bool axis_by_axis_updater::update(std::size_t k, const record_amplitudes& changed,
                                  axis_by_axis_estimate& out) const {
    if (!base_ || k >= base_->amplitudes.size()) return false;
    const base& b = *base_;
    const record_amplitudes& old = b.amplitudes[k];
    // The weights, the phase determination and the row count must stay as the base's.
    if (changed.synchronized != old.synchronized || changed.dut_samples != old.dut_samples ||
        changed.dut_residual_rms != old.dut_residual_rms ||
        (std::abs(changed.reference_accel) > 0) != (std::abs(old.reference_accel) > 0))
        return false;
    const mounting& m = b.mountings[k];
    const int j = b.column[k];
    const double x_old = std::abs(old.reference_accel) * m.motion[j];
    const double x_new = std::abs(changed.reference_accel) * m.motion[j];
    if ((x_old == 0) != (x_new == 0)) return false;
    out = b.estimate;
    if (x_old == 0) return true;  // a record without reference motion takes no part in the fit
    const std::array<complex, 3> v_old = referred_phasors(old, m, b.nominal_sensitivity);
    const std::array<complex, 3> v_new = referred_phasors(changed, m, b.nominal_sensitivity);
    for (int i = 0; i < 3; ++i) {
        const double sg = phasor_sigma(old.dut_residual_rms[i], old.dut_samples);
        const double w = b.weighted[i] ? 1 / (sg * sg) : 1.0;
        const double sxx = b.sxx[i][j] + w * (x_new * x_new - x_old * x_old);
        const complex sxy = b.sxy[i][j] + w * (x_new * v_new[i] - x_old * v_old[i]);
        out.sensitivity[i][j] = sxy / sxx;
        if (!out.phase_determined) out.sensitivity[i][j].imag(0);
    }
    return true;
}

void estimate_for_host(std::span<const record_amplitudes> amplitudes,
                       std::span<const mounting> mountings, const record_set_header& header,
                       double frequency_hz, axis_by_axis_estimate& out) {
    thread_local axis_by_axis_updater updater;
    thread_local std::uint64_t updater_scope = 0;
    if (estimate_through_updater(updater, updater_scope, amplitudes, [&] {
            updater.set_base(amplitudes, mountings, header, frequency_hz, out);
        }, out))
        return;
    estimate_axis_by_axis(amplitudes, mountings, header, frequency_hz, out);
}

calibration_point to_calibration_point(const axis_by_axis_estimate& e) {
    point_estimate p;
    to_point_estimate(e, p);
    return triaxcal::to_calibration_point(p, e.frequency_hz);
}

}  // namespace triaxcal::methods

namespace triaxcal::methods {

void to_point_estimate(const axis_by_axis_estimate& e, point_estimate& out) {
    out = point_estimate{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            out.sensitivity[i][j] = e.sensitivity[i][j].real();
            out.quadrature[i][j] = e.sensitivity[i][j].imag();
            out.determined[i][j] = true;
        }
    out.phase_determined = e.phase_determined;
    out.residual_rms = e.residual_rms;
    out.condition_number = 1;  // each entry is a one-unknown fit
    out.records = e.records;
    out.dof = e.dof;
    out.has_covariance = e.has_covariance;
    if (e.has_covariance)
        for (int q = 0; q < 9; ++q) out.covariance[static_cast<std::size_t>(q * 12 + q)] = e.variance[q];
}

}  // namespace triaxcal::methods
