// The one-record updater of matrix-lsq's estimator (matrix_lsq_updater) and the estimator as
// method::estimate runs it for the host, which uses the updater while the host perturbs one
// record at a time.
#include <cstdint>
#include <memory>
#include <vector>

#include "matrix_lsq_core.hpp"
#include "matrix_lsq_normals.hpp"

namespace triaxcal::methods {

using namespace lsq_internal;

struct matrix_lsq_updater::base {
    design_setup setup;
    bool static_fit = false;  ///< the base has a static fit to update
    std::vector<record_amplitudes> amplitudes;
    std::vector<mounting> mountings;
    matrix_lsq_estimate estimate;
    std::array<axis_normals, 3> normals{};
    std::array<static_normals, 3> statics{};
    // Per output axis, the base solution p and its residual r = b − N·p of each system.
    std::array<Vector4d, 3> joint_p{}, joint_r{}, static_p{}, static_r{};
    std::array<Vector3d, 3> quad_p{}, quad_r{};
};

matrix_lsq_updater::matrix_lsq_updater() = default;
matrix_lsq_updater::~matrix_lsq_updater() = default;

std::size_t matrix_lsq_updater::records() const { return base_ ? base_->amplitudes.size() : 0; }

void matrix_lsq_updater::set_base(std::span<const record_amplitudes> amplitudes,
                                  std::span<const mounting> mountings,
                                  const record_set_header& header, double frequency_hz,
                                  const matrix_lsq_options& options, matrix_lsq_estimate& out) {
    base_.reset();
    estimate_matrix_lsq(amplitudes, mountings, header, frequency_hz, options, out,
                        lsq_detail::values);
    auto b = std::make_unique<base>();
    design_setup& s = b->setup;
    s.pooled = header.dc_response && options.model == lsq_model::pooled;
    s.phase_determined = out.phase_determined;
    s.g = header.gravity_mps2;
    s.nominal_sensitivity = header.nominal_sensitivity;
    s.weighted = noise_weighted_axes(amplitudes);
    s.static_columns = out.static_columns;
    b->static_fit = out.static_fit == static_status::fitted ||
                    out.static_fit == static_status::columns_missing;
    b->amplitudes.assign(amplitudes.begin(), amplitudes.end());
    b->mountings.assign(mountings.begin(), mountings.end());
    b->estimate = out;
    for (std::size_t k = 0; k < amplitudes.size(); ++k) {
        add_record_terms(amplitudes[k], mountings[k], s, 1.0, b->normals);
        if (b->static_fit) add_static_terms(amplitudes[k], mountings[k], s, 1.0, b->statics);
    }
    for (int i = 0; i < 3; ++i) {
        const axis_normals& n = b->normals[i];
        for (int j = 0; j < 3; ++j) {
            b->joint_p[i](j) = out.sensitivity[i][j].real();
            b->quad_p[i](j) = out.sensitivity[i][j].imag();
            b->static_p[i](j) = s.static_columns[j] ? out.static_sensitivity[i][j] : 0.0;
        }
        b->joint_p[i](3) = s.pooled ? out.offset[i] : 0.0;
        b->static_p[i](3) = out.static_offset[i];
        b->joint_r[i] = n.in_phase_rhs - n.in_phase * b->joint_p[i];
        const Matrix3d quadrature = s.pooled ? n.quadrature : n.in_phase.topLeftCorner<3, 3>();
        b->quad_r[i] = n.quadrature_rhs - quadrature * b->quad_p[i];
        if (b->static_fit)
            b->static_r[i] = b->statics[i].b - pinned(b->statics[i].n, s) * b->static_p[i];
    }
    base_ = std::move(b);
}

bool matrix_lsq_updater::update(std::size_t k, const record_amplitudes& changed,
                                matrix_lsq_estimate& out) const {
    if (!base_ || k >= base_->amplitudes.size()) return false;
    const base& b = *base_;
    const design_setup& s = b.setup;
    const record_amplitudes& old = b.amplitudes[k];
    const mounting& m = b.mountings[k];
    // The weights, the quadrature fit and the AC row count must stay as the base's.
    if (changed.synchronized != old.synchronized || changed.dut_samples != old.dut_samples ||
        changed.dut_residual_rms != old.dut_residual_rms ||
        (std::abs(changed.reference_accel) > 0) != (std::abs(old.reference_accel) > 0))
        return false;

    // Record k's new terms minus its old ones; every other record's cancel exactly.
    std::array<axis_normals, 3> d{};
    add_record_terms(changed, m, s, 1.0, d);
    add_record_terms(old, m, s, -1.0, d);
    std::array<Vector4d, 3> joint;
    std::array<Vector3d, 3> quad;
    for (int i = 0; i < 3; ++i) {
        const axis_normals& n = b.normals[i];
        const axis_normals& dn = d[i];
        if (s.pooled) {
            normal_solver<4> joint_solver;
            if (!joint_solver.factor(n.in_phase + dn.in_phase, with_inverse::no)) return false;
            joint[i] = b.joint_p[i] + joint_solver.solve(b.joint_r[i] + dn.in_phase_rhs -
                                                         dn.in_phase * b.joint_p[i]);
            if (s.phase_determined) {
                normal_solver<3> quad_solver;
                if (!quad_solver.factor(n.quadrature + dn.quadrature, with_inverse::no))
                    return false;
                quad[i] = b.quad_p[i] + quad_solver.solve(b.quad_r[i] + dn.quadrature_rhs -
                                                          dn.quadrature * b.quad_p[i]);
            }
            continue;
        }
        const Matrix3d dn_ac = dn.in_phase.topLeftCorner<3, 3>();
        normal_solver<3> ac;
        if (!ac.factor(n.in_phase.topLeftCorner<3, 3>() + dn_ac, with_inverse::no)) return false;
        const Vector3d p = b.joint_p[i].head<3>();
        joint[i] << p + ac.solve(b.joint_r[i].head<3>() + dn.in_phase_rhs.head<3>() - dn_ac * p), 0;
        if (s.phase_determined)
            quad[i] = b.quad_p[i] +
                      ac.solve(b.quad_r[i] + dn.quadrature_rhs - dn_ac * b.quad_p[i]);
    }
    std::array<Vector4d, 3> fit;
    if (b.static_fit) {
        std::array<static_normals, 3> ds{};
        add_static_terms(changed, m, s, 1.0, ds);
        add_static_terms(old, m, s, -1.0, ds);
        for (int i = 0; i < 3; ++i) {
            normal_solver<4> static_solver;
            // The pinned rows have no record terms: pinning the sum pins the updated matrix.
            if (!static_solver.factor(pinned(b.statics[i].n + ds[i].n, s), with_inverse::no))
                return false;
            fit[i] = b.static_p[i] + static_solver.solve(b.static_r[i] + ds[i].b -
                                                         ds[i].n * b.static_p[i]);
        }
    }

    out = b.estimate;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            out.sensitivity[i][j] = complex(joint[i](j), s.phase_determined ? quad[i](j) : 0.0);
            if (b.static_fit)
                out.static_sensitivity[i][j] = s.static_columns[j] ? fit[i](j) : 0.0;
        }
        if (s.pooled) out.offset[i] = joint[i](3);
        if (b.static_fit) out.static_offset[i] = fit[i](3);
    }
    return true;
}

void estimate_for_host(std::span<const record_amplitudes> amplitudes,
                       std::span<const mounting> mountings, const record_set_header& header,
                       double frequency_hz, const matrix_lsq_options& options,
                       matrix_lsq_estimate& out) {
    if (estimating_for_results()) {   // the default analyze(): residuals and covariances too
        estimate_matrix_lsq(amplitudes, mountings, header, frequency_hz, options, out, lsq_detail::full);
        return;
    }
    thread_local matrix_lsq_updater updater;
    thread_local std::uint64_t updater_scope = 0;
    if (estimate_through_updater(updater, updater_scope, amplitudes, [&] {
            updater.set_base(amplitudes, mountings, header, frequency_hz, options, out);
        }, out))
        return;
    estimate_matrix_lsq(amplitudes, mountings, header, frequency_hz, options, out,
                        lsq_detail::values);
}

}  // namespace triaxcal::methods
