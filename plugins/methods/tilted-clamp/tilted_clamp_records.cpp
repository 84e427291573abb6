#include "tilted_clamp_core.hpp"
#include "triaxcal/method_support.hpp"

namespace triaxcal::methods {

std::vector<calibration_point> analyze_tilted_clamp(const record_set& records,
                                                    const parameter_map& params) {
    const amplitude_estimator estimator = estimator_parameter(params);
    std::vector<calibration_point> points;
    std::vector<record_amplitudes> amplitudes;
    std::vector<mounting> mountings;
    tilted_clamp_estimate estimate;
    for (const frequency_group& group : group_by_frequency(records)) {
        amplitudes.clear();
        mountings.clear();
        for (const std::size_t k : group.records) {
            amplitudes.push_back(estimate_amplitudes(records.records[k], records.header, estimator));
            mountings.push_back(records.records[k].mount);
        }
        estimate_tilted_clamp(amplitudes, mountings, records.header, group.frequency_hz, estimate);
        points.push_back(to_calibration_point(estimate));
    }
    return points;
}

}  // namespace triaxcal::methods
