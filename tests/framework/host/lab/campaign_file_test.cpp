// Campaign files (docs/campaigns.md): a good file read whole; every kind of malformed file
// refused with each problem at its file:line:col; the items resolved against the store on both
// engines (unknown, retired and reference assets refused, a query matching nothing refused).
#include <gtest/gtest.h>

#include <fstream>

#include "lab/assets.hpp"
#include "lab/campaign_file.hpp"
#include "store/database.hpp"
#include "store_fixture.hpp"

namespace triaxcal::test {
namespace {

namespace fs = std::filesystem;

const registry::plugin_registry& plugins() {
    static const registry::plugin_registry r(registry::plugin_registry::default_search_path());
    return r;
}

/// A campaign file beside the source tree's examples, so its relative paths resolve.
std::string campaign_path() {
    return (fs::path(TRIAXCAL_SOURCE_DIR) / "examples/campaigns/test.yaml").string();
}

std::string messages_of(const std::string& text) {
    try {
        lab::parse_campaign(text, campaign_path(), plugins());
    } catch (const validation_error& e) {
        std::string all;
        for (const auto& d : e.diagnostics()) all += d.str() + "\n";
        return all;
    }
    return "";
}

const std::string good = R"(format: triaxcal-campaign/1
id: Q-1
name: a batch
duts:
  - {asset: A-1, dut: ../duts/mems-sim.yaml}
  - A-2
dut_files:
  MEMS-3: ../duts/mems-sim.yaml
procedure: qualification-sweep.yaml
bench: ../benches/sim.yaml
limits: {main_tolerance_percent: 3, transverse_max_percent: 2, offset_max: 0.4, decision_rule: guarded, guard_factor: 0.5}
reports: [json, csv]
)";

TEST(campaign_file, a_good_file_is_read_whole) {
    const auto d = lab::parse_campaign(good, campaign_path(), plugins());
    EXPECT_EQ(d.id, "Q-1");
    EXPECT_EQ(d.name, "a batch");
    ASSERT_EQ(d.duts.size(), 2u);
    EXPECT_EQ(d.duts[0].asset, "A-1");
    EXPECT_EQ(fs::path(d.duts[0].dut_file).filename(), "mems-sim.yaml");
    EXPECT_EQ(d.duts[1].asset, "A-2");
    EXPECT_TRUE(d.duts[1].dut_file.empty());
    EXPECT_EQ(d.duts[1].where.line, 6);
    ASSERT_EQ(d.dut_files.count("MEMS-3"), 1u);
    EXPECT_EQ(fs::path(d.procedure).filename(), "qualification-sweep.yaml");
    EXPECT_TRUE(d.limits_given);
    EXPECT_EQ(*d.limits.main_tolerance_percent, 3);
    EXPECT_EQ(*d.limits.transverse_max_percent, 2);
    EXPECT_EQ(*d.limits.offset_max, 0.4);
    EXPECT_EQ(d.limits.rule, procedure::decision_rule::guarded);
    EXPECT_EQ(d.limits.guard_factor, 0.5);
    ASSERT_TRUE(d.reports_given);
    ASSERT_EQ(d.reports.size(), 2u);
    EXPECT_EQ(d.reports[1].format, "csv");
    EXPECT_EQ(d.file_sha256.size(), 64u);
}

TEST(campaign_file, every_problem_is_reported_at_its_place) {
    const std::string f = campaign_path();
    const std::string m = messages_of(R"(format: triaxcal-campaign/1
id: "has space"
duts:
  - {asset: A-1, dut: ../duts/nope.yaml}
  - A-1
  - [1, 2]
  - {asset: ""}
dut_files: {MEMS-3: missing.yaml}
procedure: ../../procedures/qualification.txt
bench: ../benches/sim.yaml
limits: {main_tolerance_percent: -3, decision_rule: lenient, guard_factor: 1}
reports: [json, pdff]
colour: red
)");
    for (const std::string& want :
         {f + ":2:5: id: must not contain spaces",
          f + ":4:23: duts[0].dut: file not found",
          f + ":5:5: duts[1]: asset A-1 is listed twice",
          f + ":6:5: duts[2]: expected an asset id or {asset: ID, dut: FILE}",
          f + ":7:13: duts[3].asset: must not be empty",
          f + ":8:21: dut_files.MEMS-3: file not found",
          f + ":9:12: procedure: file not found",
          f + ":11:34: limits.main_tolerance_percent:",
          f + ":11:53: limits.decision_rule:",
          f + ":11:76: limits.guard_factor: a guard factor needs decision_rule: guarded",
          f + ":12:17: reports[1]: unknown report 'pdff'; did you mean 'pdf'?",
          f + ":13:1: colour: unknown key"})
        EXPECT_NE(m.find(want), std::string::npos) << want << "\n--- got:\n" << m;
}

TEST(campaign_file, missing_keys_wrong_format_and_bad_yaml_are_refused) {
    const std::string f = campaign_path();
    std::string m = messages_of("format: triaxcal-campaign/1\nname: x\n");
    for (const char* key : {"id", "duts", "procedure", "bench"})
        EXPECT_NE(m.find(std::string(key) + ": missing required key"), std::string::npos) << key << m;
    m = messages_of("format: triaxcal-procedure/1\nid: x\n");
    EXPECT_NE(m.find(f + ":1:9: format:"), std::string::npos) << m;
    m = messages_of("format: triaxcal-campaign/1\nid: [unclosed\n");
    EXPECT_NE(m.find(f + ":"), std::string::npos) << m;
    m = messages_of("format: triaxcal-campaign/1\nid: q\nduts: []\nprocedure: qualification-sweep.yaml\n"
                    "bench: ../benches/sim.yaml\nlimits: {decision_rule: simple}\n");
    EXPECT_NE(m.find(f + ":3:7: duts: expected at least one asset"), std::string::npos) << m;
    EXPECT_NE(m.find(f + ":6:9: limits: names no limit"), std::string::npos) << m;
    m = messages_of("format: triaxcal-campaign/1\nid: q\nduts: [A]\nprocedure: ../assets/assets.csv\n"
                    "bench: ../benches/sim.yaml\n");
    EXPECT_NE(m.find(f + ":4:12: procedure: expected a YAML (*.yaml) or Lua (*.lua) procedure"),
              std::string::npos) << m;
    m = messages_of("format: triaxcal-campaign/1\nid: q\nduts: {query: {}}\nprocedure: "
                    "qualification-sweep.yaml\nbench: ../benches/sim.yaml\n");
    EXPECT_NE(m.find(f + ":3:15: duts.query: a query needs at least one of"), std::string::npos) << m;
}

class campaign_items : public store_test {};

TEST_P(campaign_items, listed_and_queried_assets_resolve_in_order_with_their_dut_files) {
    auto db = store::database::open(locator);
    const auto make = [](const std::string& id, const std::string& model, const std::string& kind) {
        lab::asset a;
        a.id = id;
        a.serial = "SN-" + id;
        a.model = model;
        a.kind = kind;
        a.manufacturer = "Acme";
        a.owner = "plant";
        a.location = "hall";
        return a;
    };
    lab::add_assets(*db, {make("A-2", "MEMS-3", "dut"), make("A-1", "MEMS-3", "dut"),
                          make("P-1", "PZ", "dut"), make("R-1", "LDV", "reference"),
                          make("A-9", "MEMS-3", "dut")});
    lab::retire_asset(*db, "A-9", "broken");
    auto items = lab::resolve_campaign_items(*db, lab::parse_campaign(good, campaign_path(), plugins()));
    ASSERT_EQ(items.size(), 2u);
    EXPECT_EQ(items[0].asset_id, "A-1");
    EXPECT_EQ(items[1].asset_id, "A-2");
    EXPECT_EQ(items[1].position, 2);
    EXPECT_EQ(fs::path(items[1].dut_file).filename(), "mems-sim.yaml");  // by model

    const std::string query = R"(format: triaxcal-campaign/1
id: Q-2
duts: {query: {model: MEMS-3}}
dut_files: {MEMS-3: ../duts/mems-sim.yaml}
procedure: qualification-sweep.yaml
bench: ../benches/sim.yaml
)";
    items = lab::resolve_campaign_items(*db, lab::parse_campaign(query, campaign_path(), plugins()));
    ASSERT_EQ(items.size(), 2u);  // A-9 is retired
    EXPECT_EQ(items[0].asset_id, "A-1");
    EXPECT_EQ(items[1].asset_id, "A-2");

