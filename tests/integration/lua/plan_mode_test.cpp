// Plan mode: `validate x.lua` runs the script against the simulated plan and lists its steps
// with their lines; `run x.lua` plans first, so a step beyond the bench's limits is refused at
// its script line before anything moves — no output directory, no record set.
#include <gtest/gtest.h>

#include "lua_run_support.hpp"
#include "run_helpers.hpp"

using namespace triaxcal::it;
namespace fs = std::filesystem;

TEST(plan_mode, catches_a_bench_limit_violation_on_its_line_before_anything_moves) {
    scratch dir("limit");
    const fs::path script = dir.write(
        "sweep.lua", sim_procedure("tilted-clamp") +                                   // line 1
                         "mount{fixture = 'clamp', theta_deg = 35, alpha_deg = 45}\n"  // 2
                         "for _, f in ipairs{1, 0.2, 2} do\n"                          // 3
                         "  excite{frequency_hz = f, acceleration_mps2 = 1}\n"         // 4
                         "  acquire{periods = 2}\n"                                    // 5
                         "end\n"                                                       // 6
                         "excite{frequency_hz = 80, acceleration_mps2 = 1}\n"          // 7
                         "acquire{periods = 2}\n");
    const fs::path out = dir.path() / "run";
    const auto r = triaxcal_cli({"run", script.string(), "--yes", "--out", out.string()});
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    // Both problems in one pass, each at its line, in the words of the YAML preflight.
    EXPECT_NE(r.err.find(script.string() +
                         ":4: excite: 0.2 Hz: 1 m/s^2 needs 0.633 m displacement amplitude "
                         "(stroke 0.3 m allows 0.15 m); lower the amplitude or pass on_limit = "
                         "\"clip\" (0.237 m/s^2 here)"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(script.string() +
                         ":7: excite: 80 Hz is outside the exciter's frequency range [0.1, 50] Hz"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("2 errors"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "nothing moved, nothing was created";

    const auto v = triaxcal_cli({"validate", script.string()});
    EXPECT_EQ(v.code, 2);
    EXPECT_EQ(v.err, r.err) << "validate says the same";
}

TEST(plan_mode, lists_every_step_with_its_line_and_says_what_it_clips) {
    scratch dir("list");
    const fs::path script =
        dir.write("clip.lua", sim_procedure("tilted-clamp", "on_limit = 'clip'") +
                                  "mount{fixture = 'clamp', theta_deg = 35, alpha_deg = 45}\n"  // 2
                                  "excite{frequency_hz = 0.2, acceleration_mps2 = 1}\n"         // 3
                                  "for i = 1, 2 do acquire{periods = 1} end\n"                  // 4
                                  "prompt('check the cable')\n");                               // 5
    const auto v = triaxcal_cli({"validate", script.string()});
    ASSERT_EQ(v.code, 0) << v.err;
    const std::string at = script.string();
    for (const std::string& line : std::vector<std::string>{
             "[  1/8] mount     mounting 1: clamp theta=35 deg, alpha=45 deg  (" + at + ":2)",
             "[  2/8] excite    0.2 Hz at 0.2369 m/s^2, settle 0 s  (" + at + ":3)",
             "[  3/8] acquire   0.2 Hz, 5 s  (" + at + ":4)",
             "[  4/8] acquire   0.2 Hz, 5 s, repeat 2  (" + at + ":4)",
             "[  5/8] prompt    check the cable  (" + at + ":5)", "[  6/8] ramp-down ramp down",
             "[  7/8] analyze   tilted-clamp", "[  8/8] report    json"})
        EXPECT_NE(v.out.find(line), std::string::npos) << line << "\n" << v.out;
    EXPECT_NE(v.out.find("note: 0.2 Hz: 1 m/s^2 needs 0.633 m displacement amplitude (stroke "
                         "0.3 m allows 0.15 m); clipped to 0.237 m/s^2"),
              std::string::npos)
        << v.out;
    // 1 mounting, 1 point; bench time: 2 s ramp up, 2 × 5 s, 2 s ramp down.
    EXPECT_NE(v.out.find("1 mountings, 1 excitation points, 8 steps, 14 s of bench time"),
              std::string::npos)
        << v.out;
}

TEST(plan_mode, refuses_mountings_the_method_cannot_use_and_bad_arguments_at_their_lines) {
    scratch dir("args");
    const auto check = [&](const std::string& body, const std::string& expected) {
        const fs::path script = dir.write("args.lua", sim_procedure("matrix-lsq") + body);
        const auto v = triaxcal_cli({"validate", script.string()});
        EXPECT_EQ(v.code, 2) << body;
        EXPECT_NE(v.err.find(script.string() + expected), std::string::npos) << v.err;
    };
    // matrix-lsq needs 4 positions: said at the line that asked for the analysis (the
    // procedure{} line when the analysis is the implicit one at the end).
    check(
        "mount{fixture = 'clamp', theta_deg = 35, alpha_deg = 45}\n"
        "excite{frequency_hz = 1, acceleration_mps2 = 1}\n"
        "acquire{periods = 1}\n",
        ":1: mountings: matrix-lsq needs at least 4 mountings, got 1");
    check("mount{fixture = 'clamp', theta_deg = 120, alpha_deg = 45}\n",
          ":2: mount.theta_deg: expected a number in [-90, 90], got 120");
    check("mount{fixture = 'clamp', theta_deg = '35', alpha_deg = 45}\n",
          ":2: mount.theta_deg: expected a number in [-90, 90], got \"35\"");
    check(
        "mount{fixture = 'clamp', theta_deg = 35, alpha_deg = 45}\n"
        "excite{frequncy_hz = 1, acceleration_mps2 = 1}\n",
        ":3: excite.frequncy_hz: unknown key 'frequncy_hz'; did you mean 'frequency_hz'?");
    check("excite{frequency_hz = 1, acceleration_mps2 = 1}\n", ":2: excite: mount{...} first");
    check(
        "mount{fixture = 'clamp', theta_deg = 35, alpha_deg = 45}\n"
        "excite{frequency_hz = 1, acceleration_mps2 = 1, velocity_mps = 0.1}\n",
        ":3: excite.velocity_mps: give exactly one of acceleration_mps2, velocity_mps or "
        "displacement_m");
}

TEST(plan_mode, script_errors_read_like_diagnostics_with_a_traceback) {
    scratch dir("errors");
    const fs::path syntax = dir.write("syntax.lua", sim_procedure("tilted-clamp") + "mount{\n");
    const auto s = triaxcal_cli({"validate", syntax.string()});
    EXPECT_EQ(s.code, 2);
    // The end of the file is on line 3, after mount{'s newline.
    EXPECT_NE(s.err.find(syntax.string() + ":3: unexpected symbol near <eof>"), std::string::npos)
        << s.err;
    const fs::path runtime = dir.write(
        "runtime.lua", sim_procedure("tilted-clamp") +
                           "local function helper() return bench.no_such.field end\n"  // 2
                           "helper()\n");                                              // 3
    const auto r = triaxcal_cli({"validate", runtime.string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(runtime.string() + ":2: attempt to index a nil value (field 'no_such')"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("stack traceback:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(runtime.string() + ":3: in main chunk"), std::string::npos) << r.err;
    const fs::path missing = dir.write("missing.lua", "print('no procedure')\n");
    const auto m = triaxcal_cli({"validate", missing.string()});
    EXPECT_EQ(m.code, 2);
    EXPECT_NE(m.err.find(missing.string() + ": the script never calls procedure{...}"),
              std::string::npos)
        << m.err;
}

TEST(plan_mode, a_script_cannot_raise_the_bench_limits_it_is_checked_against) {
    scratch dir("raise");
    const fs::path script =
        dir.write("raise.lua", sim_procedure("tilted-clamp") +
                                   "pcall(function() bench.limits.stroke_m = 10 end)\n"
                                   "pcall(rawset, bench.limits, 'stroke_m', 10)\n"
                                   "mount{fixture = 'clamp', theta_deg = 35, alpha_deg = 45}\n"
                                   "excite{frequency_hz = 0.2, acceleration_mps2 = 1}\n"  // line 5
                                   "acquire{periods = 1}\n");
    const fs::path out = dir.path() / "run";
    const auto r = triaxcal_cli({"run", script.string(), "--yes", "--out", out.string()});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(script.string() + ":5: excite: 0.2 Hz: 1 m/s^2 needs 0.633 m"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out));
}
