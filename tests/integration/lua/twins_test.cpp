// Each shipped Lua procedure and its YAML twin, run with the same seed on the simulated bench,
// write the same results.json — byte for byte once the two fields that name the run rather
// than its result are removed: run.procedure (the file name, .yaml or .lua) and
// run.started_utc (the time stamp). Their records are the same bytes too: one sequencer drove
// the same instrument calls in the same order.
#include <gtest/gtest.h>

#include "lua_run_support.hpp"
#include "run_helpers.hpp"

using namespace triaxcal::it;

namespace {

struct twin {
    const char* procedure;
    const char* dut;
};

std::string name_of(const ::testing::TestParamInfo<twin>& info) {
    std::string s = std::string(info.param.procedure) + "_" + info.param.dut;
    for (auto& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return s;
}

class twins : public ::testing::TestWithParam<twin> {};

}  // namespace

TEST_P(twins, write_identical_results) {
    const auto [name, dut] = GetParam();
    scratch dir("twins");
    const auto run = [&](const std::string& ext) {
        const auto out = dir.path() / ext;
        const auto r = triaxcal_cli({"run", source("procedures/" + std::string(name) + "." + ext),
                                     "--dut", source(std::string("examples/duts/") + dut), "--yes",
                                     "--quiet", "--seed", "11", "--out", out.string()});
        EXPECT_TRUE(r.code == 0 || r.code == 1) << ext << "\n" << r.out << r.err;
        return out;
    };
    const auto yaml = run("yaml");
    const auto lua = run("lua");
    const std::string from_yaml = results_without_run_names(yaml / "results.json");
    ASSERT_NE(from_yaml.find("\"points\""), std::string::npos) << from_yaml;
    EXPECT_EQ(from_yaml, results_without_run_names(lua / "results.json"));
    // What was removed is only what names the run.
    EXPECT_NE(read_text(lua / "results.json").find(".lua\""), std::string::npos);
    EXPECT_NE(read_text(yaml / "results.json").find(".yaml\""), std::string::npos);

    const auto records = tree(yaml / "records");
    ASSERT_FALSE(records.empty());
    EXPECT_EQ(tree(lua / "records"), records);
    for (const auto& f : records)
        EXPECT_EQ(read_text(yaml / "records" / f), read_text(lua / "records" / f)) << f;
    // The bench did the same things at the same bench times.
    EXPECT_EQ(read_text(yaml / "journal.log").substr(read_text(yaml / "journal.log").find('\n')),
              read_text(lua / "journal.log").substr(read_text(lua / "journal.log").find('\n')));
}

INSTANTIATE_TEST_SUITE_P(shipped, twins,
                         ::testing::Values(twin{"method1-axis", "mems-sim.yaml"},
                                           twin{"method2-clamp", "mems-sim.yaml"},
                                           twin{"method3-matrix", "mems-sim.yaml"},
                                           twin{"method3-matrix", "mems-own-clock.yaml"},
                                           twin{"method1-axis", "piezo-sim.yaml"}),
                         name_of);
