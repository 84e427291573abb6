#include "sim_dut.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "triaxcal/error.hpp"

namespace triaxcal::instruments {

sim_dut::sim_dut(const instrument_context& c)
    : role_(c.role.empty() ? "dut" : c.role),
      host_(c.host),
      seed_(sim::stream_seed(c.seed, role_)) {
    if (!host_) throw instrument_error(role_, "sim-dut needs host services (bench clock)");
    if (c.dut) description_ = *c.dut;
    world_ = sim::world::attach(c.bench_id);
}

std::string sim_dut::identity() const {
    std::ostringstream o;
    o << "triaxcal simulated DUT reader sim-dut " << version << " (bench " << world_->bench_id();
    if (description_) {
        o << "; " << description_->id << ", " << description_->model << ", "
          << (description_->output == output_kind::analog ? "analog via the DAQ" : "digital");
        if (description_->simulation && !description_->simulation->synchronized)
            o << ", own clock at " << description_->sample_rate_hz << " Hz";
    }
    o << ")";
    return o.str();
}

void sim_dut::open() {
    if (model_) return;
    if (!description_) throw instrument_error(role_, "sim-dut was given no DUT description");
    model_.emplace(*description_, seed_, role_);
}

void sim_dut::close() noexcept {
    window_.disarm();
    model_.reset();
}

void sim_dut::arm(double duration_s) {
    if (!model_) throw instrument_error(role_, "arm() before open()");
    window_.arm(role_, host_->now(), duration_s);
}

dut_block sim_dut::fetch() {
    window_.take(role_, host_->now());
    sim::dut_acquisition a = model_->acquire(*world_, window_.t0(), window_.duration_s());
    if (a.clipped > 0)
        host_->log_warning(role_ + ": " + std::to_string(a.clipped) +
                           " DUT values clipped at the DAQ's input range");
    return std::move(a.block);
}

}  // namespace triaxcal::instruments
