// Sequencer overhead per step, for a Lua and a YAML procedure of 10^5 no-op steps.
//
// A no-op step is an excitation at the point the table already runs at (1 Hz, 1 m/s^2) with no
// settle time, on the simulated bench in simulated time: it takes the whole path of a step —
// for Lua the excite{} call with its argument table, checks, bench-limit rule and returned
// table; for YAML the plan walker — then the step's label and bench-time estimate, its
// progress line (to a stream that discards it), the reports' on_step, and the run session,
// which commands nothing because the exciter is already there, and lets no time pass.
//
// Each iteration runs the procedure with N no-op steps and with none, on a fresh bench, and
// times the difference, so the fixed costs (loading the inputs, opening the instruments, the
// one real excitation and acquisition, the analysis) cancel: per_step is the overhead of one
// step, in CPU time of the sequencer's thread (per_step_wall: the same in wall-clock time).
// Target: < 5 µs per step. Run: build/bin/bench_steps (a Release build for figures).
#include <benchmark/benchmark.h>
#include <time.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <streambuf>

#include "lua/procedure_runner.hpp"
#include "procedure/loader.hpp"
#include "sequencer/run.hpp"
#include "sequencer/session.hpp"

namespace {

namespace fs = std::filesystem;
using namespace triaxcal;

constexpr int no_op_steps = 100'000;

/// An output stream that formats everything and keeps nothing.
class discard_buffer final : public std::streambuf {
protected:
    int overflow(int c) override { return c; }
    std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

std::string source(const std::string& relative) {
    return std::string(TRIAXCAL_SOURCE_DIR) + "/" + relative;
}

fs::path scratch(const std::string& name) {
    static int counter = 0;
    return fs::temp_directory_path() /
           ("triaxcal-bench-steps-" + name + "-" + std::to_string(::getpid()) + "-" +
            std::to_string(++counter));
}

/// Seconds of this thread's CPU time and of wall-clock time.
struct clocks {
    double cpu = 0, wall = 0;
};

clocks now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return {
        static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec),
        std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count()};
}

/// The time taken by `run`, on a fresh output directory that is removed afterwards.
clocks timed(const std::function<void(const fs::path&)>& run, const std::string& name) {
    const fs::path out = scratch(name);
    const clocks start = now();
    run(out);
    const clocks end = now();
    fs::remove_all(out);
    return {end.cpu - start.cpu, end.wall - start.wall};
}

