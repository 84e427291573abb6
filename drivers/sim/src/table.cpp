#include "triaxcal/sim/table.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "evaluate.hpp"
#include "triaxcal/error.hpp"

namespace triaxcal::sim {

namespace {
constexpr double pi = std::numbers::pi;
// Preflight clips points to a limit exactly; recomputing A/ω² may land an ulp above it.
constexpr double limit_slack = 1e-9;

std::string num(double v) {
    std::ostringstream o;
    o.precision(6);
    o << v;
    return o.str();
}
}  // namespace

double table_run::end() const { return std::min(t_cut, t_down + ramp_down_s); }

envelope table_run::envelope_at(double t) const {
    if (t < t_on || t >= end()) return {};
    if (t >= t_down) {
        // t < t_down + ramp_down_s here, so ramp_down_s > 0.
        const double w = pi / ramp_down_s;
        const double c = std::cos(w * (t - t_down)), s = std::sin(w * (t - t_down));
        const double h = 0.5 * level_at_down;
        return {h * (1 + c), -h * w * s, -h * w * w * c};
    }
    const double since = t - t_on;
    if (since >= ramp_up_s) return {1, 0, 0};
    const double w = pi / ramp_up_s;
    const double c = std::cos(w * since), s = std::sin(w * since);
    return {0.5 * (1 - c), 0.5 * w * s, 0.5 * w * w * c};
}

void table::configure(const table_settings& settings, std::uint64_t stream_seed, std::string name) {
    settings_ = settings;
    phases_ = random_stream(stream_seed);
    name_ = std::move(name);
}

void table::check_interlock(const excitation& e) const {
    const exciter_limits& l = settings_.limits;
    const double f = e.frequency_hz, a = e.acceleration_mps2;
    const std::string point = " (at " + num(f) + " Hz, " + num(a) + " m/s^2)";
    if (!std::isfinite(f) || f <= 0)
        throw instrument_error(name_,
                               "interlock: frequency must be positive, got " + num(f) + " Hz");
    if (!std::isfinite(a) || a < 0)
        throw instrument_error(
            name_, "interlock: peak acceleration must be >= 0, got " + num(a) + " m/s^2");
    if (!std::isfinite(e.ramp_s) || e.ramp_s < 0)
        throw instrument_error(name_, "ramp time must be >= 0, got " + num(e.ramp_s) + " s");
    if (f < l.min_frequency_hz * (1 - limit_slack) || f > l.max_frequency_hz * (1 + limit_slack))
        throw instrument_error(name_, "interlock: frequency " + num(f) +
                                          " Hz is outside limit.min_frequency_hz.."
                                          "limit.max_frequency_hz = [" +
                                          num(l.min_frequency_hz) + ", " + num(l.max_frequency_hz) +
                                          "] Hz");
    const double w = 2 * pi * f;
    const double displacement = a / (w * w), velocity = a / w;
    if (displacement > 0.5 * l.stroke_m * (1 + limit_slack))
        throw instrument_error(name_, "interlock: displacement amplitude " + num(displacement) +
                                          " m exceeds half the stroke, limit.stroke_m/2 = " +
                                          num(0.5 * l.stroke_m) + " m" + point);
    if (velocity > l.velocity_mps * (1 + limit_slack))
        throw instrument_error(
            name_, "interlock: peak velocity " + num(velocity) +
                       " m/s exceeds limit.velocity_mps = " + num(l.velocity_mps) + " m/s" + point);
    if (a > l.acceleration_mps2 * (1 + limit_slack))
        throw instrument_error(name_, "interlock: peak acceleration " + num(a) +
                                          " m/s^2 exceeds limit.acceleration_mps2 = " +
                                          num(l.acceleration_mps2) + " m/s^2" + point);
}

double table::start(double now, const excitation& e) {
    check_interlock(e);
    const double t_on = ramp_down(now);
    // Drawn at every start, in a fixed order, whatever the levels: the stream's position then
    // depends only on the number of starts.
    const double phi2 = phases_.uniform(0, 2 * pi), phi3 = phases_.uniform(0, 2 * pi);
    const double psi_y = phases_.uniform(0, 2 * pi), psi_z = phases_.uniform(0, 2 * pi);
    const double a = e.acceleration_mps2;
    const double h = settings_.distortion_percent / 100.0 / std::sqrt(2.0);
    const double tr = settings_.transverse_percent / 100.0;
    table_run run;
    run.frequency_hz = e.frequency_hz;
    run.omega = 2 * pi * e.frequency_hz;
    run.accel[0] = {complex(a, 0), std::polar(a * tr, psi_y), std::polar(a * tr, psi_z)};
    run.accel[1] = {std::polar(a * h, phi2), 0.0, 0.0};
    run.accel[2] = {std::polar(a * h, phi3), 0.0, 0.0};
    run.t_on = t_on;
    run.ramp_up_s = e.ramp_s;
    runs_.push_back(run);
    return run.full();
}

double table::ramp_down(double now) {
    while (!runs_.empty() && runs_.back().t_on > now) runs_.pop_back();  // scheduled, not begun
    if (runs_.empty()) return now;
    table_run& r = runs_.back();
    if (r.end() <= now) return now;
    if (r.t_down <= now) return r.end();  // already ramping down
    r.level_at_down = r.envelope_at(now).e;
    r.t_down = now;
    r.ramp_down_s = r.ramp_up_s;
    return r.end();
}

void table::emergency_stop(double now) noexcept {
    while (!runs_.empty() && runs_.back().t_on > now) runs_.pop_back();
    if (!runs_.empty() && runs_.back().end() > now) runs_.back().t_cut = now;
}

bool table::at_rest(double now) const { return runs_.empty() || runs_.back().end() <= now; }

kinematics table::at(double t) const {
    using detail::motion_quantity;
    std::array<double, 9> v{};
    std::array<double*, 9> out{};
    for (std::size_t i = 0; i < 9; ++i) out[i] = &v[i];
    detail::evaluate<9>(
        runs_, &t, 1,
        [](const table_run& run) {
            std::array<detail::channel_phasors, 9> ph;
            for (int axis = 0; axis < 3; ++axis) {
                const std::array<complex, harmonic_count> w{run.accel[0][axis], run.accel[1][axis],
                                                            run.accel[2][axis]};
                ph[axis] = detail::image(w, run.omega, motion_quantity::displacement);
                ph[3 + axis] = detail::image(w, run.omega, motion_quantity::velocity);
                ph[6 + axis] = detail::image(w, run.omega, motion_quantity::acceleration);
            }
            return ph;
        },
        out);
    kinematics k;
    for (int axis = 0; axis < 3; ++axis) {
        k.displacement[axis] = v[axis];
        k.velocity[axis] = v[3 + axis];
        k.acceleration[axis] = v[6 + axis];
    }
    return k;
}

std::vector<table_run> table::runs_between(double t0, double t1) const {
    std::vector<table_run> out;
    for (const table_run& r : runs_)
        if (r.t_on <= t1 && r.end() > t0) out.push_back(r);
    return out;
}

}  // namespace triaxcal::sim
