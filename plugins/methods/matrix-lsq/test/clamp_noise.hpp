#pragma once
/// Test-only: the standard deviations matrix-lsq should give on the four clamp positions of the
/// paper (θ, α = 45°, 135°, 225°, 315°) with equal weights, from the DUT noise alone.
#include <cmath>
#include <numbers>

#include "triaxcal/geometry.hpp"

namespace triaxcal::methods {

/// With equal weights the normal matrix decouples (Σ sinα = Σ cosα = Σ sinα·cosα = 0):
///  - Re S_ix, Re S_iy: AC lever cosθ·sinα and DC lever g·sinθ·sinα (≈ 4 m/s²) over the four
///    positions: u = 1/√(2cos²θ/σ_AC² + 2g²sin²θ/σ_DC²);
///  - Re S_iz: the DC rows cannot help (u_z = cosθ at every position, collinear with q_i), so
///    u = σ_AC/(2·sinθ); q_i: u = σ_DC/(2·√(1−ρ²)), ρ = −g·cosθ/√(sin²θ/2 + g²cos²θ) the
///    S_iz–q_i correlation;
///  - Im S_ij (AC rows only): σ_AC/(√2·cosθ) for j = x, y and σ_AC/(2·sinθ) for j = z.
/// σ_AC = σ·√(2/N) for each quadrature of a phasor fitted to N samples, σ_DC = σ/√N for a mean.
struct clamp_noise {
    double re_xy, re_z, im_xy, im_z, q, rho;
    clamp_noise(double sigma, double samples, double accel = 1.0, double theta_deg = 35,
                double g = standard_gravity) {
        const double t = theta_deg * std::numbers::pi / 180, c = std::cos(t), s = std::sin(t);
        const double s_ac = sigma * std::sqrt(2 / samples) / accel, s_dc = sigma / std::sqrt(samples);
        rho = -g * c / std::sqrt(s * s * (s_dc * s_dc) / (s_ac * s_ac) + g * g * c * c);
        re_xy = 1 / std::sqrt(2 * c * c / (s_ac * s_ac) + 2 * g * g * s * s / (s_dc * s_dc));
        re_z = s_ac / (2 * s);
        im_xy = s_ac / (std::sqrt(2.0) * c);
        im_z = re_z;
        q = s_dc / (2 * std::sqrt(1 - rho * rho));
    }
};

}  // namespace triaxcal::methods
