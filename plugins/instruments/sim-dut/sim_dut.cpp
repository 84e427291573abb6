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
    armed_ = false;
    model_.reset();
}

void sim_dut::arm(double duration_s) {
    if (!model_) throw instrument_error(role_, "arm() before open()");
    if (!(duration_s > 0) || !std::isfinite(duration_s))
        throw instrument_error(role_, "acquisition duration must be positive, got " +
                                          std::to_string(duration_s) + " s");
    t0_ = host_->now();
    duration_s_ = duration_s;
    armed_ = true;
}

dut_block sim_dut::fetch() {
    if (!armed_) throw instrument_error(role_, "fetch() without arm()");
    const double end = t0_ + duration_s_;
    const double now = host_->now();
    if (now < end - 1e-9 * std::max(1.0, std::abs(end)))
        throw instrument_error(role_, "fetch() at t = " + std::to_string(now) +
                                          " s, before the acquisition ends at " +
                                          std::to_string(end) + " s");
    armed_ = false;
    sim::dut_acquisition a = model_->acquire(*world_, t0_, duration_s_);
    if (a.clipped > 0)
        host_->log_warning(role_ + ": " + std::to_string(a.clipped) +
                           " DUT values clipped at the DAQ's input range");
    return std::move(a.block);
}

}  // namespace triaxcal::instruments
