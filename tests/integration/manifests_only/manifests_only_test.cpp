// `triaxcal plugins` and `triaxcal validate` must not dlopen any plugin: checked in
// /proc/self/maps after running both in-process (the test binary sits in build/bin and finds
// the build tree's plugins exactly as the triaxcal executable does).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "cli/commands.hpp"

namespace {

std::string mapped_plugins() {
    std::ifstream maps("/proc/self/maps");
    std::string line, found;
    while (std::getline(maps, line))
        if (line.find("/triaxcal/plugins/") != std::string::npos) found += line + "\n";
    return found;
}

int cli(const std::vector<std::string>& args, std::string& out) {
    std::istringstream in;
    std::ostringstream o, e;
    const int code = triaxcal::cli::main(args, in, o, e);
    out = o.str() + e.str();
    return code;
}

}  // namespace

TEST(manifests_only, listing_and_validating_load_no_library) {
    ASSERT_EQ(mapped_plugins(), "");
    std::string out;
    ASSERT_EQ(cli({"plugins"}, out), 0) << out;
    EXPECT_NE(out.find("matrix-lsq"), std::string::npos) << out;
    EXPECT_NE(out.find("sim-exciter"), std::string::npos) << out;
    for (const char* p : {"method1-axis.yaml", "method2-clamp.yaml", "method3-matrix.yaml"}) {
        ASSERT_EQ(cli({"validate", std::string(TRIAXCAL_SOURCE_DIR) + "/procedures/" + p}, out), 0) << out;
    }
    EXPECT_EQ(mapped_plugins(), "") << "a plugin library was loaded by plugins/validate";
    // Control: running analysis does load one, so the check above can fail.
    ASSERT_NE(cli({"run", std::string(TRIAXCAL_SOURCE_DIR) + "/procedures/method2-clamp.yaml", "--yes",
                   "--quiet", "--out", ::testing::TempDir() + "/manifests-only-" + std::to_string(::getpid())},
                  out), 2) << out;
    EXPECT_NE(mapped_plugins(), "");
}
