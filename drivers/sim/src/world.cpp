#include "triaxcal/sim/world.hpp"

#include <map>

#include "evaluate.hpp"
#include "triaxcal/error.hpp"

namespace triaxcal::sim {

namespace {
struct registry {
    std::mutex mutex;
    std::map<std::string, std::weak_ptr<world>> worlds;
};
// One registry per process: it lives in libtriaxcal_sim.so, which every sim plugin links.
registry& worlds() {
    static registry r;
    return r;
}
}  // namespace

std::shared_ptr<world> world::attach(const std::string& bench_id) {
    registry& r = worlds();
    const std::lock_guard lock(r.mutex);
    for (auto it = r.worlds.begin(); it != r.worlds.end();)
        it = it->second.expired() ? r.worlds.erase(it) : std::next(it);
    if (auto w = r.worlds[bench_id].lock()) return w;
    auto w = std::make_shared<world>(bench_id);
    r.worlds[bench_id] = w;
    return w;
}

std::shared_ptr<world> world::find(const std::string& bench_id) {
    registry& r = worlds();
    const std::lock_guard lock(r.mutex);
    const auto it = r.worlds.find(bench_id);
    return it == r.worlds.end() ? nullptr : it->second.lock();
}

world::world(std::string bench_id) : bench_id_(std::move(bench_id)) {}

void world::attach_exciter(const table_settings& s, std::uint64_t stream_seed,
                           const std::string& name) {
    const std::lock_guard lock(mutex_);
    if (exciter_)
        throw instrument_error(name, "bench \"" + bench_id_ +
                                         "\" already has a simulated exciter (" + *exciter_ + ")");
    table_.configure(s, stream_seed, name);
    exciter_ = name;
}

void world::detach_exciter() noexcept {
    const std::lock_guard lock(mutex_);
    exciter_.reset();
}

double world::start(double now, const excitation& e) {
    const std::lock_guard lock(mutex_);
    if (!exciter_)
        throw instrument_error("exciter", "bench \"" + bench_id_ + "\" has no simulated exciter");
    return table_.start(now, e);
}

double world::ramp_down(double now) {
    const std::lock_guard lock(mutex_);
    return table_.ramp_down(now);
}

void world::emergency_stop(double now) noexcept {
    const std::lock_guard lock(mutex_);
    table_.emergency_stop(now);
}

bool world::at_rest(double now) const {
    const std::lock_guard lock(mutex_);
    return table_.at_rest(now);
}

kinematics world::table_motion(double t) const {
    const std::lock_guard lock(mutex_);
    return table_.at(t);
}

table_settings world::exciter_settings() const {
    const std::lock_guard lock(mutex_);
    return table_.settings();
}

void world::set_mounting(const mounting& nominal, const mounting& actual) {
    const std::lock_guard lock(mutex_);
    nominal_ = nominal;
    actual_ = actual;
}

mounting world::actual_mounting() const {
    const std::lock_guard lock(mutex_);
    return actual_ ? *actual_ : mounting{};
}

std::optional<mounting> world::nominal_mounting() const {
    const std::lock_guard lock(mutex_);
    return nominal_;
}

void world::attach_vibrometer(const vibrometer_settings& s, std::uint64_t stream_seed,
                              const std::string& name) {
    if (!(s.noise_rms_mps >= 0)) throw instrument_error(name, "noise_rms_mps must be >= 0");
    const std::lock_guard lock(mutex_);
    if (vibrometer_)
        throw instrument_error(name,
                               "bench \"" + bench_id_ + "\" already has a simulated vibrometer");
    vibrometer_ = vibrometer{s, random_stream(stream_seed)};
}

void world::detach_vibrometer() noexcept {
    const std::lock_guard lock(mutex_);
    vibrometer_.reset();
}

void world::attach_daq(const daq_settings& s, const std::string& name) {
    check(s, name);
    const std::lock_guard lock(mutex_);
    if (daq_)
        throw instrument_error(name, "bench \"" + bench_id_ + "\" already has a simulated DAQ");
    daq_ = s;
}

void world::detach_daq() noexcept {
    const std::lock_guard lock(mutex_);
    daq_.reset();
}

std::optional<daq_settings> world::daq() const {
    const std::lock_guard lock(mutex_);
    return daq_;
}

reference_acquisition world::acquire_reference(double t0, double duration_s,
                                               const std::string& name) {
    const std::lock_guard lock(mutex_);
    if (!daq_) throw instrument_error(name, "bench \"" + bench_id_ + "\" has no simulated DAQ");
    if (!vibrometer_)
        throw instrument_error(name, "bench \"" + bench_id_ +
                                         "\" has no simulated vibrometer on the reference channel");
    reference_acquisition r;
    r.block.t = sample_times(t0, duration_s, daq_->sample_rate_hz);
    const std::size_t n = r.block.t.size();
    r.block.ref.resize(n);
    if (n == 0) return r;
    const std::vector<table_run> runs = table_.runs_between(r.block.t.front(), r.block.t.back());
    detail::evaluate<1>(
        runs, r.block.t.data(), n,
        [](const table_run& run) {
            const std::array<complex, harmonic_count> w{run.accel[0][0], run.accel[1][0],
                                                        run.accel[2][0]};
            return std::array{detail::image(w, run.omega, detail::motion_quantity::velocity)};
        },
        std::array<double*, 1>{r.block.ref.data()});
    const double noise = vibrometer_->settings.noise_rms_mps;
    const double scale = daq_->scale_v_per_mps;
    adc converter(*daq_);
    for (double& v : r.block.ref) {
        const double reading = noise > 0 ? v + noise * vibrometer_->noise.gaussian() : v;
        v = converter.convert(reading * scale) / scale;
    }
    r.clipped = converter.clipped();
    return r;
}

world_snapshot world::snapshot(double t0, double t1) const {
    const std::lock_guard lock(mutex_);
    return {table_.runs_between(t0, t1), actual_ ? *actual_ : mounting{}, daq_};
}

}  // namespace triaxcal::sim
