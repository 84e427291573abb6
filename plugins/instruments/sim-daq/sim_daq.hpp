#pragma once
/// sim-daq: the simulated DAQ. Samples the reference channel of the bench's sim::world on its
/// clock (bench time) through an ideal converter; analog DUTs and synchronized DUTs use its
/// clock and converter through the same world.
#include <memory>
#include <string>

#include "triaxcal/instrument.hpp"
#include "triaxcal/sim/acquisition_window.hpp"
#include "triaxcal/sim/world.hpp"

namespace triaxcal::instruments {

class sim_daq final : public daq {
public:
    static constexpr const char* version = "1.0.0";
    /// Reads sample_rate_hz, bits, range_v, scale_v_per_mps, fail_on_block; attaches to the bench's world.
    explicit sim_daq(const instrument_context& c);
    ~sim_daq() override;
    std::string identity() const override;
    /// Becomes the bench's DAQ (one per bench); checks the settings.
    void open() override;
    void close() noexcept override;
    double sample_rate_hz() const override { return settings_.sample_rate_hz; }
    /// Notes now() as t0 and the duration.
    void arm(double duration_s) override;
    /// t_k = t0 + k/fs for k < round(duration·fs) and the reference in m/s. Throws
    /// instrument_error if not armed or called before the duration has passed; warns when
    /// samples were clipped at the range.
    daq_block fetch() override;
    const std::shared_ptr<sim::world>& world() const { return world_; }

private:
    std::string role_;
    host_services* host_;
    sim::daq_settings settings_;
    std::shared_ptr<sim::world> world_;
    bool open_ = false;
    sim::acquisition_window window_;
    long fail_on_block_ = 0;  ///< fault injection: the n-th fetch fails (0 = never)
    long blocks_ = 0;
};

}  // namespace triaxcal::instruments
