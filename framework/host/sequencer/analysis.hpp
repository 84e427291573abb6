#pragma once
/// From a record set to a calibration result: the method plugin's estimates, then the
/// procedure's limits turned into a verdict. Used by `triaxcal run` (on the record set it has
/// just written and reads back, so a run and a later `triaxcal analyze` agree exactly) and by
/// `triaxcal analyze`.
#include <optional>
#include <string>
#include <vector>

#include "budget/budget_file.hpp"
#include "budget/point_budget.hpp"
#include "procedure/model.hpp"
#include "registry/registry.hpp"
#include "triaxcal/record.hpp"
#include "triaxcal/result.hpp"

namespace triaxcal::sequencer {

/// Parameters for `method` with every manifest default filled in; `given` as name=value pairs
/// (from the command line) are checked against the manifest. Throws validation_error.
parameter_map method_parameters(const registry::plugin_registry& plugins, const std::string& method,
                                const std::vector<std::pair<std::string, std::string>>& given);

/// How the points' uncertainties are evaluated (docs/uncertainty.md).
struct uncertainty_settings {
    std::optional<budget::budget_file> budget;   ///< the bench's budget; none: data rows only
    budget::evaluation_options options;          ///< from the budget file when there is one
    bool monte_carlo = false;                    ///< validate each point's GUM result (JCGM 101 §8)
    unsigned long long seed = 1;
};

/// The uncertainty settings of a run on `bench`: its budget (if it names one) and options.
uncertainty_settings bench_uncertainty(const procedure::bench_description& bench, bool monte_carlo,
                                       unsigned long long seed);

/// The method's estimates, each point with its uncertainty: the budget's rows for the method
/// (when `u` has a budget) and the rows the data give, through the method's own estimator.
calibration_result analyze(registry::plugin_registry& plugins, const record_set& records,
                           const std::string& method, const parameter_map& params,
                           const uncertainty_settings& u = {});

/// Main sensitivity within ±tol % of nominal, transverse |S_ij / S_jj| ≤ max % where determined,
/// offsets |q_i| ≤ offset_max (output unit; U from the fit's covariance, k = 2) where determined,
/// each decided under the limits' decision rule (sequencer/conformity.hpp) into
/// result.conformity. Sets result.outcome (the worst check; inconclusive at best where a limit
/// cannot be checked; not-set when no limit is given), result.decision (the statement of
/// conformity) and explains each check that does not pass in result.notes.
void apply_limits(calibration_result& result, const procedure::limits_spec& limits,
                  double nominal_sensitivity);

}  // namespace triaxcal::sequencer
