// The sim instrument plugins driven as the sequencer drives them, on the bench of
// examples/benches/sim.yaml.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "dut_duts.hpp"
#include "sim_instruments.hpp"
#include "test_signals.hpp"
#include "triaxcal/error.hpp"

namespace triaxcal::sim {
namespace {

using testing::sim_instruments;
constexpr double pi = std::numbers::pi;

TEST(sim_bench, exciter_waits_for_its_ramps) {
    sim_instruments b("bench-ramps", testing::mems_sim(), 1);
    b.exciter.ramp_down();  // at rest: no-op, no time passes
    EXPECT_EQ(b.host.now(), 0.0);
    b.exciter.start({1, 1, 2.0});
    EXPECT_EQ(b.host.now(), 2.0);  // returns at full amplitude
    EXPECT_NEAR(b.exciter.world()->table_motion(5.0).acceleration[0], 1.0,
                0.01);  // ±1 % harmonics, transverse
    b.exciter.start({2, 1, 2.0});
    EXPECT_EQ(b.host.now(), 6.0);  // ramp down from the running point, then up
    b.exciter.ramp_down();
    EXPECT_EQ(b.host.now(), 8.0);
    EXPECT_TRUE(b.exciter.world()->at_rest(b.host.now()));
}

TEST(sim_bench, interlock_refuses_through_the_plugin) {
    sim_instruments b("bench-interlock", testing::mems_sim(), 1);
    try {
        b.exciter.start({0.2, 1.0, 2.0});
        ADD_FAILURE() << "0.2 Hz at 1 m/s^2 needs 0.63 m of displacement amplitude";
    } catch (const instrument_error& e) {
        EXPECT_EQ(e.instrument(), "exciter");
        EXPECT_NE(std::string(e.what()).find("limit.stroke_m"), std::string::npos) << e.what();
    }
    EXPECT_EQ(b.host.now(), 0.0);
    EXPECT_TRUE(b.exciter.world()->at_rest(0.0));
}

TEST(sim_bench, closing_a_moving_exciter_stops_it_and_warns) {
    sim_instruments b("bench-close", testing::mems_sim(), 1);
    b.exciter.start({1, 1, 2.0});
    b.exciter.close();
    EXPECT_TRUE(b.exciter.world()->at_rest(b.host.now()));
    ASSERT_EQ(b.host.warnings.size(), 1u);
}

TEST(sim_bench, synchronized_dut_shares_the_daq_time_base_and_reference_is_velocity) {
    sim_instruments b("bench-sync", testing::mems_sim(), 1);
    EXPECT_EQ(b.reference.quantity(), reference_quantity::velocity);
    EXPECT_EQ(b.reference.unit(), "m/s");
    EXPECT_EQ(b.daq.sample_rate_hz(), 1000.0);
    b.positioner.mount(axis_mounting("x", "z"), "put x along the motion");
    const double f = 1, a = 2;
    b.exciter.start({f, a, 2.0});
    b.host.wait(3.0);
    const auto [ref, dut] = b.acquire(10.0);
    ASSERT_EQ(ref.t.size(), 10000u);
    EXPECT_EQ(dut.t, ref.t);
    EXPECT_TRUE(dut.synchronized);
    // 10 whole periods: the DFT separates the harmonics exactly; left are vibrometer noise
    // σ = 2e-6 and quantization (step 1.2e-6 m/s, rms 3.4e-7), whose phasor error has a
    // standard deviation √(σ² + q²/12)·√(2/N) = 2.9e-8 m/s: 5 of them, 1.5e-7.
    const double v_amp = a / (2 * pi * f);
    EXPECT_NEAR(std::abs(testing::phasor(ref.t, ref.ref, f)), v_amp, 1.5e-7);
}

TEST(sim_bench, fetch_needs_arm_and_the_whole_duration) {
    sim_instruments b("bench-fetch", testing::mems_sim(), 1);
    EXPECT_THROW(b.daq.fetch(), instrument_error);
    EXPECT_THROW(b.dut.fetch(), instrument_error);
    b.daq.arm(1.0);
    b.dut.arm(1.0);
    b.host.wait(0.5);
    EXPECT_THROW(b.daq.fetch(), instrument_error);
    EXPECT_THROW(b.dut.fetch(), instrument_error);
    b.host.wait(0.5);
    EXPECT_EQ(b.daq.fetch().t.size(), 1000u);
    EXPECT_EQ(b.dut.fetch().t.size(), 1000u);
    EXPECT_THROW(b.daq.arm(0.0), instrument_error);
}

/// Rotation angles (R = Rz·Ry·Rx) taking the nominal triad (m, u, m×u) to the actual one.
vec3 mounting_error_angles(const mounting& nominal, const mounting& actual) {
    const std::array<vec3, 3> n{nominal.motion, nominal.up, cross(nominal.motion, nominal.up)};
    const std::array<vec3, 3> a{actual.motion, actual.up, cross(actual.motion, actual.up)};
    mat3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) r[i][j] += a[k][i] * n[k][j];
    return {std::atan2(r[2][1], r[2][2]), -std::asin(r[2][0]), std::atan2(r[1][0], r[0][0])};
}

TEST(sim_bench, positioner_mounting_errors_within_tolerance_and_reproducible) {
    const mounting nominal = clamp_mounting(35, 45);
    auto mounts = [&](const std::string& id, unsigned long long seed) {
        sim_instruments b(id, testing::mems_sim(), seed);
        std::vector<mounting> out;
        for (int i = 0; i < 200; ++i) {
            b.positioner.mount(nominal, "clamp position 1");
            out.push_back(b.positioner.world()->actual_mounting());
            EXPECT_EQ(b.positioner.world()->nominal_mounting()->label, nominal.label);
        }
        EXPECT_EQ(b.host.prompts.size(), 200u);
        EXPECT_EQ(b.host.prompts.front(), "clamp position 1");
        return out;
    };
    const std::vector<mounting> first = mounts("bench-mount-a", 5);
    const double tol = 0.05 * pi / 180;
    double largest = 0;
    for (const mounting& m : first) {
        const vec3 angles = mounting_error_angles(nominal, m);
        for (double e : angles) {
            EXPECT_LE(std::abs(e), tol * (1 + 1e-9));  // uniform in ±tolerance (rounding 1e-9)
            largest = std::max(largest, std::abs(e));
        }
        EXPECT_NEAR(dot(m.motion, m.up), 0.0, 1e-15);  // still a rigid mounting
    }
    // 600 uniform draws: P(all below 0.9·tol) = 0.9^600 ≈ 2e-28.
    EXPECT_GT(largest, 0.9 * tol);
    const std::vector<mounting> again = mounts("bench-mount-b", 5);
    const std::vector<mounting> other = mounts("bench-mount-c", 6);
    for (std::size_t i = 0; i < first.size(); ++i) {
        EXPECT_EQ(again[i].motion, first[i].motion);
        EXPECT_EQ(again[i].up, first[i].up);
    }
    EXPECT_NE(other[0].motion, first[0].motion);
}

TEST(sim_bench, positioner_refuses_while_the_table_moves) {
    sim_instruments b("bench-mount-moving", testing::mems_sim(), 1);
    b.exciter.start({1, 1, 2.0});
    EXPECT_THROW(b.positioner.mount(axis_mounting("y", "z"), ""), instrument_error);
    EXPECT_TRUE(b.host.prompts.empty());
    b.exciter.ramp_down();
    b.positioner.mount(axis_mounting("y", "z"), "");
    ASSERT_EQ(b.host.prompts.size(), 1u);
    EXPECT_EQ(b.host.prompts[0], "Mount the DUT: " + axis_mounting("y", "z").label);
}

TEST(sim_bench, same_seed_bit_identical_samples_other_seed_different) {
    auto record = [](const std::string& id, unsigned long long seed) {
        sim_instruments b(id, testing::mems_sim(), seed);
        b.positioner.mount(clamp_mounting(35, 45), "clamp");
        b.exciter.start({2, 1, 2.0});
        b.host.wait(1.5);
        return b.acquire(5.0);
    };
    const auto a = record("bench-seed-a", 77), again = record("bench-seed-b", 77),
               other = record("bench-seed-c", 78);
    EXPECT_EQ(a.first.ref, again.first.ref);
    EXPECT_EQ(a.second.xyz, again.second.xyz);
    EXPECT_NE(a.first.ref, other.first.ref);
    EXPECT_NE(a.second.xyz, other.second.xyz);
}

TEST(sim_bench, world_released_when_its_instruments_are_destroyed) {
    {
        sim_instruments b("bench-lifetime", testing::mems_sim(), 1);
        EXPECT_EQ(world::find("bench-lifetime").get(), b.exciter.world().get());
        EXPECT_EQ(b.dut.world().get(), b.positioner.world().get());
    }
    EXPECT_EQ(world::find("bench-lifetime"), nullptr);
}

TEST(sim_bench, sim_dut_refuses_a_real_dut) {
    testing::test_host host;
    dut_description real = testing::mems_sim();
    real.simulation.reset();
    instruments::sim_dut dut(testing::context("dut", "bench-real-dut", {}, 1, &real, &host));
    try {
        dut.open();
        ADD_FAILURE() << "opened a DUT without simulation";
    } catch (const instrument_error& e) {
        EXPECT_EQ(e.instrument(), "dut");
        EXPECT_NE(std::string(e.what()).find("not a simulated DUT"), std::string::npos);
    }
    instruments::sim_dut none(testing::context("dut", "bench-real-dut", {}, 1, nullptr, &host));
    EXPECT_THROW(none.open(), instrument_error);
}

TEST(sim_bench, operator_prompt_shows_the_instruction_label_and_vectors) {
    testing::test_host host;
    instruments::operator_prompt p(testing::context("positioner", "", {}, 0, nullptr, &host));
    p.open();
    p.mount(clamp_mounting(35, 45), "Clamp position 1 of 4");
    ASSERT_EQ(host.prompts.size(), 1u);
    const std::string& text = host.prompts[0];
    for (const std::string& part :
         std::vector<std::string>{"Clamp position 1 of 4", clamp_mounting(35, 45).label,
                                  "[-0.5792, -0.5792, 0.5736]", "[0.4056, 0.4056, 0.8192]"})
        EXPECT_NE(text.find(part), std::string::npos) << part << " in\n" << text;
    p.close();
}

TEST(sim_bench, identities_describe_the_simulated_instruments) {
    sim_instruments b("bench-identity", testing::mems_own_clock(), 1);
    EXPECT_NE(b.exciter.identity().find("stroke 0.3 m"), std::string::npos) << b.exciter.identity();
    EXPECT_NE(b.reference.identity().find("2e-06 m/s rms"), std::string::npos);
    EXPECT_NE(b.daq.identity().find("24 bit"), std::string::npos);
    EXPECT_NE(b.dut.identity().find("own clock at 400 Hz"), std::string::npos) << b.dut.identity();
    EXPECT_NE(b.positioner.identity().find("0.05 deg"), std::string::npos);
}

// A Method-3 run as the sequencer makes it (4 clamp positions × 5 frequencies, settle 3 and
// acquire 10 periods at 1 kHz, 0.2 Hz clipped to the stroke), timed.
TEST(sim_bench, method3_run_simulates_quickly_and_keeps_bench_time) {
    const auto wall = std::chrono::steady_clock::now();
    sim_instruments b("bench-m3", testing::mems_sim(), 2024);
    const std::vector<double> freqs{0.2, 0.5, 1, 2, 6};
    const double ramp = 2.0;
    double expected_time = 0;
    std::size_t samples = 0, expected_samples = 0;
    for (double alpha : {45.0, 135.0, 225.0, 315.0}) {
        b.positioner.mount(clamp_mounting(35, alpha), "clamp");
        bool running = false;
        for (double f : freqs) {
            const double w0 = 2 * pi * f;
            const double a = std::min(1.0, 0.15 * w0 * w0);  // the preflight's stroke clip
            b.exciter.start({f, a, ramp});
            b.host.wait(3 / f);
            const auto [ref, dut] = b.acquire(10 / f);
            EXPECT_EQ(dut.t, ref.t);
            samples += ref.t.size();
            expected_samples += static_cast<std::size_t>(std::llround(10 / f * 1000));
            expected_time += (running ? 2 * ramp : ramp) + 3 / f + 10 / f;
            running = true;
        }
        b.exciter.ramp_down();
        expected_time += ramp;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    std::cout << "[ timing ] Method-3 sized run: " << samples << " samples (4 channels), "
              << b.host.now() << " s of bench time simulated in " << seconds * 1e3 << " ms\n";
    EXPECT_EQ(samples, expected_samples);            // 4 × 86 667
    EXPECT_NEAR(b.host.now(), expected_time, 1e-9);  // bench time accounted exactly
    EXPECT_TRUE(b.host.warnings.empty());            // nothing clipped
}

}  // namespace
}  // namespace triaxcal::sim
