#pragma once
/// What the protocol-based instrument plugins share: how a fault names the instrument, where a
/// plugin's data files (register maps, command tables) are, and a poll bounded in wall-clock
/// time. Header-only on purpose: plugin_directory() must be compiled into the calling plugin.
#include <boost/dll/runtime_symbol_info.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>

#include "triaxcal/error.hpp"
#include "triaxcal/instrument.hpp"

namespace triaxcal::drivers {

/// "role (plugin, uri)": the instrument an instrument_error names, so a bench fault says which
/// role, which plugin and which connection failed.
inline std::string instrument_label(const std::string& role, const std::string& plugin,
                                    const std::string& uri) {
    return role + " (" + plugin + ", " + uri + ")";
}

/// Runs `f`; a driver's instrument_error (which names only the URI) is rethrown as an
/// instrument_error naming `label`, with `doing` before the driver's detail. aborted passes.
template <class F>
auto labelled(const std::string& label, const std::string& doing, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const aborted&) {
        throw;
    } catch (const instrument_error& e) {
        throw instrument_error(label, doing + ": " + e.detail());
    } catch (const error& e) {
        throw instrument_error(label, doing + ": " + e.what());
    }
}

/// The directory of the plugin library this is compiled into (beside its plugin.yaml).
inline std::filesystem::path plugin_directory() {
    return boost::dll::this_line_location().parent_path();
}

/// A data file named by a setting: a path (absolute, or relative to the working directory) when
/// `name` contains '/' or ends in ".yaml"; otherwise `<plugin directory>/<folder>/<name>.yaml`,
/// the files shipped beside the plugin. Throws triaxcal::error naming the setting and the path.
inline std::filesystem::path find_data_file(const std::string& name, const std::string& folder,
                                            const std::string& setting) {
    namespace fs = std::filesystem;
    const bool is_path = name.find('/') != std::string::npos ||
                         (name.size() > 5 && name.substr(name.size() - 5) == ".yaml");
    const fs::path file = is_path ? fs::path(name) : plugin_directory() / folder / (name + ".yaml");
    if (!fs::is_regular_file(file))
        throw error(setting + " \"" + name + "\": no such file " + file.string());
    return file;
}

/// Calls `done()` at once and then every `interval` until it returns true or `timeout` of wall
/// clock has passed; returns whether it did. The bound on every wait for a device's state.
template <class F>
bool poll_until(std::chrono::milliseconds timeout, std::chrono::milliseconds interval, F&& done) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (true) {
        if (done()) return true;
        if (std::chrono::steady_clock::now() >= until) return false;
        std::this_thread::sleep_for(interval);
    }
}

/// Seconds as a wall-clock duration for poll_until and the drivers' timeouts.
inline std::chrono::milliseconds milliseconds(double seconds) {
    return std::chrono::milliseconds(static_cast<long long>(seconds * 1000.0 + 0.5));
}

/// "2 Hz at 1 m/s^2", for messages.
inline std::string describe(const excitation& e) {
    std::ostringstream o;
    o << e.frequency_hz << " Hz at " << e.acceleration_mps2 << " m/s^2";
    return o.str();
}

/// What an exciter's own interlock finds wrong with `e` against the bench limits (the reserved
/// limit.* settings), or "" when it is within them: the frequency range, then the displacement
/// amplitude A/ω² against half the stroke, the velocity A/ω, the acceleration A. A relative
/// slack of 1e-9 lets through the points preflight clipped exactly to a limit.
inline std::string limit_problem(const exciter_limits& l, const excitation& e) {
    const double f = e.frequency_hz, a = e.acceleration_mps2, w = 2 * std::numbers::pi * f;
    const double slack = 1 + 1e-9;
    std::ostringstream o;
    if (!(f > 0) || f < l.min_frequency_hz / slack || f > l.max_frequency_hz * slack)
        o << "frequency outside [" << l.min_frequency_hz << ", " << l.max_frequency_hz
          << "] Hz (limit.min/max_frequency_hz)";
    else if (a / (w * w) > l.stroke_m / 2 * slack)
        o << "displacement amplitude " << a / (w * w) << " m beyond half the stroke "
          << l.stroke_m / 2 << " m (limit.stroke_m)";
    else if (a / w > l.velocity_mps * slack)
        o << "velocity " << a / w << " m/s beyond " << l.velocity_mps
          << " m/s (limit.velocity_mps)";
    else if (a > l.acceleration_mps2 * slack)
        o << "acceleration beyond " << l.acceleration_mps2 << " m/s^2 (limit.acceleration_mps2)";
    return o.str();
}

/// The reserved limit.* settings of an exciter.
inline exciter_limits limits_from(const parameter_map& s) {
    return {s.number("limit.stroke_m"), s.number("limit.velocity_mps"),
            s.number("limit.acceleration_mps2"), s.number("limit.min_frequency_hz"),
            s.number("limit.max_frequency_hz")};
}

}  // namespace triaxcal::drivers
