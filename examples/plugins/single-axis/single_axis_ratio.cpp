// single-axis-ratio: the simplest calibration method there is, as an out-of-tree plugin. With a
// DUT axis i along the table's motion, the main sensitivity is the ratio of amplitudes
// S_ii = |V_i| / |A| (V_i the DUT output phasor, A the reference acceleration phasor). Only the
// magnitude is used, so the method works as well for a DUT sampled on its own clock, whose phase
// against the reference is unknown. Repeats and mountings of the same axis are averaged.
#include <cmath>
#include <string>

#include "triaxcal/error.hpp"
#include "triaxcal/method.hpp"
#include "triaxcal/method_support.hpp"
#include "triaxcal/plugin.hpp"
#include "triaxcal/signal.hpp"

namespace {

/// The DUT axis (0, 1, 2) a unit motion direction lies along, or -1 if it is not axis-aligned.
int motion_axis(const triaxcal::vec3& motion) {
    for (int i = 0; i < 3; ++i)
        if (std::abs(std::abs(motion[i]) - 1.0) < 1e-9) return i;
    return -1;
}

class single_axis_ratio final : public triaxcal::method {
public:
    std::vector<triaxcal::calibration_point> analyze(const triaxcal::record_set& rs,
                                                     const triaxcal::parameter_map& params) override {
        const triaxcal::amplitude_estimator estimator = triaxcal::estimator_parameter(params);
        std::vector<triaxcal::calibration_point> points;
        for (const triaxcal::frequency_group& group : triaxcal::group_by_frequency(rs)) {
            double ratio_sum[3] = {0, 0, 0};
            double residual_sq_sum = 0;
            int count[3] = {0, 0, 0};
            for (const std::size_t index : group.records) {
                const triaxcal::record& r = rs.records[index];
                const int axis = motion_axis(r.mount.motion);
                if (axis < 0)
                    throw triaxcal::analysis_error(
                        "single-axis-ratio: mounting " + std::to_string(r.mounting_index + 1) +
                        " (" + r.mount.label + ") does not move the DUT along one of its axes");
                const triaxcal::record_amplitudes a = triaxcal::estimate_amplitudes(r, rs.header, estimator);
                const double reference = std::abs(a.reference_accel);
                if (!(reference > 0))
                    throw triaxcal::analysis_error("single-axis-ratio: record " + r.file +
                                                   " has no reference motion");
                ratio_sum[axis] += std::abs(a.dut[axis]) / reference;
                residual_sq_sum += a.dut_residual_rms[axis] * a.dut_residual_rms[axis];
                ++count[axis];
            }
            triaxcal::calibration_point p;
            p.frequency_hz = group.frequency_hz;
            int determined = 0;
            for (int i = 0; i < 3; ++i) {
                if (count[i] == 0) continue;  // no mounting along this axis: left undetermined
                p.sensitivity[i][i] = ratio_sum[i] / count[i];
                ++determined;
            }
            p.records = static_cast<int>(group.records.size());
            p.residual_rms = std::sqrt(residual_sq_sum / p.records);
            p.condition_number = 1;              // each entry is one ratio: nothing to invert
            p.dof = p.records - determined;      // a mean of n ratios leaves n - 1
            points.push_back(p);
        }
        return points;
    }
};

}  // namespace

TRIAXCAL_METHOD_PLUGIN("single-axis-ratio", "1.0.0", single_axis_ratio)
