#pragma once
/// Recalibration interval policies (ILAC-G24:2022 / OIML D 10; docs/lab-store.md#schedules):
/// the JSON an asset's `interval_policy` holds, and the due date each policy gives from the
/// asset's calibration history. Pure functions: no store, no clock.
#include <optional>
#include <string>
#include <vector>

#include "lab/calibrations.hpp"

namespace triaxcal::lab {

enum class policy_kind { fixed, staircase, control_chart, in_use };
const char* to_string(policy_kind k);  ///< "fixed", "staircase", "control-chart", "in-use"

/// One interval policy, as parsed from its JSON (fields not used by the kind stay unset).
struct interval_policy {
    policy_kind kind = policy_kind::fixed;
    // fixed
    std::optional<long long> interval_days;  ///< unset: the asset's interval_days
    // staircase
    std::optional<long long> initial_days;   ///< unset: the asset's interval_days
    double lengthen_factor = 1;
    double shorten_factor = 1;
    // staircase and control chart: the bounds of the interval
    long long min_days = 0, max_days = 0;
    // control chart
    double tolerance_percent = 0;
    long long min_points = 3;
    std::optional<long long> fallback_days;  ///< unset: the asset's interval_days, else min_days
    // in use
    std::optional<long long> max_runs;
    std::optional<double> max_hours;
    std::optional<long long> cap_days;       ///< JSON "max_days" of an in-use policy
};

/// Why `text` is not a valid policy for an asset whose interval_days is `asset_interval_days`
/// ("staircase: \"shorten_factor\" must be a number in (0, 1), got 1.5"), or "" when it is.
std::string interval_policy_problem(const std::string& text,
                                    std::optional<long long> asset_interval_days);

/// The policy of `text` (validated: throws error with interval_policy_problem's message). An
/// empty text is the fixed policy of the asset's interval_days; nothing when that is unset too.
std::optional<interval_policy> parse_interval_policy(const std::string& text,
                                                     std::optional<long long> asset_interval_days);

/// One run that used the asset (as a reference instrument of another calibration).
struct usage_run {
    double started_s = 0, finished_s = 0;  ///< seconds since 1970, UTC
};

/// A due date, the policy that set it and why.
struct due_decision {
    double due_s = 0;            ///< seconds since 1970, UTC
    bool by_date = true;         ///< false: in-use without a calendar cap, not reached yet
    std::string policy;          ///< to_string(kind)
    std::string reason;          ///< human-readable, as stored in due_dates.reason
    long long calibration_id = 0;  ///< the calibration it follows
};

/// Far-future time stored as due_utc when no date is known yet (in-use, no cap, usage below
/// its limit): 9999-12-31T23:59:59Z, never reached.
constexpr double no_due_date_s = 253402300799.0;

/// The due date `p` gives after `history` (the asset's calibrations, oldest first; for the
/// control chart with their points), `usage` (the runs that used the asset after its last
/// calibration, any order). Nothing when the history is empty (no calibration to count from).
std::optional<due_decision> compute_due(const interval_policy& p,
                                        std::optional<long long> asset_interval_days,
                                        const std::vector<calibration_record>& history,
                                        const std::vector<usage_run>& usage = {});

/// "in tolerance" of a recorded verdict: pass and conditional-pass (the measured value inside
/// the limits) are in; fail and conditional-fail (outside) are out; anything else (inconclusive,
/// not-set, no limits) decides nothing.
std::optional<bool> verdict_in_tolerance(const std::string& verdict);

/// "YYYY-MM-DDTHH:MM:SSZ" of whole seconds since 1970 (rounded down).
std::string utc_text(double seconds);

}  // namespace triaxcal::lab
