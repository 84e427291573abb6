#include "matrix_lsq_core.hpp"
#include "triaxcal/method_support.hpp"

namespace triaxcal::methods {

std::vector<calibration_point> analyze_matrix_lsq(const record_set& records,
                                                  const parameter_map& params) {
    const amplitude_estimator estimator = estimator_parameter(params);
    matrix_lsq_options options;
    options.max_condition = params.number_or("max_condition", options.max_condition);
    std::vector<calibration_point> points;
    std::vector<record_amplitudes> amplitudes;
    std::vector<mounting> mountings;
    matrix_lsq_estimate estimate;
    for (const frequency_group& group : group_by_frequency(records)) {
        amplitudes.clear();
        mountings.clear();
        for (const std::size_t k : group.records) {
            amplitudes.push_back(estimate_amplitudes(records.records[k], records.header, estimator));
            mountings.push_back(records.records[k].mount);
        }
        estimate_matrix_lsq(amplitudes, mountings, records.header, group.frequency_hz, options,
                            estimate);
        points.push_back(to_calibration_point(estimate));
    }
    return points;
}

}  // namespace triaxcal::methods
