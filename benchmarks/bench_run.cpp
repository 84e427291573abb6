// A whole Method-3 calibration on the simulated bench, as `triaxcal run` does it: validation,
// 4 clamp positions × 5 frequencies × 10 periods at 1 kHz (procedures/method3-matrix.yaml),
// each record written to disk and read back, the matrix fit, the reports. Target: < 2 s.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <sstream>
#include <unistd.h>

#include "cli/commands.hpp"

namespace {

void method3_run_on_simulated_bench(benchmark::State& state) {
    const std::string proc = std::string(TRIAXCAL_SOURCE_DIR) + "/procedures/method3-matrix.yaml";
    const auto base = std::filesystem::temp_directory_path() / ("triaxcal-bench-run-" + std::to_string(::getpid()));
    int n = 0;
    for (auto _ : state) {
        const auto out = base / std::to_string(n++);
        std::istringstream in;
        std::ostringstream o, e;
        const int code = triaxcal::cli::main({"run", proc, "--yes", "--quiet", "--seed", "1", "--out", out.string()}, in, o, e);
        if (code != 0) state.SkipWithError(e.str().c_str());
        state.PauseTiming();
        std::filesystem::remove_all(out);
        state.ResumeTiming();
    }
    std::filesystem::remove_all(base);
}
BENCHMARK(method3_run_on_simulated_bench)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
