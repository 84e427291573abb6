#pragma once
/// sim-positioner: a simulated operator. Mounts the DUT as asked, off by three small rotation
/// angles drawn uniform in ±angle_tolerance_deg, and records the actual mounting in the bench's
/// sim::world, where the sim-dut reads it.
#include <memory>
#include <string>

#include "triaxcal/instrument.hpp"
#include "triaxcal/sim/random.hpp"
#include "triaxcal/sim/world.hpp"

namespace triaxcal::instruments {

class sim_positioner final : public positioner {
public:
    static constexpr const char* version = "1.0.0";
    /// Reads angle_tolerance_deg and attaches to the bench's world.
    explicit sim_positioner(const instrument_context& c);
    std::string identity() const override;
    void open() override {}
    void close() noexcept override {}
    /// Refuses (instrument_error) while the table moves; prompts with the instruction; then
    /// sets the world's actual mounting to rotated(nominal, angles).
    void mount(const mounting& nominal, const std::string& instruction) override;
    const std::shared_ptr<sim::world>& world() const { return world_; }

private:
    std::string role_;
    host_services* host_;
    double tolerance_rad_;
    double tolerance_deg_;
    sim::random_stream angles_;
    std::shared_ptr<sim::world> world_;
};

}  // namespace triaxcal::instruments
