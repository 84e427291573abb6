#include "sine_basis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "triaxcal/error.hpp"

namespace triaxcal::signal_detail {

namespace {
/// Phase error allowed when a block is treated as uniform: far below the 1e-10 accuracy target.
constexpr double grid_phase_tolerance_rad = 1e-12;
/// Time values of an exactly uniform grid carry their own rounding (a few ulp of |t|); a block
/// that deviates by no more than this is uniform to the precision of its representation.
constexpr double representation_ulps = 4.0;
constexpr double eps = std::numeric_limits<double>::epsilon();
}  // namespace

sine_basis::sine_basis(std::span<const double> t, double omega)
    : t_(t), n_(t.size()), omega_(omega) {
    if (n_ == 0) return;
    t0_ = t.front();
    dt_ = n_ > 1 ? (t.back() - t.front()) / static_cast<double>(n_ - 1) : 0.0;
    tc_ = 0.5 * (t.front() + t.back());
    grid_tolerance_ = grid_phase_tolerance_rad / omega_;
    init_recurrence();
}

sine_basis::sine_basis(double t0, double dt, std::size_t n, double omega, double centre)
    : n_(n), omega_(omega), t0_(t0), dt_(dt), tc_(centre) {
    init_recurrence();
}

void sine_basis::init_recurrence() {
    for (std::size_t j = 0; j < lanes; ++j) {
        const double a = omega_ * static_cast<double>(j) * dt_;
        lane_c_[j] = std::cos(a);
        lane_s_[j] = std::sin(a);
    }
    const double a = omega_ * static_cast<double>(lanes) * dt_;
    step_c_ = std::cos(a);
    step_s_ = std::sin(a);
}

bool sine_basis::on_grid(std::size_t k0, std::size_t len) const {
    if (!std::isfinite(dt_)) return false;
    const double first = t_[k0];
    const double scale = std::max(std::abs(first), std::abs(t_[k0 + len - 1]));
    const double tol = std::max(grid_tolerance_, representation_ulps * eps * scale);
    bool off = false;
    for (std::size_t j = 0; j < len; ++j) {
        const double d = t_[k0 + j] - (first + static_cast<double>(j) * dt_);
        off |= !(std::abs(d) <= tol);  // written so that a NaN counts as off the grid
    }
    return !off;
}

void sine_basis::block(std::size_t k0, std::size_t len, double* c, double* s, double* tau) const {
    const bool measured = !t_.empty();
    if (tau != nullptr) {
        for (std::size_t j = 0; j < len; ++j) tau[j] = time(k0 + j) - tc_;
    }
    if (measured && !on_grid(k0, len)) {
        for (std::size_t j = 0; j < len; ++j) {
            const double a = omega_ * (t_[k0 + j] - tc_);
            c[j] = std::cos(a);
            s[j] = std::sin(a);
        }
        return;
    }
    // Seed every lane from one direct evaluation at the block start, then rotate each lane by
    // e^{jω·lanes·dt}; the lanes are independent, so the loop vectorises.
    const double a0 = omega_ * (time(k0) - tc_);
    const double c0 = std::cos(a0), s0 = std::sin(a0);
    std::array<double, lanes> zc{}, zs{};
    for (std::size_t j = 0; j < lanes; ++j) {
        zc[j] = c0 * lane_c_[j] - s0 * lane_s_[j];
        zs[j] = c0 * lane_s_[j] + s0 * lane_c_[j];
    }
    std::size_t k = 0;
    for (; k + lanes <= len; k += lanes) {
        for (std::size_t j = 0; j < lanes; ++j) {
            c[k + j] = zc[j];
            s[k + j] = zs[j];
            const double nc = zc[j] * step_c_ - zs[j] * step_s_;
            zs[j] = zc[j] * step_s_ + zs[j] * step_c_;
            zc[j] = nc;
        }
    }
    for (std::size_t j = 0; k + j < len; ++j) {
        c[k + j] = zc[j];
        s[k + j] = zs[j];
    }
}

std::complex<double> to_time_origin(std::complex<double> b, double omega, double centre) {
    const double hi = omega * centre;
    const double lo = std::fma(omega, centre, -hi);
    return b * std::polar(1.0, -hi) * std::polar(1.0, -lo);
}

void check_frequency(const char* what, double frequency_hz) {
    if (!(std::isfinite(frequency_hz) && frequency_hz > 0)) {
        std::ostringstream o;
        o << what << ": frequency must be finite and positive, got " << frequency_hz << " Hz";
        throw analysis_error(o.str());
    }
}

void check_sizes(const char* what, std::size_t t_size, std::size_t y_size, std::size_t min_samples,
                 const std::string& channel) {
    std::ostringstream o;
    if (t_size != y_size) {
        o << what << ": " << channel << " has " << y_size << " samples but the time base has "
          << t_size;
        throw analysis_error(o.str());
    }
    if (y_size < min_samples) {
        o << what << ": needs at least " << min_samples << " samples, got " << y_size;
        throw analysis_error(o.str());
    }
}

void throw_non_finite(const char* what, std::span<const double> t, std::span<const double> y,
                      const std::string& channel) {
    std::ostringstream o;
    o << what << ": ";
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (!std::isfinite(t[k])) {
            o << "time base sample " << k << " is not finite (" << t[k] << ")";
            throw analysis_error(o.str());
        }
    }
    for (std::size_t k = 0; k < y.size(); ++k) {
        if (!std::isfinite(y[k])) {
            o << channel << " sample " << k << " is not finite (" << y[k] << ")";
            throw analysis_error(o.str());
        }
    }
    o << "sums overflowed (values too large to fit; rescale the data)";
    throw analysis_error(o.str());
}

}  // namespace triaxcal::signal_detail
