#include "store/migrations.hpp"

#include <soci/soci.h>

#include <regex>

namespace triaxcal::store {

namespace {

/// The schema, version by version. DDL only (no values): each engine's spelling of a column type
/// is put in for the {tokens} by dialect() below, so both engines get one schema.
struct migration_text {
    migration m;
    std::vector<std::string> statements;
};

const std::vector<migration_text>& texts() {
    static const std::vector<migration_text> all = {
        {{1, "assets, calibrations and their points, certificate numbers, due dates, campaigns"},
         {
             // Assets: the DUTs and the lab's own reference instruments.
             R"(CREATE TABLE assets (
                  id TEXT PRIMARY KEY,
                  serial TEXT NOT NULL,
                  model TEXT NOT NULL,
                  kind TEXT NOT NULL CHECK (kind IN ('dut', 'reference')),
                  manufacturer TEXT NOT NULL,
                  owner TEXT NOT NULL,
                  location TEXT NOT NULL,
                  interval_days {int} CHECK (interval_days IS NULL OR interval_days > 0),
                  interval_policy TEXT,
                  limits TEXT,
                  nominal_sensitivity {real},
                  sensitivity_unit TEXT,
                  retired {int} NOT NULL DEFAULT 0 CHECK (retired IN (0, 1)),
                  retired_utc TEXT,
                  retired_reason TEXT,
                  created_utc TEXT NOT NULL))",
             "CREATE INDEX assets_active ON assets (retired, id)",
             "CREATE INDEX assets_model ON assets (model)",
             "CREATE INDEX assets_owner ON assets (owner)",
             "CREATE INDEX assets_location ON assets (location)",
             // Calibrations: one row per recorded result (a run, or an offline analysis of one).
             R"(CREATE TABLE calibrations (
                  id {pk},
                  asset_id TEXT NOT NULL REFERENCES assets (id),
                  state TEXT NOT NULL CHECK (state IN ('as-found', 'as-left')),
                  certificate_number TEXT UNIQUE,
                  started_utc TEXT NOT NULL,
                  finished_utc TEXT NOT NULL,
                  recorded_utc TEXT NOT NULL,
                  method TEXT NOT NULL,
                  verdict TEXT NOT NULL,
                  unit TEXT NOT NULL,
                  procedure_file TEXT NOT NULL,
                  procedure_sha256 TEXT,
                  inputs TEXT NOT NULL,
                  plugins TEXT NOT NULL,
                  bench_id TEXT NOT NULL,
                  instruments TEXT NOT NULL,
                  operator_name TEXT NOT NULL,
                  environment TEXT NOT NULL,
                  record_set_path TEXT NOT NULL,
                  record_set_sha256 TEXT NOT NULL,
                  results_path TEXT NOT NULL,
                  results_sha256 TEXT NOT NULL UNIQUE,
                  results_json TEXT NOT NULL,
                  triaxcal_version TEXT NOT NULL,
                  override_reason TEXT))",
             "CREATE INDEX calibrations_asset ON calibrations (asset_id, finished_utc)",
             // The main sensitivities of each point, for history and drift without parsing JSON.
             R"(CREATE TABLE calibration_points (
                  calibration_id {ref} NOT NULL REFERENCES calibrations (id) ON DELETE CASCADE,
                  frequency_hz {real} NOT NULL,
                  axis {int} NOT NULL CHECK (axis IN (0, 1, 2)),
                  sensitivity {real} NOT NULL,
                  expanded_relative {real},
                  coverage_factor {real},
                  phase_deg {real},
                  phase_expanded_deg {real},
                  PRIMARY KEY (calibration_id, frequency_hz, axis)))",
             // Certificate numbers: one sequence for every bench sharing the store.
             R"(CREATE TABLE certificate_numbers (
                  serial {pk},
                  number TEXT NOT NULL UNIQUE,
                  bench_id TEXT NOT NULL,
                  calibration_id {ref} REFERENCES calibrations (id),
                  issued_utc TEXT NOT NULL))",
             // Due dates (schedules): each one with the policy and the reason that set it.
             R"(CREATE TABLE due_dates (
                  id {pk},
                  asset_id TEXT NOT NULL REFERENCES assets (id),
                  due_utc TEXT NOT NULL,
                  policy TEXT NOT NULL,
                  reason TEXT NOT NULL,
                  calibration_id {ref} REFERENCES calibrations (id),
                  set_utc TEXT NOT NULL))",
             "CREATE INDEX due_dates_asset ON due_dates (asset_id, set_utc)",
             "CREATE INDEX due_dates_due ON due_dates (due_utc)",
             // Campaigns and their items (one DUT each), for resume after an interruption.
             R"(CREATE TABLE campaigns (
                  id TEXT PRIMARY KEY,
                  file TEXT NOT NULL,
                  file_sha256 TEXT NOT NULL,
                  status TEXT NOT NULL CHECK (status IN ('running', 'finished', 'aborted')),
                  started_utc TEXT NOT NULL,
                  finished_utc TEXT))",
             R"(CREATE TABLE campaign_items (
                  campaign_id TEXT NOT NULL REFERENCES campaigns (id),
                  position {int} NOT NULL,
                  asset_id TEXT NOT NULL REFERENCES assets (id),
                  status TEXT NOT NULL CHECK (status IN ('pending', 'running', 'done', 'skipped')),
                  verdict TEXT,
                  calibration_id {ref} REFERENCES calibrations (id),
                  run_dir TEXT,
                  PRIMARY KEY (campaign_id, position),
                  UNIQUE (campaign_id, asset_id)))",
         }},
        {{2, "the current due date of each asset, for `due` without a scan of the due dates"},
         {
             // The newest due_dates row of the asset (by set_utc, then id) and its due_utc,
             // kept by lab/due.cpp in the transaction that writes the row.
             "ALTER TABLE assets ADD COLUMN current_due_id {ref} REFERENCES due_dates (id)",
             "ALTER TABLE assets ADD COLUMN current_due_utc TEXT",
             // `due`: the active assets due by a date, and (current_due_utc IS NULL, an
             // equality on the same index) those without a stored due date.
             "CREATE INDEX assets_current_due ON assets (retired, current_due_utc)",
             "CREATE INDEX due_dates_newest ON due_dates (asset_id, set_utc, id)",
             // In-use policies count the runs recorded after a calibration.
             "CREATE INDEX calibrations_finished ON calibrations (finished_utc)",
         }},
        // Version 3: what `campaign run` and `campaign resume` need to continue a campaign from
        // the store alone.
        {{3, "campaign runs: name, output directory and seed; per item its DUT file, times, "
             "reasons and the run directories kept from interrupted attempts"},
         {
             "ALTER TABLE campaigns ADD COLUMN name TEXT",
             "ALTER TABLE campaigns ADD COLUMN out_dir TEXT",
             "ALTER TABLE campaigns ADD COLUMN seed {int}",
             "ALTER TABLE campaign_items ADD COLUMN dut_file TEXT",
             "ALTER TABLE campaign_items ADD COLUMN reason TEXT",
             "ALTER TABLE campaign_items ADD COLUMN earlier_run_dirs TEXT",
             "ALTER TABLE campaign_items ADD COLUMN started_utc TEXT",
             "ALTER TABLE campaign_items ADD COLUMN finished_utc TEXT",
         }},
    };
    return all;
}

