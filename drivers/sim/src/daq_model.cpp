#include "triaxcal/sim/daq_model.hpp"

#include <cmath>

#include "triaxcal/error.hpp"

namespace triaxcal::sim {

double daq_settings::step_v() const { return 2 * range_v / std::ldexp(1.0, bits); }

void check(const daq_settings& s, const std::string& name) {
    if (!(s.sample_rate_hz > 0) || !std::isfinite(s.sample_rate_hz))
        throw instrument_error(
            name, "sample_rate_hz must be positive, got " + std::to_string(s.sample_rate_hz));
    if (s.bits < 2 || s.bits > 32)
        throw instrument_error(name, "bits must be in [2, 32], got " + std::to_string(s.bits));
    if (!(s.range_v > 0) || !std::isfinite(s.range_v))
        throw instrument_error(name, "range_v must be positive, got " + std::to_string(s.range_v));
    if (!(s.scale_v_per_mps > 0) || !std::isfinite(s.scale_v_per_mps))
        throw instrument_error(
            name, "scale_v_per_mps must be positive, got " + std::to_string(s.scale_v_per_mps));
}

std::size_t sample_count(double duration_s, double rate_hz) {
    if (!(duration_s > 0)) return 0;
    return static_cast<std::size_t>(std::llround(duration_s * rate_hz));
}

std::vector<double> sample_times(double t0, double duration_s, double rate_hz) {
    std::vector<double> t(sample_count(duration_s, rate_hz));
    for (std::size_t k = 0; k < t.size(); ++k) t[k] = t0 + static_cast<double>(k) / rate_hz;
    return t;
}

double quantize(double v, double step) { return step > 0 ? step * std::round(v / step) : v; }

adc::adc(const daq_settings& s)
    : step_(s.step_v()),
      lowest_code_(-std::ldexp(1.0, s.bits - 1)),
      highest_code_(std::ldexp(1.0, s.bits - 1) - 1) {}

double adc::convert(double volts) {
    double code = std::round(volts / step_);
    if (code < lowest_code_) {
        code = lowest_code_;
        ++clipped_;
    } else if (code > highest_code_) {
        code = highest_code_;
        ++clipped_;
    }
    return code * step_;
}

}  // namespace triaxcal::sim
