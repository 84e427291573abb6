#include "triaxcal/method.hpp"

#include "triaxcal/error.hpp"

namespace triaxcal {

void method::estimate(const record_set_header&, double, std::span<const record_amplitudes>,
                      std::span<const mounting>, const parameter_map&, point_estimate&) {
    throw analysis_error(
        "this method does not expose its estimator on amplitudes (plugin ABI 1.1 method::estimate)");
}

}  // namespace triaxcal
