#pragma once
/// Due dates in the lab store (docs/lab-store.md#schedules): computed from each asset's interval
/// policy (lab/intervals.hpp) and its history when a calibration is recorded, stored in
/// due_dates with the policy and the reason, and selected by `triaxcal due` (and a scheduler).
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "lab/calibrations.hpp"
#include "store/database.hpp"

namespace triaxcal::lab {

/// An asset's current due date.
struct due_entry {
    long long id = 0;  ///< the due_dates row; 0 when derived (no row stored)
    std::string asset_id;
    std::string due_utc;  ///< "9999-12-31T23:59:59Z": no date yet (in-use below its limits)
    std::string policy, reason;
    long long calibration_id = 0;  ///< the calibration it follows
    std::string set_utc;
    bool stored = true;  ///< false: no due_dates row; last finished_utc + the asset's interval_days
};

/// The newest due_dates row of `asset_id` (by set_utc, then id). Without one, when the asset has
/// calibrations and an interval_days: the last calibration's finished_utc + interval_days
/// (stored false). Nothing otherwise (no calibration, or no interval at all).
std::optional<due_entry> current_due(store::database& db, const std::string& asset_id);
/// The newest due_dates row of `asset_id` alone (by set_utc, then id), none derived.
std::optional<due_entry> newest_due_entry(store::database& db, const std::string& asset_id);

/// Computes `asset_id`'s due date from its policy (or its interval_days), its calibrations and,
/// for an in-use policy, the runs recorded since that named it as an instrument; stores it as a
/// new due_dates row and as the asset's current one. Returns the row, or nothing when the asset
/// has no calibration or no interval (nothing written). Runs in the caller's transaction if one
/// is open (record_calibration's); otherwise call recompute_due.
std::optional<due_entry> store_due(store::database& db, const std::string& asset_id);
/// store_due in a transaction of its own.
std::optional<due_entry> recompute_due(store::database& db, const std::string& asset_id);

/// After calibration `c` was written (record_calibration's transaction): the due date of its
/// asset, and of each asset with an in-use policy that `c` names as an instrument.
void schedule_after_calibration(store::database& db, const calibration_record& c);

/// The asset ids an instruments JSON ({role: identity}) names: each identity as it is, and the
/// part after the last ": " (the bench session records "plugin: identity").
std::vector<std::string> instrument_asset_ids(const std::string& instruments_json);

/// One asset due (or overdue) with its last result and what set the date.
struct due_item {
    std::string asset_id, kind, model, serial;
    std::string due_utc;  ///< empty: never calibrated
    bool overdue = false;  ///< due before `now` (a never-calibrated asset is overdue)
    std::string policy, reason;
    bool stored = true;  ///< false: derived (see current_due)
    long long calibration_id = 0;  ///< 0: none
    std::string last_finished_utc, last_state, last_verdict, last_certificate;
};

/// The active (not retired) assets due at or before now + within, soonest first (then by id):
/// those whose current due date falls in that window, those with calibrations but no stored
/// due date whose last calibration + interval_days does, and those with an interval (a policy or
/// interval_days) but no calibration at all (due now, listed first). A scheduler calls this.
std::vector<due_item> due_assets(store::database& db, std::chrono::sys_seconds now,
                                 std::chrono::seconds within);

}  // namespace triaxcal::lab
