// `triaxcal due` over 10^5 assets and 10^6 calibration records on SQLite (lab::due_assets,
// the library function the command prints). The store is filled once per process, fast: one
// transaction, prepared statements with bound arrays; then only the due query is timed.
// Figures in docs/performance.md.
#include <benchmark/benchmark.h>
#include <soci/soci.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "lab/due.hpp"
#include "lab/intervals.hpp"
#include "store/database.hpp"

namespace {

namespace fs = std::filesystem;
using namespace triaxcal;

constexpr long long assets = 100000;
constexpr long long per_asset = 10;  // 10^6 calibrations
constexpr long long day = 86400;
/// "now" of the benchmark: 2027-01-01T00:00:00Z.
constexpr long long now_s = 1798761600;

/// Asset i was last calibrated (i mod 380) days before now, every 365 d before that, on a
/// fixed 365 d interval: its current due date is now + 365 − (i mod 380) days, so 14 in 380
/// (3.7 %) are overdue and 45 in 380 (11.8 %) due within 30 days.
struct filled_store {
    fs::path file;
    std::unique_ptr<store::database> db;
    double fill_seconds = 0;
    bool keep_file = false;

    filled_store() {
        // TRIAXCAL_BENCH_DUE_DB=FILE keeps the filled store in FILE and reuses it next time.
        const char* keep = std::getenv("TRIAXCAL_BENCH_DUE_DB");
        keep_file = keep && *keep;
        file = keep_file ? fs::path(keep)
                         : fs::temp_directory_path() /
                               ("triaxcal-bench-due-" + std::to_string(getpid()) + ".db");
        const bool reuse = keep_file && fs::exists(file);
        if (!keep_file) fs::remove(file);
        db = store::database::open(file.string());
        if (const char* pragma = std::getenv("TRIAXCAL_BENCH_DUE_PRAGMA"); pragma && *pragma)
            db->session() << pragma;  // experiments: cache_size, mmap_size
        if (reuse) return;
        const auto start = std::chrono::steady_clock::now();
        store::transaction t(*db);
        soci::session& s = db->session();
        constexpr std::size_t batch = 10000;
        {
            std::vector<std::string> id(batch), serial(batch);
            soci::statement st =
                (s.prepare << "INSERT INTO assets (id, serial, model, kind, manufacturer, owner, "
                              "location, interval_days, interval_policy, retired, created_utc) "
                              "VALUES (:id, :serial, 'M', 'dut', 'Acme', 'lab', 'hall', 365, "
                              "'{\"policy\":\"fixed\",\"interval_days\":365}', 0, '2016-01-01T00:00:00Z')",
                 soci::use(id), soci::use(serial));
            for (long long i = 0; i < assets; i += batch) {
                for (std::size_t k = 0; k < batch; ++k) {
                    id[k] = "A-" + std::to_string(i + static_cast<long long>(k));
                    serial[k] = "SN" + std::to_string(i + static_cast<long long>(k));
                }
                st.execute(true);
            }
        }
        // Calibration c of asset i (c = 0 oldest) and the due row it set; ids are given so the
        // due rows can name them: calibration id = i·10 + c + 1, due row id likewise.
        std::vector<long long> cal_id(batch);
        std::vector<std::string> asset(batch), finished(batch), sha(batch), due(batch), reason(batch);
        soci::statement cals =
            (s.prepare << "INSERT INTO calibrations (id, asset_id, state, started_utc, finished_utc, "
                          "recorded_utc, method, verdict, unit, procedure_file, inputs, plugins, "
                          "bench_id, instruments, operator_name, environment, record_set_path, "
                          "record_set_sha256, results_path, results_sha256, results_json, "
                          "triaxcal_version) VALUES (:id, :asset, 'as-found', :f1, :f2, :f3, "
                          "'method3-matrix', 'pass', 'V per m/s^2', 'p.yaml', '[]', '{}', 'bench', "
                          "'{}', 'bench', '{}', '/runs/x', 'x', '/runs/x/results.json', :sha, '{}', "
                          "'bench')",
             soci::use(cal_id), soci::use(asset), soci::use(finished), soci::use(finished),
             soci::use(finished), soci::use(sha));
        soci::statement dues =
            (s.prepare << "INSERT INTO due_dates (id, asset_id, due_utc, policy, reason, "
                          "calibration_id, set_utc) VALUES (:id, :asset, :due, 'fixed', :reason, "
                          ":cal, :set)",
             soci::use(cal_id), soci::use(asset), soci::use(due), soci::use(reason),
             soci::use(cal_id), soci::use(finished));
        std::size_t k = 0;
        for (long long i = 0; i < assets; ++i)
            for (long long c = 0; c < per_asset; ++c) {
                const long long last = now_s - (i % 380) * day;
                const long long when = last - (per_asset - 1 - c) * 365 * day;
                cal_id[k] = i * per_asset + c + 1;
                asset[k] = "A-" + std::to_string(i);
                finished[k] = lab::utc_text(static_cast<double>(when));
                sha[k] = "bench-" + std::to_string(cal_id[k]);
                due[k] = lab::utc_text(static_cast<double>(when + 365 * day));
                reason[k] = "fixed: 365 d after the calibration of " + finished[k];
                if (++k == batch) {
                    cals.execute(true);
                    dues.execute(true);
                    k = 0;
                }
            }
        // Each asset's current due row: its newest (the last calibration's).
        s << "UPDATE assets SET current_due_id = (SELECT max(d.id) FROM due_dates d WHERE "
             "d.asset_id = assets.id)";
        s << "UPDATE assets SET current_due_utc = (SELECT d.due_utc FROM due_dates d WHERE "
             "d.id = assets.current_due_id)";
        t.commit();
        s << "ANALYZE";
        fill_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    ~filled_store() {
        db.reset();
        if (!keep_file) fs::remove(file);
    }
};

filled_store& store_once() {
    static filled_store s;
    return s;
}

void BM_due_1e5_assets_1e6_calibrations(benchmark::State& state) {
    filled_store& st = store_once();
    const auto now = std::chrono::sys_seconds(std::chrono::seconds(now_s));
    const auto within = std::chrono::seconds(state.range(0) * day);
    std::size_t rows = 0, overdue = 0;
    for (auto _ : state) {
        const auto items = lab::due_assets(*st.db, now, within);
        rows = items.size();
        overdue = 0;
        for (const auto& it : items) overdue += it.overdue ? 1 : 0;
        benchmark::DoNotOptimize(items.data());
    }
    state.counters["rows"] = static_cast<double>(rows);
    state.counters["overdue"] = static_cast<double>(overdue);
    state.counters["fill_s"] = st.fill_seconds;
}
BENCHMARK(BM_due_1e5_assets_1e6_calibrations)->Arg(0)->Arg(30)->Unit(benchmark::kMillisecond);

/// One asset's current due date (what the traceability guard reads) in the same store.
void BM_current_due_in_1e6(benchmark::State& state) {
    filled_store& st = store_once();
    long long i = 0;
    for (auto _ : state) {
        const auto d = lab::current_due(*st.db, "A-" + std::to_string(i++ % assets));
        benchmark::DoNotOptimize(d);
    }
}
BENCHMARK(BM_current_due_in_1e6)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
