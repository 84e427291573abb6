// The table model through the world API: steady state, ramps, interlock, harmonic content.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_signals.hpp"
#include "triaxcal/error.hpp"
#include "triaxcal/sim/world.hpp"

namespace triaxcal::sim {
namespace {

using testing::phasor;
constexpr double pi = std::numbers::pi;

table_settings sim_bench(double distortion = 0, double transverse = 0) {
    table_settings s;
    s.limits = {0.30, 0.8, 30, 0.1, 50};  // examples/benches/sim.yaml
    s.distortion_percent = distortion;
    s.transverse_percent = transverse;
    return s;
}

TEST(table, steady_state_is_the_commanded_cosine_and_its_exact_integrals) {
    world w("table-steady");
    w.attach_exciter(sim_bench(), 1, "exciter");
    const double f = 2, a = 3, w0 = 2 * pi * f, t_on = 1.0;
    EXPECT_EQ(w.start(t_on, {f, a, 2.0}), t_on + 2.0);
    for (double t = 3.0; t < 10.0; t += 0.0137) {
        const kinematics k = w.table_motion(t);
        const double th = w0 * (t - t_on);
        // Same arithmetic as the model up to summation order: 1e-12 m/s² on 3 m/s².
        EXPECT_NEAR(k.acceleration[0], a * std::cos(th), 1e-12) << t;
        EXPECT_NEAR(k.velocity[0], a / w0 * std::sin(th), 1e-12) << t;
        EXPECT_NEAR(k.displacement[0], -a / (w0 * w0) * std::cos(th), 1e-12) << t;
        for (int axis : {1, 2}) {  // no transverse motion configured: exactly none
            EXPECT_EQ(k.acceleration[axis], 0.0);
            EXPECT_EQ(k.displacement[axis], 0.0);
        }
    }
}

TEST(table, ramp_starts_from_rest_and_velocity_is_the_derivative_of_displacement) {
    world w("table-ramp");
    w.attach_exciter(sim_bench(0.5, 0.1), 2, "exciter");
    const double ramp = 2.0;
    w.start(0.0, {1.5, 2.0, ramp});
    const kinematics at_on = w.table_motion(0.0);
    EXPECT_EQ(at_on.displacement[0], 0.0);  // envelope 0 and e' = 0 at the ramp start
    EXPECT_EQ(at_on.velocity[0], 0.0);
    // Central differences through the ramp-up, full amplitude and the ramp-down (no sample
    // within h of a ramp boundary, where e'' jumps). Truncation h^2/6 |x'''| with
    // |x'''| <~ 2 w a = 40 m/s^3 gives 7e-8 m/s; for the acceleration h^2/6 |v'''| with
    // |v'''| <~ 2 w^2 a = 360 m/s^4 gives 6e-7 m/s^2. Rounding is ~1e-12.
    w.ramp_down(5.0);
    const double h = 1e-4;
    for (double t = 0.05; t < 7.0; t += 0.0731) {
        const kinematics k = w.table_motion(t);
        const kinematics lo = w.table_motion(t - h), hi = w.table_motion(t + h);
        for (int axis = 0; axis < 3; ++axis) {
            EXPECT_NEAR((hi.displacement[axis] - lo.displacement[axis]) / (2 * h), k.velocity[axis],
                        1e-7);
            EXPECT_NEAR((hi.velocity[axis] - lo.velocity[axis]) / (2 * h), k.acceleration[axis],
                        1e-6);
        }
    }
}

TEST(table, raised_cosine_envelope_half_way_up) {
    world w("table-envelope");
    w.attach_exciter(sim_bench(), 8, "exciter");
    const double a = 2.0, w0 = 2 * pi * 1.5, ramp = 2.0;
    w.start(0.0, {1.5, a, ramp});
    // At s = T/2: e = 1/2, e' = (π/T)/2, e'' = 0, so x = x_ss/2 and v = e'·x_ss + v_ss/2.
    const double t = 1.0;
    const double x_ss = -a / (w0 * w0) * std::cos(w0 * t), v_ss = a / w0 * std::sin(w0 * t);
    const kinematics k = w.table_motion(t);
    EXPECT_NEAR(k.displacement[0], 0.5 * x_ss, 1e-15);
    EXPECT_NEAR(k.velocity[0], 0.5 * pi / ramp * x_ss + 0.5 * v_ss, 1e-14);
}

TEST(table, ramp_down_waits_until_rest_and_is_a_noop_at_rest) {
    world w("table-down");
    w.attach_exciter(sim_bench(), 3, "exciter");
    EXPECT_TRUE(w.at_rest(0.0));
    EXPECT_EQ(w.ramp_down(0.0), 0.0);  // from rest: nothing to wait for
    EXPECT_EQ(w.start(0.0, {1, 1, 2.0}), 2.0);
    EXPECT_FALSE(w.at_rest(1.0));
    EXPECT_EQ(w.ramp_down(10.0), 12.0);
    EXPECT_FALSE(w.at_rest(11.9));
    EXPECT_TRUE(w.at_rest(12.0));
    const kinematics k = w.table_motion(12.5);
    EXPECT_EQ(k.displacement[0], 0.0);
    EXPECT_EQ(k.velocity[0], 0.0);
    EXPECT_EQ(w.ramp_down(20.0), 20.0);
}

TEST(table, start_while_running_ramps_down_first) {
    world w("table-restart");
    w.attach_exciter(sim_bench(), 4, "exciter");
    EXPECT_EQ(w.start(0.0, {1, 1, 2.0}), 2.0);
    // Ramp down 2 s from the running point, then up 2 s.
    EXPECT_EQ(w.start(10.0, {2, 1, 2.0}), 14.0);
    EXPECT_EQ(w.table_motion(12.0).displacement[0], 0.0);  // at rest between the two runs
    EXPECT_NEAR(w.table_motion(20.0).acceleration[0], std::cos(2 * pi * 2 * (20.0 - 12.0)), 1e-12);
}

TEST(table, emergency_stop_removes_the_motion_at_once) {
    world w("table-estop");
    w.attach_exciter(sim_bench(), 5, "exciter");
    w.start(0.0, {1, 1, 2.0});
    w.emergency_stop(5.0);
    EXPECT_TRUE(w.at_rest(5.0));
    EXPECT_NE(w.table_motion(4.999).displacement[0], 0.0);
    EXPECT_EQ(w.table_motion(5.0).displacement[0], 0.0);
    EXPECT_EQ(w.ramp_down(6.0), 6.0);
}

void expect_refused(world& w, const excitation& e, const std::string& limit,
                    const std::string& number) {
    try {
        w.start(0.0, e);
        ADD_FAILURE() << "not refused: " << e.frequency_hz << " Hz, " << e.acceleration_mps2;
    } catch (const instrument_error& err) {
        EXPECT_EQ(err.instrument(), "exciter");
        const std::string what = err.what();
        EXPECT_NE(what.find(limit), std::string::npos) << what;
        EXPECT_NE(what.find(number), std::string::npos) << what;
    }
    EXPECT_TRUE(w.at_rest(0.0));
}

TEST(table, interlock_refuses_each_limit_naming_it_and_the_numbers) {
    world w("table-interlock");
    w.attach_exciter(sim_bench(), 6, "exciter");
    // 0.2 Hz at 1 m/s²: A/ω² = 0.633 m > 0.15 m.
    expect_refused(w, {0.2, 1.0, 2.0}, "limit.stroke_m", "0.633257");
    // 2 Hz at 12 m/s²: 0.0760 m is fine, 0.955 m/s is not.
    expect_refused(w, {2.0, 12.0, 2.0}, "limit.velocity_mps", "0.95493");
    // 10 Hz at 35 m/s²: 0.557 m/s is fine, 35 m/s² is not.
    expect_refused(w, {10.0, 35.0, 2.0}, "limit.acceleration_mps2", "35");
    expect_refused(w, {60.0, 1.0, 2.0}, "limit.max_frequency_hz", "60");
    expect_refused(w, {0.05, 0.001, 2.0}, "limit.min_frequency_hz", "0.05");
    // A point clipped exactly to the stroke by the preflight passes.
    const double w02 = 2 * pi * 0.2;
    EXPECT_NO_THROW(w.start(0.0, {0.2, 0.15 * w02 * w02, 2.0}));
}

TEST(table, distortion_and_transverse_motion_at_the_stated_levels) {
    world w("table-harmonics");
    w.attach_exciter(sim_bench(0.5, 0.1), 7, "exciter");
    const double f = 1, a = 2;
    const double full = w.start(0.0, {f, a, 2.0});
    std::vector<double> t, ax, ay, az, vx;
    for (int k = 0; k < 10000; ++k) {  // 10 periods at 1 kHz
        t.push_back(full + k / 1000.0);
        const kinematics m = w.table_motion(t.back());
        ax.push_back(m.acceleration[0]);
        ay.push_back(m.acceleration[1]);
        az.push_back(m.acceleration[2]);
        vx.push_back(m.velocity[0]);
    }
    // Exact discrete orthogonality over 10 periods: only rounding, 1e-12 relative.
    const double h = 0.005 / std::sqrt(2.0);
    EXPECT_NEAR(std::abs(phasor(t, ax, f)), a, 1e-12 * a);
    EXPECT_NEAR(std::abs(phasor(t, ax, 2 * f)), h * a, 1e-12 * a);
    EXPECT_NEAR(std::abs(phasor(t, ax, 3 * f)), h * a, 1e-12 * a);
    EXPECT_NEAR(std::hypot(std::abs(phasor(t, ax, 2 * f)), std::abs(phasor(t, ax, 3 * f))),
                0.005 * a, 1e-12 * a);
    EXPECT_NEAR(std::abs(phasor(t, ay, f)), 0.001 * a, 1e-12 * a);
    EXPECT_NEAR(std::abs(phasor(t, az, f)), 0.001 * a, 1e-12 * a);
    // The velocity carries the same harmonics, divided by nω.
    const double w0 = 2 * pi * f;
    EXPECT_NEAR(std::abs(phasor(t, vx, 2 * f)), h * a / (2 * w0), 1e-12 * a);
    EXPECT_NEAR(std::abs(phasor(t, vx, 3 * f)), h * a / (3 * w0), 1e-12 * a);
}

TEST(table, harmonic_phases_are_drawn_from_the_seed) {
    auto phases = [](std::uint64_t seed) {
        world w("table-seed");
        w.attach_exciter(sim_bench(0.5, 0.1), stream_seed(seed, "exciter"), "exciter");
        w.start(0.0, {1, 1, 1.0});
        std::vector<double> out;
        for (double t = 1.0; t < 2.0; t += 0.01) out.push_back(w.table_motion(t).acceleration[1]);
        return out;
    };
    EXPECT_EQ(phases(42), phases(42));
    EXPECT_NE(phases(42), phases(43));
}

}  // namespace
}  // namespace triaxcal::sim
