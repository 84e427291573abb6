/// Signal estimators on 10^6-sample records: the 3-parameter fit of a 4-channel record (the
/// target: >= 100 M channel-samples/s per core), the 4-parameter fit and the Hann DFT.
/// Items are channel-samples, so items_per_second reads directly against the target.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "triaxcal/signal.hpp"

namespace {

constexpr std::size_t samples = 1000000;
constexpr double sample_rate_hz = 10e3;  // 100 s of record
constexpr double frequency_hz = 3.37;    // 337 periods: not coherent

/// A reference and three DUT axes with noise, as a synchronized DAQ record would hold them.
struct four_channel_record {
    std::vector<double> t;
    std::array<std::vector<double>, 4> channel;
    explicit four_channel_record(bool jittered = false) {
        std::mt19937_64 rng(1057);
        std::normal_distribution<double> noise(0.0, 1e-3);
        std::uniform_real_distribution<double> jitter(-0.2, 0.2);
        t.resize(samples);
        for (std::size_t k = 0; k < samples; ++k)
            t[k] = (static_cast<double>(k) + (jittered ? jitter(rng) : 0.0)) / sample_rate_hz;
        const double w = 2 * std::numbers::pi * frequency_hz;
        for (std::size_t i = 0; i < 4; ++i) {
            channel[i].resize(samples);
            for (std::size_t k = 0; k < samples; ++k)
                channel[i][k] =
                    (1.0 + 0.1 * i) * std::cos(w * t[k] + 0.3 * i) + 0.01 * i + noise(rng);
        }
    }
    std::array<std::span<const double>, 4> spans() const {
        return {channel[0], channel[1], channel[2], channel[3]};
    }
};

const four_channel_record& uniform_record() {
    static const four_channel_record r;
    return r;
}

void bm_fit_sine_3_four_channels(benchmark::State& state) {
    const four_channel_record& r = uniform_record();
    const auto ch = r.spans();
    for (auto _ : state) benchmark::DoNotOptimize(triaxcal::fit_sine_3(r.t, ch, frequency_hz));
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(4 * samples));
}
BENCHMARK(bm_fit_sine_3_four_channels)->Unit(benchmark::kMillisecond);

void bm_fit_sine_3_four_channels_one_by_one(benchmark::State& state) {
    // What sharing the basis saves: four independent single-channel fits.
    const four_channel_record& r = uniform_record();
    for (auto _ : state)
        for (const auto& y : r.channel)
            benchmark::DoNotOptimize(triaxcal::fit_sine_3(r.t, y, frequency_hz));
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(4 * samples));
}
BENCHMARK(bm_fit_sine_3_four_channels_one_by_one)->Unit(benchmark::kMillisecond);

void bm_fit_sine_3_four_channels_non_uniform(benchmark::State& state) {
    // ±20 % sampling jitter: every block falls back to direct cos/sin.
    static const four_channel_record r(true);
    const auto ch = r.spans();
    for (auto _ : state) benchmark::DoNotOptimize(triaxcal::fit_sine_3(r.t, ch, frequency_hz));
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(4 * samples));
}
BENCHMARK(bm_fit_sine_3_four_channels_non_uniform)->Unit(benchmark::kMillisecond);

void bm_fit_sine_4(benchmark::State& state) {
    // Started 50 ppm off, as an unsynchronized DUT clock would put it.
    const four_channel_record& r = uniform_record();
    int iterations = 0;
    for (auto _ : state) {
        const triaxcal::sine_fit f =
            triaxcal::fit_sine_4(r.t, r.channel[0], frequency_hz * (1 + 50e-6));
        iterations = f.iterations;
        benchmark::DoNotOptimize(f);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(samples));
    state.counters["gauss_newton_iterations"] = iterations;
}
BENCHMARK(bm_fit_sine_4)->Unit(benchmark::kMillisecond);

void bm_windowed_dft_hann(benchmark::State& state) {
    const four_channel_record& r = uniform_record();
    for (auto _ : state)
        benchmark::DoNotOptimize(
            triaxcal::windowed_dft(r.t, r.channel[0], frequency_hz, triaxcal::dft_window::hann));
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(samples));
}
BENCHMARK(bm_windowed_dft_hann)->Unit(benchmark::kMillisecond);

void bm_estimate_amplitudes_synchronized(benchmark::State& state) {
    // The whole record path a method calls: reference plus three DUT axes.
    const four_channel_record& src = uniform_record();
    triaxcal::record r;
    r.frequency_hz = frequency_hz;
    r.t = src.t;
    r.ref = src.channel[0];
    for (int i = 0; i < 3; ++i) r.dut[i] = src.channel[i + 1];
    const triaxcal::record_set_header h;
    for (auto _ : state) benchmark::DoNotOptimize(triaxcal::estimate_amplitudes(r, h));
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(4 * samples));
}
BENCHMARK(bm_estimate_amplitudes_synchronized)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
