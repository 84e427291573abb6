#pragma once
/// sim-dut: reads a simulated DUT (dut.yaml with a `simulation:` section) at its actual mounting
/// on the bench's sim::world: on the DAQ's clock when synchronized, on its own otherwise.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "triaxcal/instrument.hpp"
#include "triaxcal/sim/dut_model.hpp"
#include "triaxcal/sim/acquisition_window.hpp"
#include "triaxcal/sim/world.hpp"

namespace triaxcal::instruments {

class sim_dut final : public dut_reader {
public:
    static constexpr const char* version = "1.0.0";
    /// Keeps a copy of the DUT description and attaches to the bench's world.
    explicit sim_dut(const instrument_context& c);
    std::string identity() const override;
    /// Throws instrument_error if there is no DUT description or it has no simulation section
    /// (not a simulated DUT), or the simulation is inconsistent (see sim::dut_model).
    void open() override;
    void close() noexcept override;
    /// Notes now() as t0 and the duration.
    void arm(double duration_s) override;
    /// The DUT block; throws instrument_error if not armed or before the duration has passed.
    /// Warns when an analog output was clipped by the DAQ.
    dut_block fetch() override;
    const std::shared_ptr<sim::world>& world() const { return world_; }

private:
    std::string role_;
    host_services* host_;
    std::optional<dut_description> description_;
    std::uint64_t seed_;
    std::shared_ptr<sim::world> world_;
    std::optional<sim::dut_model> model_;
    sim::acquisition_window window_;
};

}  // namespace triaxcal::instruments
