#pragma once
/// One simulated bench: the shaker table, the DUT's actual mounting on it, the vibrometer and
/// the DAQ. Every simulated instrument of a bench holds the same world (world::attach with the
/// bench id); the world is destroyed when the last of them releases it. Time is bench time,
/// passed in by the instruments (host_services::now()). Thread-safe: each call takes the
/// world's lock. A plain C++ library: the instrument plugins, and later a protocol emulator,
/// serve this model.
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "triaxcal/abi.hpp"
#include "triaxcal/geometry.hpp"
#include "triaxcal/instrument.hpp"
#include "triaxcal/sim/daq_model.hpp"
#include "triaxcal/sim/random.hpp"
#include "triaxcal/sim/table.hpp"

namespace triaxcal::sim {

/// The laser vibrometer: table velocity along bench X plus white noise.
struct vibrometer_settings {
    double noise_rms_mps = 0;
};

/// A block of DAQ reference samples (m/s) and the number the converter clipped.
struct reference_acquisition {
    daq_block block;
    std::size_t clipped = 0;
};

/// What a DUT acquisition needs from the bench, taken under one lock.
struct world_snapshot {
    std::vector<table_run> runs;      ///< runs moving the table in the requested interval
    mounting actual;                  ///< the DUT's actual mounting
    std::optional<daq_settings> daq;  ///< the bench's DAQ, if one is attached
};

class TRIAXCAL_API world {
public:
    /// The world of `bench_id`, created on first use. The process-wide registry holds weak
    /// references only, so the world lives exactly as long as some instrument holds it.
    static std::shared_ptr<world> attach(const std::string& bench_id);
    /// The live world of `bench_id`, or nullptr; never creates one.
    static std::shared_ptr<world> find(const std::string& bench_id);

    /// A world outside the registry (tests, an emulator); instruments use attach().
    explicit world(std::string bench_id);
    world(const world&) = delete;
    world& operator=(const world&) = delete;
    const std::string& bench_id() const { return bench_id_; }

    // --- the exciter ---------------------------------------------------------------------------
    /// Build the table's hardware. Throws instrument_error if an exciter is already attached.
    void attach_exciter(const table_settings& s, std::uint64_t stream_seed,
                        const std::string& name);
    void detach_exciter() noexcept;
    /// table::start; throws instrument_error if no exciter is attached or the interlock refuses.
    double start(double now, const excitation& e);
    /// table::ramp_down: the time at rest.
    double ramp_down(double now);
    void emergency_stop(double now) noexcept;
    bool at_rest(double now) const;
    /// Table displacement, velocity and acceleration at `t`, bench frame.
    kinematics table_motion(double t) const;
    /// The table's settings (limits, distortion, transverse motion) as attached.
    table_settings exciter_settings() const;

    // --- the DUT's mounting ------------------------------------------------------------------
    /// Record where the positioner put the DUT: the nominal mounting and the actual one.
    void set_mounting(const mounting& nominal, const mounting& actual);
    /// The actual mounting; before any mount, the default one (DUT x along the motion, z up).
    mounting actual_mounting() const;
    /// The nominal mounting of the last mount, if any.
    std::optional<mounting> nominal_mounting() const;

    // --- the vibrometer and the DAQ ----------------------------------------------------------
    void attach_vibrometer(const vibrometer_settings& s, std::uint64_t stream_seed,
                           const std::string& name);
    void detach_vibrometer() noexcept;
    /// Checks the settings (throws instrument_error naming `name`).
    void attach_daq(const daq_settings& s, const std::string& name);
    void detach_daq() noexcept;
    std::optional<daq_settings> daq() const;
    /// The DAQ's reference channel over [t0, t0 + duration): the vibrometer's velocity reading
    /// (table velocity along X plus its noise) as volts at scale_v_per_mps, converted (clipped
    /// at ±range_v, quantized) and scaled back to m/s. Throws instrument_error naming `name`
    /// when the bench has no simulated vibrometer or DAQ.
    reference_acquisition acquire_reference(double t0, double duration_s, const std::string& name);

    /// Runs over [t0, t1], the actual mounting and the DAQ, for a DUT acquisition.
    world_snapshot snapshot(double t0, double t1) const;

private:
    struct vibrometer {
        vibrometer_settings settings;
        random_stream noise;
    };
    std::string bench_id_;
    mutable std::mutex mutex_;
    table table_;
    std::optional<std::string> exciter_;
    std::optional<mounting> nominal_;
    std::optional<mounting> actual_;
    std::optional<vibrometer> vibrometer_;
    std::optional<daq_settings> daq_;
};

}  // namespace triaxcal::sim
