// The coverage study of issue #3: seeded calibrations per method on the simulated bench (mounting
// misalignment drawn within the stated tolerance at every mounting, and the simulated noise);
// for each main sensitivity, is the simulated truth inside value ± U? The fraction of covered
// main sensitivities should be the coverage probability, 95.45 %.
//
//   coverage_study --runs N [--strict] [--method ID]
//
// Without --strict (CI, N = 100: 300 main sensitivities per method) the fraction must lie within
// 4 binomial standard deviations of 95.45 % (±4.8 % at N = 100) — a correct evaluation fails
// this about once in 16 000 runs, a wrong k or a missing contribution fails it at once. With
// --strict (N = 500, benchmarks/coverage_study.sh) the 93–98 % window applies.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "run_helpers.hpp"

namespace it = triaxcal::it;

namespace {

struct study {
    std::string method, procedure, dut;   ///< procedure under coverage/, DUT under the source tree
};

int run_study(const study& s, int runs, bool strict) {
    const std::string proc = it::source("tests/integration/uncertainty/coverage/" + s.procedure);
    const triaxcal::dut_description dut = it::load_dut_file(s.dut);
    static const char* const axis[] = {"x", "y", "z"};
    int covered = 0, total = 0;
    double mean_u = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int seed = 1; seed <= runs; ++seed) {
        const auto dir = it::temp_dir("coverage-" + s.method);
        const auto r = it::triaxcal_cli({"run", proc, "--out", dir.string(), "--seed", std::to_string(seed),
                                         "--yes", "--quiet"});
        if (r.code != 0) {
            std::fprintf(stderr, "%s seed %d: exit %d\n%s\n%s\n", s.method.c_str(), seed, r.code,
                         r.out.c_str(), r.err.c_str());
            return 1;
        }
        const auto j = it::read_json(dir / "results.json");
        for (const auto& p : j["points"]) {
            const double f = p["frequency_hz"].get<double>();
            for (int i = 0; i < 3; ++i) {
                const auto truth_c = it::expected_transfer(dut, i, i, f);
                const double truth = std::abs(truth_c) * (truth_c.real() < 0 ? -1 : 1);
                const double value = p["sensitivity"][i][i].get<double>();
                const auto& m = p["uncertainty"]["main"][axis[i]];
                const double U = m["expanded_relative"].get<double>() * std::abs(value);
                mean_u += m["relative_standard"].get<double>();
                ++total;
                covered += std::abs(value - truth) <= U ? 1 : 0;
            }
        }
        std::filesystem::remove_all(dir);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double p = 0.9545;
    const double fraction = double(covered) / total;
    const double sigma = std::sqrt(p * (1 - p) / total);
    const double low = strict ? 0.93 : p - 4 * sigma, high = strict ? 0.98 : std::min(1.0, p + 4 * sigma);
    const bool ok = fraction >= low && fraction <= high;
    std::printf("%-13s %4d runs, %4d main sensitivities: %5.2f %% covered (accept %.2f–%.2f %%), "
                "mean u_c %.3g %%, %.1f s  %s\n",
                s.method.c_str(), runs, total, 100 * fraction, 100 * low, 100 * high,
                100 * mean_u / total, seconds, ok ? "ok" : "FAILED");
    return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    int runs = 100;
    bool strict = false;
    std::string only;
    for (int a = 1; a < argc; ++a) {
        const std::string arg = argv[a];
        if (arg == "--runs" && a + 1 < argc) runs = std::stoi(argv[++a]);
        else if (arg == "--strict") strict = true;
        else if (arg == "--method" && a + 1 < argc) only = argv[++a];
        else {
            std::fprintf(stderr, "usage: coverage_study [--runs N] [--strict] [--method ID]\n");
            return 2;
        }
    }
    const study studies[] = {
        {"axis-by-axis", "axis.yaml", "examples/duts/mems-sim.yaml"},
        {"tilted-clamp", "clamp.yaml", "tests/integration/uncertainty/coverage/mems-diagonal.yaml"},
        {"matrix-lsq", "matrix.yaml", "examples/duts/mems-sim.yaml"}};
    int failed = 0;
    for (const auto& s : studies)
        if (only.empty() || only == s.method) failed += run_study(s, runs, strict);
    return failed == 0 ? 0 : 1;
}
