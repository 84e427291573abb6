#pragma once
/// The simulated long-stroke shaker table: a physical model of its motion in the bench frame
/// (X along the motion, Z up), as a history of excitation runs on bench time.
///
/// A run is a steady-state motion, a sum of harmonics n = 1, 2, 3 of the fundamental ω with
/// bench-frame acceleration phasors P_n (phase origin at the run's ramp-up start t_on),
/// a_ss(t) = Re Σ P_n·e^{jnω(t − t_on)}, times a raised-cosine envelope e(t). The displacement is
/// x(t) = e(t)·x_ss(t) with x_ss the exact zero-mean double integral of a_ss, so velocity and
/// acceleration are its exact derivatives, ramps included: v = e'·x_ss + e·v_ss,
/// a = e''·x_ss + 2e'·v_ss + e·a_ss. At full amplitude (e = 1) a(t) = a_ss(t) exactly.
#include <array>
#include <complex>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "triaxcal/abi.hpp"
#include "triaxcal/geometry.hpp"
#include "triaxcal/instrument.hpp"
#include "triaxcal/sim/random.hpp"

namespace triaxcal::sim {

using complex = std::complex<double>;
/// A complex bench-frame (or DUT-frame) vector: one phasor per axis.
using cvec3 = std::array<complex, 3>;

/// Number of harmonics in the model (fundamental, 2nd, 3rd).
inline constexpr int harmonic_count = 3;

/// The envelope and its first two time derivatives at one instant.
struct envelope {
    double e = 0;
    double de = 0;   ///< 1/s
    double d2e = 0;  ///< 1/s²
};

/// One excitation from ramp-up to rest. Runs of one table never overlap in time.
struct TRIAXCAL_API table_run {
    static constexpr double never = std::numeric_limits<double>::infinity();

    double frequency_hz = 0;
    double omega = 0;                           ///< 2π·frequency_hz
    std::array<cvec3, harmonic_count> accel{};  ///< [n−1]: acceleration phasor of harmonic n, m/s²
    double t_on = 0;                            ///< ramp-up starts (and the phase origin)
    double ramp_up_s = 0;
    double t_down = never;  ///< ramp-down starts; never while running
    double ramp_down_s = 0;
    double level_at_down = 1;  ///< envelope when the ramp-down started
    double t_cut = never;      ///< emergency stop: no motion from here on

    /// When the table is back at rest (never while running).
    double end() const;
    /// Full amplitude is reached (t_on + ramp_up_s).
    double full() const { return t_on + ramp_up_s; }
    envelope envelope_at(double t) const;
};

/// Displacement (m), velocity (m/s) and acceleration (m/s²) of the table, bench frame.
struct kinematics {
    vec3 displacement{0, 0, 0};
    vec3 velocity{0, 0, 0};
    vec3 acceleration{0, 0, 0};
};

/// How the simulated shaker is built: its hardware limits and imperfections.
struct table_settings {
    exciter_limits limits;
    /// Total harmonic distortion of the acceleration, %: the 2nd and 3rd harmonics each at
    /// distortion/√2 of the fundamental, so that √(h2² + h3²) = distortion.
    double distortion_percent = 0;
    /// Bench Y and Z acceleration, each at this % of the fundamental (at the fundamental).
    double transverse_percent = 0;
};

/// The table's motion history and its interlock. Not thread-safe: `world` serialises access.
class TRIAXCAL_API table {
public:
    /// Set the hardware (a new exciter attached). `name` is used in interlock errors;
    /// `stream_seed` seeds the harmonic and transverse phases drawn at each start.
    void configure(const table_settings& settings, std::uint64_t stream_seed, std::string name);
    const table_settings& settings() const { return settings_; }

    /// Throws instrument_error naming the limit and the numbers if `e` exceeds a limit:
    /// displacement amplitude A/ω² > stroke/2, velocity A/ω > limit, A > limit, f out of range.
    void check_interlock(const excitation& e) const;
    /// Ramp down from any running point, then ramp up to `e`. Returns the bench time at which
    /// the new excitation reaches full amplitude. Checks the interlock first.
    double start(double now, const excitation& e);
    /// Begin (or continue) the ramp to rest; returns the time at rest (`now` if at rest).
    double ramp_down(double now);
    /// No motion from `now` on: pending runs are dropped and the running one is cut.
    void emergency_stop(double now) noexcept;
    /// At rest at `now`, with nothing scheduled.
    bool at_rest(double now) const;
    /// The motion at bench time `t` (zero at rest).
    kinematics at(double t) const;
    /// The runs that move the table at some time in [t0, t1].
    std::vector<table_run> runs_between(double t0, double t1) const;
    const std::vector<table_run>& runs() const { return runs_; }

private:
    table_settings settings_;
    random_stream phases_;
    std::string name_ = "exciter";
    std::vector<table_run> runs_;
};

}  // namespace triaxcal::sim
