#include "sim_vibrometer.hpp"

#include <sstream>

namespace triaxcal::instruments {

sim_vibrometer::sim_vibrometer(const instrument_context& c)
    : role_(c.role.empty() ? "reference" : c.role), seed_(sim::stream_seed(c.seed, role_)) {
    settings_.noise_rms_mps = c.settings.number("noise_rms_mps");
    world_ = sim::world::attach(c.bench_id);
}

sim_vibrometer::~sim_vibrometer() { close(); }

std::string sim_vibrometer::identity() const {
    std::ostringstream o;
    o << "triaxcal simulated laser Doppler vibrometer sim-vibrometer " << version << " (bench "
      << world_->bench_id() << "; velocity along bench X, noise " << settings_.noise_rms_mps
      << " m/s rms)";
    return o.str();
}

void sim_vibrometer::open() {
    if (open_) return;
    world_->attach_vibrometer(settings_, seed_, role_);
    open_ = true;
}

void sim_vibrometer::close() noexcept {
    if (!open_) return;
    world_->detach_vibrometer();
    open_ = false;
}

}  // namespace triaxcal::instruments
