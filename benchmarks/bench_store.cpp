// The lab store: insert throughput of calibration records, each with its due date (SQLite
// file; PostgreSQL when TRIAXCAL_BENCH_PG names a database URL to fill) and listing assets over
// 10^5 assets. `due` itself: bench_due.cpp.
// Figures in docs/performance.md.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "lab/assets.hpp"
#include "lab/calibrations.hpp"
#include "store/database.hpp"

namespace {

namespace fs = std::filesystem;
using namespace triaxcal;

fs::path fresh_file(const std::string& name) {
    const fs::path p = fs::temp_directory_path() /
                       ("triaxcal-bench-" + name + "-" + std::to_string(getpid()) + ".db");
    fs::remove(p);
    return p;
}

lab::asset make_asset(long long i) {
    lab::asset a;
    a.id = "A-" + std::to_string(i);
    a.serial = "SN" + std::to_string(i);
    a.model = "M" + std::to_string(i % 10);
    a.kind = "dut";
    a.manufacturer = "Acme";
    a.owner = "owner-" + std::to_string(i % 100);
    a.location = "loc-" + std::to_string(i % 37);
    a.interval_days = 365;
    return a;
}

/// A calibration of 3 main sensitivities at each of 10 frequencies (30 point rows).
lab::calibration_record make_calibration(const std::string& asset, long long n) {
    lab::calibration_record c;
    c.asset_id = asset;
    c.started_utc = c.finished_utc = "2026-01-01T00:00:00Z";
    c.method = "method3-matrix";
    c.verdict = "pass";
    c.unit = "V per m/s^2";
    c.procedure_file = "inputs/procedure.yaml";
    c.inputs = "[]";
    c.plugins = "{}";
    c.bench_id = "bench";
    c.instruments = "{}";
    c.operator_name = "bench";
    c.environment = "{}";
    c.record_set_path = "/runs/x";
    c.record_set_sha256 = std::string(64, 'b');
    c.results_path = "/runs/x/results.json";
    c.results_json = std::string(20000, ' ');  // a results.json of typical size
    c.results_sha256 = "bench-" + std::to_string(getpid()) + "-" + std::to_string(n);
    c.triaxcal_version = "bench";
    for (int f = 0; f < 10; ++f)
        for (int axis = 0; axis < 3; ++axis) {
            lab::calibration_point_row p;
            p.frequency_hz = 1 + f;
            p.axis = axis;
            p.sensitivity = 0.1;
            p.expanded_relative = 0.01;
            p.coverage_factor = 2;
            p.phase_deg = 0.1;
            c.points.push_back(p);
        }
    return c;
}

/// Each record also computes and stores the asset's due date (lab/due.cpp): A-0 has the fixed
/// interval of its interval_days (reads its last calibration), S-0 a staircase policy (reads
/// its whole history, which grows by one a record).
void record_calibrations(benchmark::State& state, const std::string& locator,
                         const std::string& asset = "A-0") {
    auto db = store::database::open(locator);
    if (!lab::find_asset(*db, asset)) {
        lab::asset a = make_asset(0);
        a.id = asset;
        if (asset == "S-0")
            a.interval_policy = R"({"policy":"staircase","initial_days":365,"lengthen_factor":1.25,)"
                                R"("shorten_factor":0.5,"min_days":90,"max_days":730})";
        lab::add_asset(*db, a);
    }
    static long long n = 0;
    for (auto _ : state) lab::record_calibration(*db, make_calibration(asset, n++));
    state.SetItemsProcessed(state.iterations());
}

void BM_record_calibration_sqlite(benchmark::State& state) {
    const fs::path file = fresh_file("insert");
    record_calibrations(state, file.string());
    fs::remove(file);
}
BENCHMARK(BM_record_calibration_sqlite)->Unit(benchmark::kMillisecond);

void BM_record_calibration_postgresql(benchmark::State& state) {
    const char* url = std::getenv("TRIAXCAL_BENCH_PG");
    if (!url || !*url) {
        state.SkipWithError("set TRIAXCAL_BENCH_PG=postgresql://… to a database to fill");
        return;
    }
    record_calibrations(state, url);
}
BENCHMARK(BM_record_calibration_postgresql)->Unit(benchmark::kMillisecond);

void BM_record_calibration_staircase_sqlite(benchmark::State& state) {
    const fs::path file = fresh_file("insert-staircase");
    record_calibrations(state, file.string(), "S-0");
    fs::remove(file);
}
BENCHMARK(BM_record_calibration_staircase_sqlite)->Unit(benchmark::kMillisecond);

void BM_record_calibration_staircase_postgresql(benchmark::State& state) {
    const char* url = std::getenv("TRIAXCAL_BENCH_PG");
    if (!url || !*url) {
        state.SkipWithError("set TRIAXCAL_BENCH_PG=postgresql://… to a database to fill");
        return;
    }
    record_calibrations(state, url, "S-0");
}
BENCHMARK(BM_record_calibration_staircase_postgresql)->Unit(benchmark::kMillisecond);

/// 10^5 assets; list the active ones of one owner (1000 rows), then all of them.
void BM_list_assets_1e5(benchmark::State& state) {
    const fs::path file = fresh_file("assets");
    auto db = store::database::open(file.string());
    std::vector<lab::asset> assets;
    for (long long i = 0; i < 100000; ++i) assets.push_back(make_asset(i));
    lab::add_assets(*db, assets);
    lab::asset_filter f;
    if (state.range(0) == 1) f.owner = "owner-42";
    std::size_t rows = 0;
    for (auto _ : state) rows = lab::list_assets(*db, f).size();
    state.counters["rows"] = static_cast<double>(rows);
    fs::remove(file);
}
BENCHMARK(BM_list_assets_1e5)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
