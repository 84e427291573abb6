// The world: one per bench id, released with its last holder; the reference channel as the DAQ
// digitises it.
#include "triaxcal/sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_signals.hpp"
#include "triaxcal/error.hpp"

namespace triaxcal::sim {
namespace {

constexpr double pi = std::numbers::pi;

table_settings sim_bench() {
    table_settings s;
    s.limits = {0.30, 0.8, 30, 0.1, 50};
    return s;
}

TEST(world, one_world_per_bench_released_with_its_last_holder) {
    std::weak_ptr<world> weak;
    {
        const auto a = world::attach("bench-registry-a");
        const auto a2 = world::attach("bench-registry-a");
        const auto b = world::attach("bench-registry-b");
        EXPECT_EQ(a.get(), a2.get());
        EXPECT_NE(a.get(), b.get());
        EXPECT_EQ(world::find("bench-registry-a").get(), a.get());
        EXPECT_EQ(a->bench_id(), "bench-registry-a");
        weak = a;
    }
    EXPECT_TRUE(weak.expired());
    EXPECT_EQ(world::find("bench-registry-a"), nullptr);
    EXPECT_EQ(world::find("bench-registry-b"), nullptr);
}

TEST(world, two_benches_are_independent) {
    const auto a = world::attach("bench-indep-a");
    const auto b = world::attach("bench-indep-b");
    a->attach_exciter(sim_bench(), 1, "exciter");
    b->attach_exciter(sim_bench(), 1, "exciter");
    a->start(0.0, {1, 1, 1.0});
    a->set_mounting(clamp_mounting(35, 45), clamp_mounting(35, 45));
    EXPECT_FALSE(a->at_rest(5.0));
    EXPECT_TRUE(b->at_rest(5.0));
    EXPECT_EQ(b->table_motion(5.0).acceleration[0], 0.0);
    EXPECT_NEAR(a->table_motion(5.0).acceleration[0], 1.0, 1e-12);  // cos(2π·5) = 1
    EXPECT_EQ(b->actual_mounting().motion, (vec3{1, 0, 0}));        // default: x along the motion
}

TEST(world, second_exciter_on_one_bench_is_refused) {
    world w("bench-two-exciters");
    w.attach_exciter(sim_bench(), 1, "exciter");
    EXPECT_THROW(w.attach_exciter(sim_bench(), 2, "exciter"), instrument_error);
    w.detach_exciter();
    EXPECT_NO_THROW(w.attach_exciter(sim_bench(), 2, "exciter"));
}

TEST(world, reference_needs_a_vibrometer_and_a_daq) {
    world w("bench-no-reference");
    EXPECT_THROW(w.acquire_reference(0, 1, "daq"), instrument_error);
    w.attach_daq({}, "daq");
    EXPECT_THROW(w.acquire_reference(0, 1, "daq"), instrument_error);
    w.attach_vibrometer({0}, 1, "reference");
    EXPECT_NO_THROW(w.acquire_reference(0, 1, "daq"));
}

TEST(world, reference_is_the_table_velocity_on_the_daq_grid) {
    world w("bench-reference");
    w.attach_exciter(sim_bench(), 1, "exciter");
    w.attach_vibrometer({0}, 2, "reference");
    daq_settings d;
    d.sample_rate_hz = 1000;
    d.bits = 24;
    d.range_v = 10;
    d.scale_v_per_mps = 2;
    w.attach_daq(d, "daq");
    const double full = w.start(0.0, {2, 5, 2.0});
    const reference_acquisition r = w.acquire_reference(full + 1, 2.0, "daq");
    ASSERT_EQ(r.block.t.size(), 2000u);
    EXPECT_EQ(r.clipped, 0u);
    const double step = 2 * 10 / std::ldexp(1.0, 24) / 2;  // volts step over the 2 V per m/s scale
    for (std::size_t k = 0; k < r.block.t.size(); ++k) {
        EXPECT_EQ(r.block.t[k], full + 1 + static_cast<double>(k) / 1000.0);
        // Converter error at most half a step; the value is a whole number of steps.
        EXPECT_NEAR(r.block.ref[k], w.table_motion(r.block.t[k]).velocity[0], 0.5 * step + 1e-15);
        const double codes = r.block.ref[k] / step;
        EXPECT_NEAR(codes, std::round(codes), 1e-6);
    }
}

TEST(world, reference_clips_at_the_daq_range) {
    world w("bench-clip");
    w.attach_exciter(sim_bench(), 1, "exciter");
    w.attach_vibrometer({0}, 2, "reference");
    daq_settings d;
    d.range_v = 0.1;
    d.bits = 16;
    w.attach_daq(d, "daq");
    const double full = w.start(0.0, {1, 1.5, 1.0});  // peak velocity 0.239 m/s = 0.239 V
    const reference_acquisition r = w.acquire_reference(full, 1.0, "daq");
    const double top = (std::ldexp(1.0, 15) - 1) * d.step_v(),
                 bottom = -std::ldexp(1.0, 15) * d.step_v();
    double hi = -1, lo = 1;
    for (double v : r.block.ref) hi = std::max(hi, v), lo = std::min(lo, v);
    EXPECT_EQ(hi, top);
    EXPECT_EQ(lo, bottom);
    // |v| = 0.239·|sin| > 0.1 for 1 − (2/π)·asin(0.419) = 72.5 % of the period: ~725 of 1000.
    EXPECT_GT(r.clipped, 715u);
    EXPECT_LT(r.clipped, 735u);
}

TEST(world, vibrometer_noise_at_the_stated_rms) {
    world w("bench-noise");
    w.attach_vibrometer({2.0e-6}, stream_seed(7, "reference"), "reference");
    daq_settings d;
    d.bits = 32;  // step 4.7e-9 m/s: quantization noise 1.4e-9 rms, negligible
    w.attach_daq(d, "daq");
    const reference_acquisition r = w.acquire_reference(0, 20.0, "daq");  // table at rest
    // The rms of N = 20000 Gaussian samples has a relative standard deviation 1/√(2N) = 0.5 %;
    // 5 standard deviations is 2.5 %. The mean has standard deviation σ/√N = 1.4e-8.
    EXPECT_NEAR(testing::rms_about_mean(r.block.ref), 2.0e-6, 0.025 * 2.0e-6);
    EXPECT_NEAR(testing::mean(r.block.ref), 0.0, 5 * 2.0e-6 / std::sqrt(20000.0));
}

TEST(world, daq_settings_are_checked) {
    world w("bench-daq-check");
    daq_settings d;
    d.bits = 40;
    EXPECT_THROW(w.attach_daq(d, "daq"), instrument_error);
    d.bits = 24;
    d.range_v = 0;
    EXPECT_THROW(w.attach_daq(d, "daq"), instrument_error);
}

TEST(random, streams_are_reproducible_and_roles_independent) {
    random_stream a(5, "dut"), b(5, "dut"), c(5, "daq"), d(6, "dut");
    int same_c = 0, same_d = 0;
    for (int i = 0; i < 1000; ++i) {
        const double x = a.gaussian();
        EXPECT_EQ(x, b.gaussian());
        same_c += x == c.gaussian();
        same_d += x == d.gaussian();
    }
    EXPECT_EQ(same_c, 0);
    EXPECT_EQ(same_d, 0);
    // Sample correlation of two independent streams of 10^5 draws: standard deviation
    // 1/√N = 0.0032; 5 of them is 0.016.
    random_stream p(9, "dut"), q(9, "positioner");
    double sxy = 0, sxx = 0, syy = 0;
    for (int i = 0; i < 100000; ++i) {
        const double x = p.gaussian(), y = q.gaussian();
        sxy += x * y, sxx += x * x, syy += y * y;
    }
    EXPECT_LT(std::abs(sxy / std::sqrt(sxx * syy)), 0.016);
    EXPECT_NEAR(sxx / 100000, 1.0, 5 * std::sqrt(2.0 / 100000));  // variance 1, sd √(2/N)
}

}  // namespace
}  // namespace triaxcal::sim
