#include "sim_daq.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "triaxcal/error.hpp"

namespace triaxcal::instruments {

sim_daq::sim_daq(const instrument_context& c)
    : role_(c.role.empty() ? "daq" : c.role), host_(c.host) {
    if (!host_) throw instrument_error(role_, "sim-daq needs host services (bench clock)");
    settings_.sample_rate_hz = c.settings.number("sample_rate_hz");
    settings_.bits = static_cast<int>(c.settings.number("bits"));
    settings_.range_v = c.settings.number("range_v");
    settings_.scale_v_per_mps = c.settings.number("scale_v_per_mps");
    fail_on_block_ = static_cast<long>(c.settings.number_or("fail_on_block", 0));
    world_ = sim::world::attach(c.bench_id);
}

sim_daq::~sim_daq() { close(); }

std::string sim_daq::identity() const {
    std::ostringstream o;
    o << "triaxcal simulated DAQ sim-daq " << version << " (bench " << world_->bench_id() << "; "
      << settings_.sample_rate_hz << " Hz, " << settings_.bits << " bit, +-" << settings_.range_v
      << " V, reference " << settings_.scale_v_per_mps << " V per m/s)";
    return o.str();
}

void sim_daq::open() {
    if (open_) return;
    world_->attach_daq(settings_, role_);
    open_ = true;
}

void sim_daq::close() noexcept {
    window_.disarm();
    if (!open_) return;
    world_->detach_daq();
    open_ = false;
}

void sim_daq::arm(double duration_s) {
    if (!open_) throw instrument_error(role_, "arm() before open()");
    window_.arm(role_, host_->now(), duration_s);
}

daq_block sim_daq::fetch() {
    window_.take(role_, host_->now());
    if (fail_on_block_ > 0 && ++blocks_ == fail_on_block_)
        throw instrument_error(role_, "simulated FIFO overrun on block " + std::to_string(blocks_) +
                                          " (fault injected by fail_on_block)");
    sim::reference_acquisition r = world_->acquire_reference(window_.t0(), window_.duration_s(), role_);
    if (r.clipped > 0)
        host_->log_warning(role_ + ": " + std::to_string(r.clipped) + " of " +
                           std::to_string(r.block.t.size()) +
                           " reference samples clipped at the +-" +
                           std::to_string(settings_.range_v) + " V range");
    return std::move(r.block);
}

}  // namespace triaxcal::instruments