std::string dialect(const std::string& sql, engine e) {
    const bool pg = e == engine::postgresql;
    std::string s = sql;
    s = std::regex_replace(s, std::regex(R"(\{pk\})"),
                           pg ? "BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY"
                              : "INTEGER PRIMARY KEY AUTOINCREMENT");
    s = std::regex_replace(s, std::regex(R"(\{real\})"), pg ? "DOUBLE PRECISION" : "REAL");
    s = std::regex_replace(s, std::regex(R"(\{int\})"), pg ? "BIGINT" : "INTEGER");
    s = std::regex_replace(s, std::regex(R"(\{ref\})"), pg ? "BIGINT" : "INTEGER");
    return s;
}

bool has_migrations_table(database& db) {
    long long n = 0;
    const std::string name = "schema_migrations";
    if (db.kind() == engine::sqlite)
        db.session() << "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = :n",
            soci::use(name), soci::into(n);
    else
        db.session() << "SELECT count(*) FROM information_schema.tables "
                        "WHERE table_schema = current_schema() AND table_name = :n",
            soci::use(name), soci::into(n);
    return n > 0;
}

int applied_version(database& db) {
    if (!has_migrations_table(db)) return 0;
    long long v = 0;
    soci::indicator ind = soci::i_ok;
    db.session() << "SELECT max(version) FROM schema_migrations", soci::into(v, ind);
    return ind == soci::i_null ? 0 : static_cast<int>(v);
}

