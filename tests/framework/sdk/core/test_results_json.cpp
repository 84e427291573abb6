// The results codec (triaxcal/results_json.hpp): what the json report writes reads back to the
// same result, bit for bit, and writes again as the same text; what is not a triaxcal-results/4
// file is refused with where (line:col for bad JSON, the JSON path for a bad document).
#include "triaxcal/results_json.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "triaxcal/error.hpp"
#include "sample_results.hpp"

#include <nlohmann/json.hpp>

namespace triaxcal {
namespace {

namespace fs = std::filesystem;

using report_testing::sample_result;
using report_testing::sample_run;

std::string refusal(const std::string& text);

TEST(results_json, round_trips_bit_for_bit) {
    const std::string text = write_results_json(sample_run(), sample_result());
    const results_document d = read_results_json(text, "mem");
    EXPECT_EQ(write_results_json(d.run, d.result), text);
    const calibration_result& r = d.result;
    const calibration_result want = sample_result();
    EXPECT_EQ(r.format, "triaxcal-results/4");
    EXPECT_EQ(r.outcome, verdict::conditional_pass);
    EXPECT_EQ(r.notes, want.notes);
    EXPECT_EQ(d.run.seed, 18446744073709551615ull);
    EXPECT_EQ(d.run.dut_id, "MEMS-SIM-0001");
    EXPECT_EQ(d.run.finished_utc, "2026-12-14T00:40:00Z");
    EXPECT_EQ(d.status, "completed");
    EXPECT_EQ(d.reason, "");
    ASSERT_EQ(r.points.size(), 3u);
    const calibration_point& p = r.points[0];
    EXPECT_EQ(p.frequency_hz, 0.5);
    for (std::size_t n = 0; n < 3; ++n)
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {   // exact: the shortest round-trip form
                EXPECT_EQ(r.points[n].sensitivity[i][j], want.points[n].sensitivity[i][j]);
                EXPECT_EQ(r.points[n].phase_deg[i][j], want.points[n].phase_deg[i][j]);
            }
    EXPECT_FALSE(r.points[2].sensitivity[0][1]);   // undetermined: null
    EXPECT_FALSE(p.phase_deg[2][0]);
    EXPECT_EQ((*p.offset)[1], -1.0 / 3.0);
    EXPECT_EQ(p.condition_number, 1.0000000000000002);
    EXPECT_EQ(p.covariance, want.points[0].covariance);
    ASSERT_TRUE(p.static_fit);
    EXPECT_EQ(p.static_fit->en[1], std::nullopt);
    EXPECT_EQ(p.static_fit->en[2], -1.75);
    ASSERT_TRUE(p.uncertainty);
    EXPECT_EQ(p.uncertainty->main[1]->effective_dof, 0);   // "inf"
    EXPECT_EQ(p.uncertainty->main[2]->coverage_factor, 2.2281388519649385);
    EXPECT_FALSE(p.uncertainty->transverse[1][0]);
    EXPECT_FALSE(p.uncertainty->budget[0].axes[1]);
    EXPECT_EQ(p.uncertainty->budget[0].axes[2]->sensitivity_coefficient, -0.5);
    EXPECT_EQ(p.uncertainty->monte_carlo_trials, 1234567u);
    EXPECT_TRUE(p.uncertainty->monte_carlo[0]->passed);
    EXPECT_FALSE(p.uncertainty->monte_carlo[0]->within_precision);
    EXPECT_TRUE(p.uncertainty->monte_carlo[2]->within_precision);
    // The phases' uncertainty and their Monte Carlo check (format /4).
    EXPECT_EQ(p.uncertainty->budget[0].phase_standard_deg[0], 0.0021);
    EXPECT_FALSE(p.uncertainty->budget[0].phase_standard_deg[1]);
    ASSERT_TRUE(p.uncertainty->phase[2]);
    EXPECT_EQ(p.uncertainty->phase[2]->standard_deg, 1.0 / 3);
    EXPECT_EQ(p.uncertainty->phase[2]->effective_dof, 41.5);
    EXPECT_EQ(p.uncertainty->phase[0]->effective_dof, 0);   // "inf"
    EXPECT_FALSE(p.uncertainty->phase[1]);
    ASSERT_TRUE(p.uncertainty->monte_carlo_phase[0]);
    EXPECT_EQ(p.uncertainty->monte_carlo_phase[0]->low, -4.107);
    EXPECT_TRUE(p.uncertainty->monte_carlo_phase[0]->within_precision);
    EXPECT_FALSE(p.uncertainty->monte_carlo_phase[1]);
    EXPECT_EQ(p.temperature_c->max, 23.4);
    EXPECT_FALSE(p.humidity_percent);
    EXPECT_FALSE(r.points[2].uncertainty);
    // The decision and every conformity check, NaN (U not known) as null and back.
    ASSERT_TRUE(r.decision);
    EXPECT_EQ(r.decision->rule, want.decision->rule);
    EXPECT_EQ(r.decision->statement, want.decision->statement);
    ASSERT_EQ(r.conformity.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
        const conformity_check &c = r.conformity[k], &e = want.conformity[k];
        EXPECT_EQ(c.quantity, e.quantity);
        EXPECT_EQ(c.frequency_hz, e.frequency_hz);
        EXPECT_EQ(c.value, e.value);
        EXPECT_EQ(std::isnan(c.expanded), std::isnan(e.expanded));
        if (!std::isnan(e.expanded)) {
            EXPECT_EQ(c.expanded, e.expanded);
        }
        EXPECT_EQ(c.coverage_factor, e.coverage_factor);
        EXPECT_EQ(c.unit, e.unit);
        EXPECT_EQ(c.lower, e.lower);
        EXPECT_EQ(c.upper, e.upper);
        EXPECT_EQ(c.accept_lower, e.accept_lower);
        EXPECT_EQ(c.accept_upper, e.accept_upper);
        EXPECT_EQ(std::isnan(c.probability_of_conformity), std::isnan(e.probability_of_conformity));
        EXPECT_EQ(c.outcome, e.outcome);
    }
    EXPECT_FALSE(r.conformity[1].lower);   // the one-sided transverse limit
    // One line when asked.
    const std::string line = write_results_json(sample_run(), sample_result(), -1);
    EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1);
    EXPECT_EQ(write_results_json(read_results_json(line, "l").run, read_results_json(line, "l").result, -1), line);
}

TEST(results_json, a_partial_result_keeps_its_status_and_reason) {
    run_end end;
    end.status = "aborted";
    end.reason = "aborted: interrupted by signal 2";
    const std::string text = write_results_json(sample_run(), sample_result(), 2, end);
    const results_document d = read_results_json(text, "partial");
    EXPECT_EQ(d.status, "aborted");
    EXPECT_EQ(d.reason, "aborted: interrupted by signal 2");
    EXPECT_EQ(write_results_json(d.run, d.result, 2, run_end{d.status, d.reason}), text);
}

TEST(results_json, a_format_3_file_reads_without_the_keys_of_4) {
    // /3 had no run.finished_utc, run.status, decision or conformity: read as completed, empty.
    std::string text = write_results_json(sample_run(), sample_result());
    nlohmann::json j = nlohmann::json::parse(text);
    j["format"] = "triaxcal-results/3";
    j["run"].erase("finished_utc");
    j["run"].erase("status");
    j["run"].erase("reason");
    j.erase("decision");
    j.erase("conformity");
    j["verdict"] = "pass";
    const results_document d = read_results_json(j.dump(), "v3");
    EXPECT_EQ(d.status, "completed");
    EXPECT_TRUE(d.run.finished_utc.empty());
    EXPECT_FALSE(d.result.decision);
    EXPECT_TRUE(d.result.conformity.empty());
}

TEST(results_json, bad_conformity_and_status_are_refused_with_their_path) {
    nlohmann::json j = nlohmann::json::parse(write_results_json(sample_run(), sample_result()));
    j["conformity"][1]["verdict"] = "maybe";
    EXPECT_EQ(refusal(j.dump()), "r.json: conformity[1].verdict: \"maybe\" is not a verdict");
    j = nlohmann::json::parse(write_results_json(sample_run(), sample_result()));
    j["conformity"][0]["tolerance"] = {nullptr, nullptr};
    EXPECT_EQ(refusal(j.dump()), "r.json: conformity[0].tolerance: expected at least one tolerance limit");
    j = nlohmann::json::parse(write_results_json(sample_run(), sample_result()));
    j["run"]["status"] = "paused";
    EXPECT_EQ(refusal(j.dump()), "r.json: run.status: \"paused\" is not completed, aborted or failed");
    j = nlohmann::json::parse(write_results_json(sample_run(), sample_result()));
    j["decision"]["rule"] = "shared-risk";
    EXPECT_EQ(refusal(j.dump()),
              "r.json: decision.rule: \"shared-risk\" is not simple-acceptance or guarded-acceptance");
}

std::string refusal(const std::string& text) {
    try {
        read_results_json(text, "r.json");
    } catch (const validation_error& e) {
        return e.diagnostics().front().str();
    }
    return "";
}

TEST(results_json, refuses_what_is_not_a_results_file_and_says_where) {
    EXPECT_EQ(refusal("{\n  \"format\": \"triaxcal-results/4\",\n  oops\n}").substr(0, 12), "r.json:3:3: ");
    EXPECT_NE(refusal("[1, 2]").find("expected a JSON object"), std::string::npos);
    // A number beyond double's range (found by fuzz_results_reader: it escaped as out_of_range).
    EXPECT_EQ(refusal("{\"format\": 3.4e0962}"), "r.json: not JSON: number overflow parsing '3.4e0962'");
    EXPECT_NE(refusal("{\"format\": \"triaxcal-results/1\"}").find("\"triaxcal-results/1\" is not triaxcal-results/4"),
              std::string::npos);
    std::string text = write_results_json(sample_run(), sample_result());
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string t = text;
        const auto at = t.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return t.replace(at, from.size(), to);
    };
    EXPECT_EQ(refusal(replaced("\"verdict\": \"conditional-pass\"", "\"verdict\": \"maybe\"")),
              "r.json: verdict: \"maybe\" is not a verdict");
    EXPECT_EQ(refusal(replaced("\"records\": 4", "\"records\": \"4\"")),
              "r.json: points[0].fit.records: expected a whole number");
    EXPECT_EQ(refusal(replaced("\"frequency_hz\": 6.0", "\"frequency_hz\": null")),
              "r.json: points[2].frequency_hz: expected a number");
    EXPECT_EQ(refusal(replaced("\"unit\"", "\"units\"")), "r.json: unit: missing");
    EXPECT_EQ(refusal(replaced("\"static\": null", "\"statics\": null")), "r.json: points[1].static: missing");
    // A /3 file is read as it stands (what /4 adds is optional in it).
    EXPECT_EQ(read_results_json(replaced("\"triaxcal-results/4\"", "\"triaxcal-results/3\""), "v3.json").result.format,
              "triaxcal-results/3");
    // A /2 file has no static fit: read without it.
    std::string v2 = replaced("\"triaxcal-results/4\"", "\"triaxcal-results/2\"");
    for (auto at = v2.find("\"static\": null,"); at != std::string::npos; at = v2.find("\"static\": null,"))
        v2.erase(at, 15);
    const std::string point_notes = "\"notes\": [\"static check: S_xx(0.5 Hz) differs from S0_xx\"],";
    for (auto at = v2.find(point_notes); at != std::string::npos; at = v2.find(point_notes))
        v2.erase(at, point_notes.size());
    EXPECT_EQ(read_results_json(v2, "v2.json").result.format, "triaxcal-results/2");
    EXPECT_EQ(read_results_json(v2, "v2.json").result.points.size(), 3u);
    EXPECT_EQ(refusal(replaced("\"static\": null,", "")), "r.json: points[1].static: missing");
    EXPECT_EQ(refusal(replaced("\"effective_dof\": 62.6", "\"effective_dof\": -1")),
              "r.json: points[0].uncertainty.main.x.effective_dof: expected a positive number or \"inf\"");
}

