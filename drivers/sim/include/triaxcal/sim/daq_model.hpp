#pragma once
/// The simulated DAQ: one sample clock on bench time and an ideal bipolar converter.
#include <cstddef>
#include <string>
#include <vector>

#include "triaxcal/abi.hpp"

namespace triaxcal::sim {

struct TRIAXCAL_API daq_settings {
    double sample_rate_hz = 1000;
    int bits = 24;
    double range_v = 10;         ///< input range ±range_v
    double scale_v_per_mps = 1;  ///< vibrometer output on the reference channel, V per m/s
    /// Quantization step of the analog channels, 2·range_v/2^bits.
    double step_v() const;
};

/// Throws instrument_error naming `name` unless the rate, range and scale are positive and
/// bits is in [2, 32].
TRIAXCAL_API void check(const daq_settings& s, const std::string& name);

/// Samples in an acquisition of `duration_s` at `rate_hz`: round(duration·rate).
TRIAXCAL_API std::size_t sample_count(double duration_s, double rate_hz);
/// t_k = t0 + k/rate for k < sample_count(duration, rate): the one formula the DAQ and every
/// synchronized DUT use, so their time bases are bit-identical.
TRIAXCAL_API std::vector<double> sample_times(double t0, double duration_s, double rate_hz);

/// Round `v` to the nearest multiple of `step` (unchanged when step is 0).
TRIAXCAL_API double quantize(double v, double step);

/// An ideal converter over ±range_v: the nearest code in [−2^(bits−1), 2^(bits−1) − 1] times
/// the step, so an input beyond the range is clipped to the end codes (and counted).
class TRIAXCAL_API adc {
public:
    explicit adc(const daq_settings& s);
    double step() const { return step_; }
    double convert(double volts);
    /// Samples clipped since construction.
    std::size_t clipped() const { return clipped_; }

private:
    double step_;
    double lowest_code_;
    double highest_code_;
    std::size_t clipped_ = 0;
};

}  // namespace triaxcal::sim
