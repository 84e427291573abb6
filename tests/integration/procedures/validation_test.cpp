// Bad input is refused before anything moves, with every error located; clipping is said.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_helpers.hpp"

using namespace triaxcal::it;
namespace fs = std::filesystem;

TEST(validate, shipped_procedures_are_valid) {
    for (const char* p : {"method1-axis.yaml", "method2-clamp.yaml", "method3-matrix.yaml"}) {
        const auto r = triaxcal_cli({"validate", source(std::string("procedures/") + p)});
        EXPECT_EQ(r.code, 0) << p << "\n" << r.err;
    }
    const auto r = triaxcal_cli({"validate", source("procedures/method3-matrix.yaml")});
    EXPECT_NE(r.out.find("clipped"), std::string::npos) << "the 0.2 Hz point is clipped and said so:\n" << r.out;
    EXPECT_EQ(triaxcal_cli({"validate", source("examples/benches/sim.yaml")}).code, 0);
    EXPECT_EQ(triaxcal_cli({"validate", source("examples/duts/piezo-sim.yaml")}).code, 0);
}

TEST(validate, a_bad_procedure_is_refused_with_every_error_and_nothing_moves) {
    const fs::path dir = temp_dir("bad");
    fs::create_directories(dir);
    const fs::path file = dir / "bad.yaml";
    std::ofstream(file) << "format: triaxcal-procedure/1\n"
                           "name: bad\n"
                           "method: matrix-lsq\n"
                           "bench: " << source("examples/benches/sim.yaml") << "\n"
                           "dut: " << source("examples/duts/mems-sim.yaml") << "\n"
                           "mountings:\n"
                           "  - {fixture: clamp, theta_deg: 35, alpha_deg: ninety}\n"   // line 7
                           "  - {fixture: clamp, theta_deg: 35, alpha_deg: 135}\n"
                           "  - {fixture: clamp, theta_deg: 35, alpha_deg: 225}\n"
                           "  - {fixture: clamp, theta_deg: 35, alpha_deg: 315}\n"
                           "excitation:\n"
                           "  frequncies_hz: [0.2, 1]\n"                                  // line 12
                           "  amplitude: {acceleration_mps2: 1.0}\n"
                           "  acquire_periods: 10\n";
    const fs::path out = dir / "out";
    const auto r = triaxcal_cli({"run", file.string(), "--yes", "--out", out.string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(file.string() + ":7:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("alpha_deg"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(file.string() + ":12:3: excitation.frequncies_hz"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("frequencies_hz"), std::string::npos) << "suggestion:\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << "nothing is written when the procedure is refused";
}

TEST(validate, bench_limits_refuse_unless_clipping_is_asked) {
    const fs::path dir = temp_dir("limits");
    fs::create_directories(dir);
    auto write = [&](const char* name, const char* on_limit) {
        const fs::path file = dir / name;
        std::ofstream(file) << "format: triaxcal-procedure/1\n"
                               "name: low\n"
                               "method: tilted-clamp\n"
                               "bench: " << source("examples/benches/sim.yaml") << "\n"
                               "dut: " << source("examples/duts/mems-sim.yaml") << "\n"
                               "mountings: [{fixture: clamp, theta_deg: 35, alpha_deg: 45}]\n"
                               "excitation:\n"
                               "  frequencies_hz: [0.2, 1]\n"                           // line 8
                               "  amplitude: {acceleration_mps2: 1.0}\n"
                               "  acquire_periods: 2\n"
                               "  on_limit: " << on_limit << "\n";
        return file;
    };
    const auto refused = triaxcal_cli({"validate", write("refuse.yaml", "refuse").string()});
    EXPECT_EQ(refused.code, 2);
    EXPECT_NE(refused.err.find("refuse.yaml:8:"), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find("0.633"), std::string::npos) << "0.2 Hz at 1 m/s² needs 0.633 m:\n" << refused.err;
    const auto clipped = triaxcal_cli({"validate", write("clip.yaml", "clip").string()});
    EXPECT_EQ(clipped.code, 0) << clipped.err;
    EXPECT_NE(clipped.out.find("clipped to 0.237"), std::string::npos) << clipped.out;
}
