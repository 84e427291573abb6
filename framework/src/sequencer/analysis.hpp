#pragma once
/// From a record set to a calibration result: the method plugin's estimates, then the
/// procedure's limits turned into a verdict. Used by `triaxcal run` (on the record set it has
/// just written and reads back, so a run and a later `triaxcal analyze` agree exactly) and by
/// `triaxcal analyze`.
#include <string>
#include <vector>

#include "procedure/model.hpp"
#include "registry/registry.hpp"
#include "triaxcal/record.hpp"
#include "triaxcal/result.hpp"

namespace triaxcal::sequencer {

/// Parameters for `method` with every manifest default filled in; `given` as name=value pairs
/// (from the command line) are checked against the manifest. Throws validation_error.
parameter_map method_parameters(const registry::plugin_registry& plugins, const std::string& method,
                                const std::vector<std::pair<std::string, std::string>>& given);

calibration_result analyze(registry::plugin_registry& plugins, const record_set& records,
                           const std::string& method, const parameter_map& params);

/// Main sensitivity within ±tol % of nominal, transverse |S_ij / S_jj| ≤ max % where determined.
/// Sets result.outcome (pass/fail; not-set when no limit is given) and explains each failure
/// in result.notes.
void apply_limits(calibration_result& result, const procedure::limits_spec& limits,
                  double nominal_sensitivity);

}  // namespace triaxcal::sequencer
