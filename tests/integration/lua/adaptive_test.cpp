// procedures/adaptive-matrix.lua: each point repeated until the Type A relative uncertainty of
// its amplitude ratios is below the target (0.05 %), at least 3 and at most 12 times. Checked
// from the record set it wrote, with the SDK's own fits: every point stopped at the first
// repeat that reached the target, and the fixed plan it prints (the most repeats any point
// needed, everywhere) takes longer than the adaptive run did.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>

#include "lua_run_support.hpp"
#include "recordset/recordset_io.hpp"
#include "run_helpers.hpp"
#include "triaxcal/method_support.hpp"

using namespace triaxcal;
using namespace triaxcal::it;

namespace {

/// The largest relative Type A uncertainty s/√n/|mean| over the three axes of `ratios`.
double worst_u_rel(const std::vector<std::array<double, 3>>& ratios) {
    const double n = static_cast<double>(ratios.size());
    double worst = 0;
    for (std::size_t i = 0; i < 3; ++i) {
        double mean = 0, ss = 0;
        for (const auto& r : ratios) mean += r[i] / n;
        for (const auto& r : ratios) ss += (r[i] - mean) * (r[i] - mean);
        worst = std::max(worst, std::sqrt(ss / (n - 1)) / std::sqrt(n) / std::abs(mean));
    }
    return worst;
}

}  // namespace

TEST(adaptive_matrix, reaches_the_target_everywhere_with_less_bench_time_than_a_fixed_plan) {
    scratch dir("adaptive");
    const auto out = dir.path() / "run";
    const auto r = triaxcal_cli({"run", source("procedures/adaptive-matrix.lua"), "--yes", "--seed",
                                 "4", "--out", out.string()});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    std::smatch m;
    const std::regex line(
        "target 0.05 %: adaptive plan ([0-9.]+) s of bench time, fixed plan \\(([0-9]+) repeats "
        "everywhere\\) ([0-9.]+) s");
    ASSERT_TRUE(std::regex_search(r.out, m, line)) << r.out;
    const double adaptive_s = std::stod(m[1]), fixed_s = std::stod(m[3]);
    const int fixed_repeats = std::stoi(m[2]);
    EXPECT_LT(adaptive_s, fixed_s);

    const record_set rs = recordset::read(out);
    std::map<std::pair<int, double>, std::vector<std::array<double, 3>>> points;
    for (const auto& rec : rs.records) {
        const auto a = estimate_amplitudes(rec, rs.header, amplitude_estimator::sine_fit);
        const auto w = transfer_phasors(a, rec.mount, rs.header.nominal_sensitivity);
        std::array<double, 3> ratio{};
        for (std::size_t i = 0; i < 3; ++i) ratio[i] = to_signed_polar(w[i]).modulus;
        points[{rec.mounting_index, rec.frequency_hz}].push_back(ratio);
    }
    ASSERT_EQ(points.size(), 20u) << "4 positions x 5 frequencies";
    constexpr double target = 0.0005;
    int most = 0;
    double added_s = 0;  // what the fixed plan adds: the missing repeats, 10 periods each
    std::vector<int> repeats;
    for (const auto& [key, ratios] : points) {
        const int n = static_cast<int>(ratios.size());
        SCOPED_TRACE("mounting " + std::to_string(key.first) + ", " + std::to_string(key.second) +
                     " Hz");
        ASSERT_GE(n, 3);
        ASSERT_LE(n, 12);
        // The same numbers the script computed: exact comparisons, no tolerance needed.
        EXPECT_LT(worst_u_rel(ratios), target);
        for (int k = 3; k < n; ++k)
            EXPECT_GE(worst_u_rel({ratios.begin(), ratios.begin() + k}), target)
                << "stopped late: " << k << " repeats already reached the target";
        most = std::max(most, n);
        repeats.push_back(n);
    }
    for (const auto& [key, ratios] : points)
        added_s += (most - static_cast<int>(ratios.size())) * 10.0 / key.second;
    EXPECT_EQ(fixed_repeats, most);
    // Printed to 0.1 s.
    EXPECT_NEAR(fixed_s - adaptive_s, added_s, 0.1);
    // The points differ in what they need, which is what the adaptive plan saves on.
    EXPECT_LT(*std::min_element(repeats.begin(), repeats.end()), most);
}
