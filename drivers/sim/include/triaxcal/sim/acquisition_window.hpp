#pragma once
/// The interval an armed simulated acquisition covers, and the checks every simulated
/// acquiring instrument makes: a positive, finite duration at arm(); fetch() only after arm()
/// and not before the interval has passed on the bench clock.
#include <algorithm>
#include <cmath>
#include <string>

#include "triaxcal/error.hpp"

namespace triaxcal::sim {

class acquisition_window {
public:
    void arm(const std::string& role, double now, double duration_s) {
        if (!(duration_s > 0) || !std::isfinite(duration_s))
            throw instrument_error(role, "acquisition duration must be positive, got " +
                                             std::to_string(duration_s) + " s");
        t0_ = now;
        duration_s_ = duration_s;
        armed_ = true;
    }
    /// Checks and disarms; the interval is then [t0(), t0() + duration_s()).
    void take(const std::string& role, double now) {
        if (!armed_) throw instrument_error(role, "fetch() without arm()");
        const double end = t0_ + duration_s_;
        if (now < end - 1e-9 * std::max(1.0, std::abs(end)))
            throw instrument_error(role, "fetch() at t = " + std::to_string(now) +
                                             " s, before the acquisition ends at " +
                                             std::to_string(end) + " s");
        armed_ = false;
    }
    void disarm() { armed_ = false; }
    double t0() const { return t0_; }
    double duration_s() const { return duration_s_; }

private:
    bool armed_ = false;
    double t0_ = 0;
    double duration_s_ = 0;
};

}  // namespace triaxcal::sim
