#include "triaxcal/sim/environment_model.hpp"

#include <algorithm>

namespace triaxcal::sim {

environment_sample environment_model::read(double t_s) {
    environment_sample e;
    e.temperature_c = s_.temperature_c + s_.drift_c_per_hour * t_s / 3600.0 +
                      s_.temperature_noise_c * noise_.gaussian();
    e.humidity_percent = std::clamp(s_.humidity_percent + s_.humidity_noise_percent * noise_.gaussian(), 0.0, 100.0);
    return e;
}

}  // namespace triaxcal::sim