    const auto refused = [&](const std::string& text) {
        try {
            lab::resolve_campaign_items(*db, lab::parse_campaign(text, campaign_path(), plugins()));
        } catch (const validation_error& e) {
            std::string all;
            for (const auto& d : e.diagnostics()) all += d.str() + "\n";
            return all;
        }
        return std::string();
    };
    const std::string head = "format: triaxcal-campaign/1\nid: Q-3\nprocedure: qualification-sweep.yaml\n"
                             "bench: ../benches/sim.yaml\n";
    const std::string f = campaign_path();
    std::string m = refused(head + "duts: [A-1, A-3, A-9, R-1, P-1]\n");
    EXPECT_NE(m.find(f + ":5:8: duts: no DUT file for asset A-1 (model \"MEMS-3\")"), std::string::npos) << m;
    EXPECT_NE(m.find(f + ":5:13: duts: no asset \"A-3\""), std::string::npos) << m;
    EXPECT_NE(m.find(f + ":5:18: duts: asset A-9 is retired"), std::string::npos) << m;
    EXPECT_NE(m.find(f + ":5:23: duts: asset R-1 is a reference instrument, not a DUT"), std::string::npos) << m;
    EXPECT_NE(m.find(f + ":5:28: duts: no DUT file for asset P-1"), std::string::npos) << m;
    m = refused(head + "duts: {query: {model: MEMS-3, location: nowhere}}\n");
    EXPECT_NE(m.find(f + ":5:15: duts.query: matches no asset of"), std::string::npos) << m;
    EXPECT_NE(m.find("model \"MEMS-3\", location \"nowhere\""), std::string::npos) << m;
}

INSTANTIATE_TEST_SUITE_P(engines, campaign_items,
                         testing::Values(engine_param::sqlite, engine_param::postgresql), engine_name);

}  // namespace
}  // namespace triaxcal::test