/// Key of the PostgreSQL advisory lock that serialises migrations ("TRIAXCAL" in ASCII).
constexpr long long migration_lock_key = 0x545249415843414cLL;

}  // namespace

const std::vector<migration>& known_migrations() {
    static const std::vector<migration> all = [] {
        std::vector<migration> v;
        for (const auto& t : texts()) v.push_back(t.m);
        return v;
    }();
    return all;
}

int latest_schema_version() { return known_migrations().back().version; }

int schema_version(database& db) {
    return guarded(db, "reading the schema version", [&] { return applied_version(db); });
}

schema_status status(database& db) {
    schema_status s;
    s.version = schema_version(db);
    s.latest = latest_schema_version();
    for (const auto& m : known_migrations())
        if (m.version > s.version) s.pending.push_back(m);
    return s;
}

void require_current(database& db) {
    const int v = schema_version(db);
    const int latest = latest_schema_version();
    const std::string where =
        std::string(to_string(db.kind())) + " store " + printable_locator(db.locator());
    if (v > latest)
        throw store_error(where + ": its schema is version " + std::to_string(v) +
                          ", newer than this triaxcal knows (version " + std::to_string(latest) +
                          "); use a newer triaxcal");
    if (v < latest)
        throw store_error(where + ": its schema is version " + std::to_string(v) +
                          ", older than this triaxcal's (version " + std::to_string(latest) +
                          "); run `triaxcal db migrate --db " + printable_locator(db.locator()) +
                          "` first");
}

std::vector<migration> migrate(database& db, int up_to) {
    std::vector<migration> applied;
    transaction t(db);
    guarded(db, "migrating the schema", [&] {
        if (db.kind() == engine::postgresql)
            db.session() << "SELECT pg_advisory_xact_lock(:k)", soci::use(migration_lock_key);
        db.session() << "CREATE TABLE IF NOT EXISTS schema_migrations ("
                        "version INTEGER PRIMARY KEY, description TEXT NOT NULL, "
                        "applied_utc TEXT NOT NULL)";
        const int v = applied_version(db);
        if (v > latest_schema_version()) return;
        for (const auto& m : texts()) {
            if (m.m.version <= v || (up_to > 0 && m.m.version > up_to)) continue;
            for (const auto& sql : m.statements) db.session() << dialect(sql, db.kind());
            const std::string now = now_utc();
            int version = m.m.version;
            std::string description = m.m.description;
            db.session() << "INSERT INTO schema_migrations (version, description, applied_utc) "
                            "VALUES (:v, :d, :t)",
                soci::use(version), soci::use(description), soci::use(now);
            applied.push_back(m.m);
        }
    });
    // Refuses a newer schema (nothing was applied) before committing.
    if (up_to == 0 || schema_version(db) > latest_schema_version()) require_current(db);
    t.commit();
    return applied;
}

}  // namespace triaxcal::store
