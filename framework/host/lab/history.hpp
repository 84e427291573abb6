#pragma once
/// The calibration history of an asset: each main sensitivity S_ii at each frequency over time,
/// and its drift per year (docs/lab-store.md states the model).
#include <optional>
#include <string>
#include <vector>

#include "lab/calibrations.hpp"

namespace triaxcal::lab {

struct history_entry {
    long long calibration_id = 0;
    std::string finished_utc;
    std::string state, verdict;
    double sensitivity = 0;
    std::optional<double> expanded;         ///< U of the sensitivity, sensitivity unit
    std::optional<double> coverage_factor;  ///< k of U
};

/// A straight line S(t) = a + b·t fitted by weighted least squares, weights 1/u_i² with
/// u_i = U_i/k_i, t in years (365.25 days).
struct drift_fit {
    double per_year = 0;           ///< b, sensitivity unit per year
    double standard = 0;           ///< u(b) from the stated u_i: √(Σw / (Σw·Σwt² − (Σwt)²))
    double relative_per_year = 0;  ///< b / S̄ (S̄ the weighted mean)
    std::size_t n = 0;
    /// Birge ratio √(χ²/(n−2)) of the residuals (n > 2; 0 otherwise): well above 1, the scatter
    /// exceeds the stated uncertainties and u(b) understates the slope's uncertainty.
    double birge_ratio = 0;
    /// The line's point at the weighted mean time t̄ = Σwt/Σw (years since 1970): S(t̄) and its
    /// standard uncertainty 1/√Σw, uncorrelated with b there (the control-chart policy predicts
    /// S(t) = S(t̄) + b·(t − t̄) from them).
    double mean_time_years = 0;
    double at_mean_time = 0;
    double at_mean_time_standard = 0;
};

/// The fit of points (t_years, y, u), or nothing when fewer than two distinct times or any u is
/// not positive (an unweighted slope would claim an uncertainty it does not have).
std::optional<drift_fit> weighted_drift(const std::vector<double>& t_years,
                                        const std::vector<double>& y, const std::vector<double>& u);

struct history_series {
    double frequency_hz = 0;
    int axis = 0;
    std::vector<history_entry> entries;  ///< oldest first
    std::optional<drift_fit> drift;
    std::string no_drift_reason;         ///< why drift is empty
};

/// Seconds since 1970 of "YYYY-MM-DDTHH:MM:SS[.fff]Z"; throws error on other text.
double utc_seconds(const std::string& iso);

/// Every (frequency, axis) series of the asset's calibrations, by frequency then axis.
std::vector<history_series> asset_history(const std::vector<calibration_record>& calibrations);

}  // namespace triaxcal::lab
