#include "axis_by_axis_core.hpp"
#include "triaxcal/method_support.hpp"

namespace triaxcal::methods {

std::vector<calibration_point> analyze_axis_by_axis(const record_set& records,
                                                    const parameter_map& params) {
    const amplitude_estimator estimator = estimator_parameter(params);
    std::vector<calibration_point> points;
    axis_by_axis_estimate estimate;
    for (const frequency_amplitudes& f : amplitudes_by_frequency(records, estimator)) {
        estimate_axis_by_axis(f.amplitudes, f.mountings, records.header, f.frequency_hz, estimate);
        points.push_back(to_calibration_point(estimate));
    }
    return points;
}

}  // namespace triaxcal::methods
