// The rotary stage turns only the clamp's alpha: a procedure needing another mounting is refused
// before anything moves at that mounting, with the reason, and the run stops safely.
#include <gtest/gtest.h>

#include <fstream>

#include "run_support.hpp"

namespace triaxcal::emulated {
namespace {

TEST(EmulatedBench, StageRefusesAnAxisMounting) {
    const emulated_run r =
        run_procedure({}, source("procedures/method1-axis.yaml"), "emulated.yaml", own_clock_dut);
    EXPECT_EQ(r.host.code, 4) << r.host.err;
    EXPECT_NE(r.host.err.find("error: positioner (modbus-positioner, modbus+tcp://127.0.0.1:"),
              std::string::npos)
        << r.host.err;
    EXPECT_NE(r.host.err.find("reaches only clamp mountings"), std::string::npos) << r.host.err;
    EXPECT_EQ(records_on_disk(r.out), 0);
}

TEST(EmulatedBench, StageRefusesAnotherTheta) {
    // Method 3 at theta = 40 deg: the clamp on the stage is built at 35 deg.
    const fs::path dir = fresh_dir("theta");
    std::string text = read_text(source("procedures/method3-matrix.yaml"));
    for (std::size_t at; (at = text.find("theta_deg: 35")) != std::string::npos;)
        text.replace(at, 13, "theta_deg: 40");
    for (std::size_t at; (at = text.find("../examples/")) != std::string::npos;)
        text.replace(at, 12, source("examples/"));
    const fs::path procedure = dir / "method3-theta40.yaml";
    std::ofstream(procedure) << text;
    const emulated_run r = run_procedure({}, procedure.string(), "emulated.yaml", own_clock_dut);
    EXPECT_EQ(r.host.code, 4) << r.host.err;
    EXPECT_NE(r.host.err.find("cannot reach theta = 40 deg: the clamp on the stage is fixed at "
                              "theta = 35 deg (clamp_theta_deg)"),
              std::string::npos)
        << r.host.err;
    EXPECT_EQ(records_on_disk(r.out), 0);
}

}  // namespace
}  // namespace triaxcal::emulated
