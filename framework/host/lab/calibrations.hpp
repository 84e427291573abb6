#pragma once
/// Calibrations recorded in the lab store: what a finished run (or an offline analysis) found,
/// with everything needed to trust it and to re-analyse it (docs/lab-store.md).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "store/database.hpp"

namespace triaxcal::lab {

/// One main sensitivity S_ii of one point.
struct calibration_point_row {
    double frequency_hz = 0;
    int axis = 0;  ///< 0 x, 1 y, 2 z
    double sensitivity = 0;
    std::optional<double> expanded_relative;  ///< U/S_ii
    std::optional<double> coverage_factor;    ///< k of U
    std::optional<double> phase_deg;
    std::optional<double> phase_expanded_deg;
};

struct calibration_record {
    long long id = 0;  ///< set by the store
    std::string asset_id;
    std::string state = "as-found";  ///< "as-found" or "as-left"
    std::string certificate_number;  ///< empty until one is issued
    std::string started_utc, finished_utc, recorded_utc;
    std::string method, verdict, unit;
    std::string procedure_file, procedure_sha256;
    std::string inputs;       ///< JSON: [{role, file, bytes, sha256}] from the record set index
    std::string plugins;      ///< JSON: {method: {id, installed_version}}
    std::string bench_id;
    std::string instruments;  ///< JSON: {role: identity}
    std::string operator_name;
    std::string environment;  ///< JSON: temperature_c / humidity_percent {mean, min, max}
    std::string record_set_path, record_set_sha256;
    std::string results_path, results_sha256, results_json;
    std::string triaxcal_version;
    std::string override_reason;
    std::vector<calibration_point_row> points;
};

/// The directories of a run: `dir` holds results.json; its record set is `dir` itself (a run) or,
/// for `analyze`'s output DIR/analyses/<time>/, the DIR two levels up.
struct run_location {
    std::filesystem::path results_file;
    std::filesystem::path record_set;
};
run_location locate_run(const std::filesystem::path& dir);

/// SHA-256 of a record set: of the lines "<sha256 of file>  <path>\n" of recordset.yaml and
/// every file under records/ and inputs/, sorted by path (bytewise) — the same digest as
/// `cd DIR && find recordset.yaml records inputs -type f | LC_ALL=C sort | xargs sha256sum |
/// sha256sum`.
std::string record_set_sha256(const std::filesystem::path& dir);

/// Reads the run in `dir` (results.json through the SDK codec, its record set's index) into a
/// calibration of `asset_id` (default: the results' DUT id). Throws validation_error or error
/// when the results or the record set cannot be read.
calibration_record describe_run(const std::filesystem::path& dir, const std::string& state,
                                const std::string& operator_name);

/// The person recording: $TRIAXCAL_OPERATOR, else the login name.
std::string default_operator();

/// Records `c` (its row, its points and the asset's next due date — lab/due.hpp — in one
/// transaction) and returns its id. Throws error when
/// its asset is unknown or retired, or these results are recorded already (naming that
/// calibration); nothing is written then. `before_commit` (crash tests) runs inside the
/// transaction once every row is written.
long long record_calibration(store::database& db, const calibration_record& c,
                             const std::function<void()>& before_commit = {});

/// record_calibration whose `before_commit` is given the new calibration's id: what else must
/// change with it (a campaign item's verdict) is written in the same transaction.
long long record_calibration_then(store::database& db, const calibration_record& c,
                                  const std::function<void(long long id)>& before_commit);

/// The calibration recorded from results whose SHA-256 is `results_sha256`, if any.
std::optional<long long> calibration_with_results(store::database& db,
                                                  const std::string& results_sha256);

/// The calibrations of `asset_id`, oldest first, with their points; results_json only when
/// `with_results` (it is the largest column).
std::vector<calibration_record> calibrations_of(store::database& db, const std::string& asset_id,
                                                bool with_results = false);

/// Issues the next certificate number of the store ("TXC-<year>-<serial, 6 digits>"): one
/// sequence shared by every bench using the store, unique by constraint, never reused. When
/// `calibration_id` is non-zero the calibration carries the number too (in the same transaction).
std::string issue_certificate_number(store::database& db, const std::string& bench_id,
                                     long long calibration_id = 0);

}  // namespace triaxcal::lab
