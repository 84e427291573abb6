/// Monte Carlo throughput of the JCGM 101 §9.3 mass-calibration model (target: >= 10^6 trials/s
/// on both cores), on one and two worker threads, and the cost of one GUM propagation (GUM H.2,
/// three correlated inputs, three outputs, sensitivities by dual numbers). Items are trials, so
/// items_per_second reads directly against the target; a run includes sampling, the model,
/// per-batch statistics and the final sort for the coverage intervals.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "triaxcal/uncertainty.hpp"
#include "../tests/framework/uncertainty/jcgm101_mass.hpp"

namespace {

namespace unc = triaxcal::uncertainty;

using unc::jcgm101::mass_inputs;
using unc::jcgm101::mass_model;

/// 10^6 trials of §9.3; the argument is the number of worker threads.
void bm_monte_carlo_mass_calibration(benchmark::State& state) {
    const auto model = mass_model();
    const auto inputs = mass_inputs();
    constexpr std::size_t trials = 1'000'000;
    std::uint64_t seed = 1;
    for (auto _ : state) {
        const auto r = unc::monte_carlo(model, inputs, {},
                                        {.trials = trials, .seed = seed++,
                                         .threads = static_cast<unsigned>(state.range(0))});
        benchmark::DoNotOptimize(r.outputs[0].standard_uncertainty);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(trials));
}
BENCHMARK(bm_monte_carlo_mass_calibration)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The adaptive procedure (§7.9, n_dig = 2) on §9.3, both cores: trials it needed per second.
void bm_monte_carlo_adaptive(benchmark::State& state) {
    const auto model = mass_model();
    const auto inputs = mass_inputs();
    std::uint64_t seed = 1;
    std::int64_t total = 0;
    for (auto _ : state) {
        const auto r = unc::monte_carlo(model, inputs, {}, {.seed = seed++, .threads = 2});
        total += static_cast<std::int64_t>(r.trials);
    }
    state.SetItemsProcessed(total);
}
BENCHMARK(bm_monte_carlo_adaptive)->Unit(benchmark::kMillisecond)->UseRealTime();

/// One law-of-propagation evaluation of GUM H.2 (dual-number Jacobian, covariance, k).
void bm_gum_impedance(benchmark::State& state) {
    const auto model = unc::make_model(3, {"R", "X", "Z"}, [](auto x, auto y) {
        using std::cos;
        using std::sin;
        y[0] = x[0] / x[1] * cos(x[2]);
        y[1] = x[0] / x[1] * sin(x[2]);
        y[2] = x[0] / x[1];
    });
    const std::vector<unc::input_quantity> in{unc::normal_input("V", 4.999, 0.0032),
                                              unc::normal_input("I", 0.019661, 9.5e-6),
                                              unc::normal_input("phi", 1.04446, 0.00075)};
    auto r = unc::square_matrix::identity(3);
    r.set_symmetric(0, 1, -0.36);
    r.set_symmetric(0, 2, 0.86);
    r.set_symmetric(1, 2, -0.65);
    for (auto _ : state) benchmark::DoNotOptimize(unc::propagate(model, in, r).outputs[2].standard_uncertainty);
}
BENCHMARK(bm_gum_impedance)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
