#include "sim_positioner.hpp"

#include <numbers>
#include <sstream>

#include "triaxcal/error.hpp"

namespace triaxcal::instruments {

sim_positioner::sim_positioner(const instrument_context& c)
    : role_(c.role.empty() ? "positioner" : c.role),
      host_(c.host),
      tolerance_rad_(c.settings.number("angle_tolerance_deg") * std::numbers::pi / 180.0),
      tolerance_deg_(c.settings.number("angle_tolerance_deg")),
      angles_(c.seed, role_) {
    if (!host_) throw instrument_error(role_, "sim-positioner needs host services (operator)");
    world_ = sim::world::attach(c.bench_id);
}

std::string sim_positioner::identity() const {
    std::ostringstream o;
    o << "triaxcal simulated operator sim-positioner " << version << " (bench "
      << world_->bench_id() << "; mounting error uniform in +-" << tolerance_deg_
      << " deg about each DUT axis)";
    return o.str();
}

void sim_positioner::mount(const mounting& nominal, const std::string& instruction) {
    if (!world_->at_rest(host_->now()))
        throw instrument_error(role_, "cannot mount \"" + nominal.label +
                                          "\": the table is moving (ramp it down first)");
    host_->prompt(instruction.empty() ? "Mount the DUT: " + nominal.label : instruction);
    vec3 angles{};
    for (double& a : angles) a = tolerance_rad_ * (2.0 * angles_.uniform() - 1.0);
    world_->set_mounting(nominal, rotated(nominal, angles));
}

}  // namespace triaxcal::instruments
