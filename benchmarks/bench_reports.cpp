// Writing the reports of a 20-frequency calibration (0.2 to 20 Hz, every entry of the matrix
// with its uncertainty, a three-row budget, a decision with two conformity checks, a record per
// frequency in the run's directory), each format through its plugin as the host loads it:
// json, csv, dcc (validated against the schema before writing), html (with the two end records
// plotted) and pdf, and all five one after the other as one run's report stage does.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "registry/registry.hpp"
#include "sample_results.hpp"

namespace {

namespace fs = std::filesystem;

triaxcal::registry::plugin_registry& plugins() {
    static triaxcal::registry::plugin_registry r(
        {fs::path(TRIAXCAL_BINARY_DIR) / TRIAXCAL_PLUGIN_SUBDIR});
    return r;
}

std::shared_ptr<triaxcal::report> make(const std::string& id) {
    triaxcal::parameter_map m;
    const std::string lab = std::string(TRIAXCAL_SOURCE_DIR) + "/examples/lab.yaml";
    if (id == "dcc" || id == "pdf") m.set("lab", lab);
    if (id == "pdf") m.set("issue_date", "2026-12-14");
    return plugins().make_report(id, m);
}

struct fixture {
    fs::path dir =
        fs::temp_directory_path() / ("triaxcal-bench-reports-" + std::to_string(::getpid()));
    triaxcal::run_info run = triaxcal::report_testing::certificate_run(dir);
    triaxcal::calibration_result result = triaxcal::report_testing::certificate_result(20);
    fixture() { triaxcal::report_testing::certificate_record_set(dir, result); }
    ~fixture() { fs::remove_all(dir); }
};

void write_formats(benchmark::State& state, std::vector<std::string> ids) {
    fixture f;
    std::vector<std::shared_ptr<triaxcal::report>> reports;
    for (const auto& id : ids) reports.push_back(make(id));
    for (auto _ : state)
        for (auto& r : reports) r->on_result(f.run, f.result);
    state.SetLabel(std::to_string(f.result.points.size()) + " frequencies");
}

void json(benchmark::State& s) { write_formats(s, {"json"}); }
void csv(benchmark::State& s) { write_formats(s, {"csv"}); }
void dcc(benchmark::State& s) { write_formats(s, {"dcc"}); }
void html(benchmark::State& s) { write_formats(s, {"html"}); }
void pdf(benchmark::State& s) { write_formats(s, {"pdf"}); }
void all_formats(benchmark::State& s) { write_formats(s, {"json", "csv", "dcc", "html", "pdf"}); }

BENCHMARK(json)->Unit(benchmark::kMillisecond);
BENCHMARK(csv)->Unit(benchmark::kMillisecond);
BENCHMARK(dcc)->Unit(benchmark::kMillisecond);
BENCHMARK(html)->Unit(benchmark::kMillisecond);
BENCHMARK(pdf)->Unit(benchmark::kMillisecond);
BENCHMARK(all_formats)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
