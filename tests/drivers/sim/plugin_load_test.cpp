// The sim plugins as the host really loads them: manifests found by the registry, the example
// bench file checked against them, libraries dlopen'd. Every plugin library links the one
// libtriaxcal_sim.so, so all roles of the bench (and this test) see one world.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>

#include "procedure/loader.hpp"
#include "registry/registry.hpp"
#include "test_host.hpp"
#include "triaxcal/error.hpp"
#include "triaxcal/sim/world.hpp"

namespace triaxcal::sim {
namespace {

const std::string source_dir = TRIAXCAL_SOURCE_DIR;

registry::plugin_registry& plugins() {
    static registry::plugin_registry r(
        {std::string(TRIAXCAL_BINARY_DIR) + "/lib/triaxcal/plugins"});
    return r;
}

TEST(sim_plugins, manifests_declare_their_roles_and_the_reserved_limits) {
    const std::vector<std::pair<std::string, std::string>> expected{
        {"sim-exciter", "exciter"},
        {"sim-vibrometer", "reference"},
        {"sim-daq", "daq"},
        {"sim-dut", "dut"},
        {"sim-positioner", "positioner"},
        {"operator-prompt", "positioner"}};
    for (const auto& [id, role] : expected) {
        const registry::manifest* m = plugins().find(id, "instrument");
        ASSERT_NE(m, nullptr) << id;
        EXPECT_EQ(m->roles, std::vector<std::string>{role}) << id;
    }
    const registry::manifest* ex = plugins().find("sim-exciter", "instrument");
    for (const std::string name :
         {"limit.stroke_m", "limit.velocity_mps", "limit.acceleration_mps2",
          "limit.min_frequency_hz", "limit.max_frequency_hz"}) {
        const auto it = std::find_if(ex->parameters.begin(), ex->parameters.end(),
                                     [&](const auto& p) { return p.name == name; });
        ASSERT_NE(it, ex->parameters.end()) << name;
        EXPECT_TRUE(it->default_value.has_value()) << name;
    }
}

TEST(sim_plugins, example_bench_runs_on_the_loaded_plugins_sharing_one_world) {
    const procedure::bench_description bench =
        procedure::load_bench(source_dir + "/examples/benches/sim.yaml", plugins());
    const dut_description dut = procedure::load_dut(source_dir + "/examples/duts/mems-sim.yaml");
    testing::test_host host;
    std::map<std::string, std::shared_ptr<instrument>> roles;
    unsigned long long seed = 1;
    for (const auto& [role, binding] : bench.roles) {
        instrument_context c;
        c.role = role;
        c.bench_id = bench.id;
        c.settings = binding.settings;
        c.dut = &dut;
        c.seed = seed++;
        c.host = &host;
        roles[role] = plugins().make_instrument(binding.plugin, c);
        roles[role]->open();
    }
    auto* exc = dynamic_cast<exciter*>(roles.at("exciter").get());
    auto* acq = dynamic_cast<daq*>(roles.at("daq").get());
    auto* dr = dynamic_cast<dut_reader*>(roles.at("dut").get());
    auto* pos = dynamic_cast<positioner*>(roles.at("positioner").get());
    ASSERT_TRUE(exc && acq && dr && pos);

    const std::shared_ptr<world> w = world::find(bench.id);  // made by the plugins, seen here
    ASSERT_NE(w, nullptr);
    EXPECT_EQ(w->exciter_settings().limits.stroke_m, 0.30);  // bench.yaml limits arrived
    EXPECT_EQ(w->exciter_settings().distortion_percent, 0.5);
    EXPECT_EQ(w->daq()->scale_v_per_mps, 1.0);  // manifest default filled in
    pos->mount(clamp_mounting(35, 45), "clamp position 1");
    EXPECT_NEAR(dot(w->actual_mounting().motion, clamp_mounting(35, 45).motion), 1.0, 1e-6);
    EXPECT_THROW(exc->start({0.2, 1.0, bench.ramp_s}), instrument_error);  // stroke interlock
    exc->start({1.0, 1.0, bench.ramp_s});
    EXPECT_EQ(host.now(), bench.ramp_s);
    acq->arm(2.0);
    dr->arm(2.0);
    host.wait(2.0);
    const daq_block r = acq->fetch();
    const dut_block d = dr->fetch();
    EXPECT_EQ(r.t.size(), 2000u);
    EXPECT_EQ(d.t, r.t);
    exc->ramp_down();
    for (auto& [role, obj] : roles) obj->close();
    roles.clear();
    const std::weak_ptr<world> weak = w;
    EXPECT_EQ(weak.use_count(), 1);  // only this test's reference is left
}

}  // namespace
}  // namespace triaxcal::sim