TEST(results_json, a_file_that_is_not_regular_or_too_large_is_refused) {
    EXPECT_THROW(read_results_file("/dev/zero"), validation_error);
    EXPECT_THROW(read_results_file("/nonexistent/results.json"), validation_error);
    const fs::path f = fs::temp_directory_path() / ("triaxcal-results-" + std::to_string(::getpid()) + ".json");
    { std::ofstream(f) << write_results_json(sample_run(), sample_result()); }
    EXPECT_EQ(read_results_file(f).result.dut_id, "MEMS-SIM-0001");
    fs::resize_file(f, (256ull << 20) + 1);   // sparse
    try {
        read_results_file(f);
        ADD_FAILURE() << "a 256 MiB + 1 file was read";
    } catch (const validation_error& e) {
        EXPECT_NE(std::string(e.what()).find("larger than 256 MiB"), std::string::npos) << e.what();
    }
    fs::remove(f);
}

// A /3 file has no phase keys, no within_precision, no decision: read as none and false.
TEST(results_json, a_version_3_file_reads_without_phase_uncertainty) {
    nlohmann::json j = nlohmann::json::parse(write_results_json(sample_run(), sample_result()));
    j["format"] = "triaxcal-results/3";
    auto& u = j["points"][0]["uncertainty"];
    u.erase("phase");
    u.erase("monte_carlo_phase");
    for (auto& row : u["budget"]) row.erase("phase_standard_deg");
    for (const char* a : {"x", "z"}) u["monte_carlo"][a].erase("within_precision");
    // Nor what /4 adds beside the phase: the decision, the conformity checks, the run's end.
    j.erase("decision");
    j.erase("conformity");
    for (const char* k : {"finished_utc", "status", "reason"}) j["run"].erase(k);
    const results_document d = read_results_json(j.dump(), "v3.json");
    const point_uncertainty& pu = *d.result.points[0].uncertainty;
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_FALSE(pu.phase[i]);
        EXPECT_FALSE(pu.monte_carlo_phase[i]);
        EXPECT_FALSE(pu.budget[0].phase_standard_deg[i]);
    }
    EXPECT_FALSE(pu.monte_carlo[2]->within_precision);
    EXPECT_TRUE(pu.monte_carlo[0]->passed);
    EXPECT_FALSE(d.result.decision);
    EXPECT_TRUE(d.result.conformity.empty());
    EXPECT_EQ(d.run.finished_utc, "");
}

}  // namespace
}  // namespace triaxcal
