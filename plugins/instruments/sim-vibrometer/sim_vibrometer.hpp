#pragma once
/// sim-vibrometer: the simulated laser vibrometer. Puts the table velocity along bench X plus
/// white noise on the reference channel of the bench's sim::world, where the sim-daq reads it.
#include <cstdint>
#include <memory>
#include <string>

#include "triaxcal/instrument.hpp"
#include "triaxcal/sim/world.hpp"

namespace triaxcal::instruments {

class sim_vibrometer final : public reference_sensor {
public:
    static constexpr const char* version = "1.0.0";
    /// Reads noise_rms_mps and attaches to the bench's world.
    explicit sim_vibrometer(const instrument_context& c);
    ~sim_vibrometer() override;
    std::string identity() const override;
    /// Becomes the bench's reference channel (one per bench).
    void open() override;
    void close() noexcept override;
    reference_quantity quantity() const override { return reference_quantity::velocity; }
    std::string unit() const override { return "m/s"; }
    const std::shared_ptr<sim::world>& world() const { return world_; }

private:
    std::string role_;
    sim::vibrometer_settings settings_;
    std::uint64_t seed_;
    std::shared_ptr<sim::world> world_;
    bool open_ = false;
};

}  // namespace triaxcal::instruments