/// Reports the time difference of the N-step and 0-step runs, per step. The sequencer runs on
/// this thread alone (the simulated instruments are in-process and wait in simulated time), so
/// its CPU time is the overhead, unaffected by other processes on a busy machine; the
/// wall-clock difference is reported beside it.
void measure(benchmark::State& state, const std::function<void(int, const fs::path&)>& run,
             const std::string& name) {
    double wall = 0;
    for (auto _ : state) {
        const clocks with_steps = timed([&](const fs::path& out) { run(no_op_steps, out); }, name);
        const clocks without = timed([&](const fs::path& out) { run(0, out); }, name);
        state.SetIterationTime(with_steps.cpu - without.cpu);
        wall += with_steps.wall - without.wall;
    }
    state.counters["per_step"] = benchmark::Counter(
        no_op_steps, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["per_step_wall"] = wall / static_cast<double>(state.iterations()) / no_op_steps;
}

std::string lua_script(int steps) {
    return "procedure{name = 'no-op steps', method = 'tilted-clamp', bench = '" +
           source("examples/benches/sim.yaml") + "', dut = '" +
           source("examples/duts/mems-sim.yaml") +
           "'}\n"
           "mount{fixture = 'clamp', theta_deg = 35, alpha_deg = 45}\n"
           "excite{frequency_hz = 1, acceleration_mps2 = 1}\n"
           "acquire{periods = 1}\n"
           "for i = 1, " +
           std::to_string(steps) + " do excite{frequency_hz = 1, acceleration_mps2 = 1} end\n";
}

lua::procedure_request lua_request(int steps, const fs::path& dir) {
    fs::create_directories(dir);
    const fs::path script = dir / "no-op.lua";
    std::ofstream(script) << lua_script(steps);
    lua::procedure_request r;
    r.script = script;
    return r;
}

void lua_no_op_steps_on_the_bench(benchmark::State& state) {
    registry::plugin_registry plugins(registry::plugin_registry::default_search_path());
    discard_buffer discard;
    std::ostream out(&discard);
    measure(
        state,
        [&](int steps, const fs::path& dir) {
            const auto request = lua_request(steps, dir / "script");
            sequencer::run_settings settings;
            settings.out_dir = dir / "run";
            settings.console.assume_yes = true;
            settings.console.quiet = true;
            std::istringstream in;
            sequencer::run_context ctx(settings.console, in, out, out);
            lua::procedure_api api(plugins, request, ctx, settings);
            api.run();
        },
        "lua");
}
BENCHMARK(lua_no_op_steps_on_the_bench)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

void lua_no_op_steps_in_plan_mode(benchmark::State& state) {
    registry::plugin_registry plugins(registry::plugin_registry::default_search_path());
    measure(
        state,
        [&](int steps, const fs::path& dir) {
            lua::plan_procedure(plugins, lua_request(steps, dir));
        },
        "plan");
}
BENCHMARK(lua_no_op_steps_in_plan_mode)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

/// The YAML procedure's plan with `steps` no-op points after one real point. The YAML loader
/// refuses a frequency listed twice, so the plan is made from its points directly, as
/// load_run_inputs would after the preflight; the walker and the session are the YAML run's.
sequencer::run_inputs yaml_inputs(const registry::plugin_registry& plugins, int steps) {
    sequencer::run_inputs in;
    in.bench = procedure::load_bench(source("examples/benches/sim.yaml"), plugins);
    in.dut = procedure::load_dut(source("examples/duts/mems-sim.yaml"));
    in.proc.file = "no-op.yaml";
    in.proc.method = "tilted-clamp";
    in.proc.mountings = {clamp_mounting(35, 45)};
    std::vector<procedure::excitation_point> points(static_cast<std::size_t>(steps) + 1);
    for (auto& p : points) {
        p.frequency_hz = 1;
        p.acceleration_mps2 = p.requested_mps2 = 1;
        p.acquire_s = 1;
        p.repeats = 0;
    }
    points.front().repeats = 1;
    in.steps = sequencer::make_plan(in.proc, std::move(points), in.bench.ramp_s);
    return in;
}

void yaml_no_op_steps_on_the_bench(benchmark::State& state) {
    registry::plugin_registry plugins(registry::plugin_registry::default_search_path());
    const sequencer::run_inputs with_steps = yaml_inputs(plugins, no_op_steps);
    const sequencer::run_inputs without = yaml_inputs(plugins, 0);
    discard_buffer discard;
    std::ostream out(&discard);
    measure(
        state,
        [&](int steps, const fs::path& dir) {
            const sequencer::run_inputs& in = steps > 0 ? with_steps : without;
            sequencer::run_settings settings;
            settings.console.assume_yes = true;
            settings.console.quiet = true;
            std::istringstream operator_in;
            sequencer::run_context ctx(settings.console, operator_in, out, out);
            sequencer::session_spec spec;
            spec.procedure_file = in.proc.file;
            spec.method = in.proc.method;
            spec.reports = {{"json", {}, {}}};  // as the Lua run: listeners get every step
            spec.bench = &in.bench;
            spec.dut = &in.dut;
            spec.out_dir = dir;
            sequencer::live_session session(plugins, ctx, spec);
            session.open();
            sequencer::walk_plan(session, in);
            session.close();
        },
        "yaml");
}
BENCHMARK(yaml_no_op_steps_on_the_bench)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
