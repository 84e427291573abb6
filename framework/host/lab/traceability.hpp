#pragma once
/// The traceability guard and the traceability record of a run (docs/lab-store.md, "Traceability
/// guard"; docs/bench-format.md, reference roles). A bench file may name, per reference role
/// (reference, daq, environment), the lab-store asset of its instrument and state its calibration
/// certificate. Before anything moves, each named asset is checked in the store: known, not
/// retired, a valid last calibration, not past its due date. What was found — every reference
/// instrument with the certificate its statement cites, and an override when the operator gave
/// one — is kept in the run's directory (inputs/traceability.json) so that the certificates of
/// the run, rendered at its end or later by `triaxcal report DIR`, cite the same.
#include <optional>
#include <string>
#include <vector>

#include "lab/assets.hpp"
#include "lab/calibrations.hpp"
#include "procedure/model.hpp"
#include "store/database.hpp"

namespace triaxcal::lab {

/// The format string of inputs/traceability.json.
inline constexpr const char* traceability_format = "triaxcal-traceability/1";

/// A reference instrument of a bench as its file names it: a reference role that names an asset
/// or states a certificate (roles that do neither are not listed).
struct bench_reference {
    std::string role;
    std::string plugin;
    std::string asset;  ///< "" when the role names none
    source_location asset_where;
    std::optional<procedure::reference_certificate> certificate;
};
/// In role order: reference, daq, environment.
std::vector<bench_reference> bench_references(const procedure::bench_description& b);

/// A stored time or date as "yyyy-mm-ddThh:mm:ssZ": a date alone ("2027-03-01") is the end of
/// that day (23:59:59Z) when `end_of_day`, else its start; fractions of a second are dropped.
/// "" when `text` is neither.
std::string normalised_utc(const std::string& text, bool end_of_day);
/// `utc` (yyyy-mm-ddThh:mm:ssZ) plus `days` days.
std::string add_days(const std::string& utc, long long days);

/// The calibration an instrument's traceability rests on: the newest of its calibrations in the
/// store and the certificate its bench file states.
struct last_calibration {
    bool from_store = false;   ///< false: the bench file's certificate
    long long id = 0;          ///< the store's calibration id
    std::string utc;           ///< finished_utc; a certificate's date at 00:00:00Z
    std::string verdict;       ///< the store's verdict; "" for a certificate
    std::string certificate_number;  ///< "" when the store issued none for it
    std::string issued_by;
    std::string traceable_to;
    std::string bench_id;      ///< the store's: the bench that calibrated it
};

/// A due_dates row (schema v1).
struct due_row {
    long long id = 0;
    std::string due_utc, policy, reason, set_utc;
};

/// The due date of an instrument and what set it.
struct due_date {
    std::string utc;    ///< normalised (date alone: the end of that day); "" when none is known
    std::string basis;  ///< "due_dates row 4 (policy fixed, set …: reason)", "… + interval 365 d"
};

enum class reference_problem { none, unknown, retired, no_valid_calibration, overdue };
const char* to_string(reference_problem p);

struct reference_check {
    bench_reference ref;
    std::optional<asset> found;
    std::optional<last_calibration> last;
    due_date due;
    reference_problem problem = reference_problem::none;
    /// What is wrong, a sentence naming the asset, its last calibration and its due date ("" when
    /// nothing is); a note when there is nothing wrong but something worth saying (no due date).
    std::string message;
    std::string note;
};

/// Whether a calibration's verdict makes it a valid one: every verdict but fail and
/// conditional-fail (pass, conditional-pass, inconclusive, not-set: no limits were given).
bool valid_verdict(const std::string& verdict);

/// The guard's rule on what the store holds of one asset (`calibrations` oldest first, as
/// calibrations_of gives them; `due` the asset's newest due_dates row), at `now_utc`:
/// - unknown asset, retired asset;
/// - the last calibration is the newest of the store's calibrations and the bench file's
///   certificate (a certificate counts as an external calibration, valid, at 00:00:00Z of its
///   date); none, or a last one whose verdict is not valid: no valid calibration;
/// - the due date is the newest due_dates row (by set_utc, then id) when there is one, else the
///   last calibration plus the asset's interval_days; now past it: overdue. Neither: no due date
///   (not refused; said in `note`).
/// `store_name` names the store in messages.
reference_check judge_reference(const bench_reference& ref, const std::optional<asset>& found,
                                const std::vector<calibration_record>& calibrations,
                                const std::optional<due_row>& due, const std::string& now_utc,
                                const std::string& store_name);

/// The newest due_dates row of `asset_id` by set_utc, then id.
std::optional<due_row> newest_due_row(store::database& db, const std::string& asset_id);

/// judge_reference for every reference of the bench that names an asset (in order).
std::vector<reference_check> check_references(store::database& db,
                                              const std::vector<bench_reference>& refs,
                                              const std::string& now_utc);

/// An operator's decision to run although the guard refused.
struct traceability_override {
    std::string reason;
    std::string operator_name;
    std::string utc;
    std::vector<const reference_check*> assets;  ///< the checks it overrides
};

/// The note every result of an overridden run carries (results.json `notes`, the certificates'
/// remarks): who overrode the guard, when, why, and for which assets.
std::string override_note(const traceability_override& o);

/// The text of inputs/traceability.json (format triaxcal-traceability/1, docs/lab-store.md):
/// the bench's reference instruments, each with the certificate the traceability statement
/// cites (the bench file's, or the store's last calibration), its check when a store was used
/// (`checks`, null when none: "not checked"), and the override. `store` is the printable store
/// locator ("" when none was used).
std::string traceability_json(const std::string& bench_id, const std::vector<bench_reference>& refs,
                              const std::vector<reference_check>* checks, const std::string& store,
                              const std::string& checked_utc,
                              const std::optional<traceability_override>& o);

/// The override a run's traceability record holds (`reason`, `operator`, `utc`, overridden asset
/// ids), read back from inputs/traceability.json text; nullopt when there is none. Throws error
/// when the text is not a traceability record.
struct recorded_override {
    std::string reason, operator_name, utc;
    std::vector<std::string> assets;
};
std::optional<recorded_override> read_override(const std::string& traceability_text,
                                               const std::string& source);

}  // namespace triaxcal::lab
