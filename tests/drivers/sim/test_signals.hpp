#pragma once
// Amplitude helpers written independently of the SDK's signal code, so these tests check the
// model and nothing else.
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace triaxcal::sim::testing {

using cplx = std::complex<double>;

/// (2/N)·Σ y_k·e^{−jωt_k}: the phasor A of y = Re(A·e^{jωt}), exact (to rounding) for a uniform
/// record of an integer number of periods of every component (discrete orthogonality).
inline cplx phasor(const std::vector<double>& t, const std::vector<double>& y, double f_hz) {
    const double w = 2 * std::numbers::pi * f_hz;
    cplx s = 0;
    for (std::size_t k = 0; k < t.size(); ++k) s += y[k] * std::polar(1.0, -w * t[k]);
    return 2.0 * s / static_cast<double>(t.size());
}

inline double mean(const std::vector<double>& y) {
    double s = 0;
    for (double v : y) s += v;
    return s / static_cast<double>(y.size());
}

inline double rms_about_mean(const std::vector<double>& y) {
    const double m = mean(y);
    double s = 0;
    for (double v : y) s += (v - m) * (v - m);
    return std::sqrt(s / static_cast<double>(y.size()));
}

/// Least-squares fit of y ≈ Re(A·e^{jω(t − t[0])}) + c at a given frequency (any record length).
struct fit3 {
    cplx amplitude;  ///< phase origin t[0]
    double offset = 0;
    double residual_rms = 0;
};

inline fit3 fit_sine(const std::vector<double>& t, const std::vector<double>& y, double f_hz) {
    const double w = 2 * std::numbers::pi * f_hz;
    std::array<std::array<double, 4>, 3> m{};  // normal equations [G | b]
    for (std::size_t k = 0; k < t.size(); ++k) {
        const std::array<double, 3> b{std::cos(w * (t[k] - t[0])), -std::sin(w * (t[k] - t[0])),
                                      1.0};
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) m[i][j] += b[i] * b[j];
            m[i][3] += b[i] * y[k];
        }
    }
    for (int p = 0; p < 3; ++p)  // Gauss–Jordan; G is symmetric positive definite
        for (int i = 0; i < 3; ++i) {
            if (i == p) continue;
            const double r = m[i][p] / m[p][p];
            for (int j = p; j < 4; ++j) m[i][j] -= r * m[p][j];
        }
    fit3 f;
    f.amplitude = cplx(m[0][3] / m[0][0], m[1][3] / m[1][1]);
    f.offset = m[2][3] / m[2][2];
    double s = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
        const double e =
            y[k] - (std::real(f.amplitude * std::polar(1.0, w * (t[k] - t[0]))) + f.offset);
        s += e * e;
    }
    f.residual_rms = std::sqrt(s / static_cast<double>(t.size()));
    return f;
}

}  // namespace triaxcal::sim::testing
