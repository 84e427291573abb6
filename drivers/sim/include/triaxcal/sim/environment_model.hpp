#pragma once
/// The simulated laboratory's air: temperature drifting linearly from its start value, relative
/// humidity constant, each read with white measurement noise. Shared by the sim-environment
/// plugin and the bench emulator, so both report the same room for one seed.
#include "triaxcal/abi.hpp"
#include "triaxcal/sim/random.hpp"

namespace triaxcal::sim {

struct environment_settings {
    double temperature_c = 23.0;       ///< at bench time 0
    double drift_c_per_hour = 0.0;
    double temperature_noise_c = 0.0;  ///< rms of the sensor reading
    double humidity_percent = 45.0;
    double humidity_noise_percent = 0.0;
};

struct environment_sample {
    double temperature_c = 0;
    double humidity_percent = 0;
};

class TRIAXCAL_API environment_model {
public:
    environment_model(const environment_settings& s, random_stream noise) : s_(s), noise_(noise) {}
    /// The reading at bench time `t_s` (draws the noise of one reading).
    environment_sample read(double t_s);

private:
    environment_settings s_;
    random_stream noise_;
};

}  // namespace triaxcal::sim
