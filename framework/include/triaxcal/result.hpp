#pragma once
/// Calibration results (format triaxcal-results/1, see docs/results-format.md).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "triaxcal/geometry.hpp"

namespace triaxcal {

/// Ordered verdicts (OpenTAP): not_set < pass < inconclusive < fail < aborted < error.
enum class verdict { not_set, pass, inconclusive, fail, aborted, error };
TRIAXCAL_API const char* to_string(verdict v);

using optional_mat3 = std::array<std::array<std::optional<double>, 3>, 3>;

/// One frequency of a calibration.
struct calibration_point {
    double frequency_hz = 0;
    /// Modulus signed by the real part (row = output axis, column = acceleration axis);
    /// empty where the method does not determine the entry.
    optional_mat3 sensitivity{};
    /// Phase of the complex sensitivity relative to the reference acceleration, degrees, in
    /// (−90, 90] after the sign is moved into `sensitivity`; empty where not determined.
    optional_mat3 phase_deg{};
    std::optional<vec3> offset;           ///< output unit; only for DC-responding DUTs
    double residual_rms = 0;              ///< fit residual, output unit
    double condition_number = 0;          ///< of the design (1 for trivially conditioned methods)
    int records = 0;                      ///< number of records used
    int dof = 0;                          ///< residual degrees of freedom of the fit (0: exact)
    /// Parameter covariance of the fit, row-major, with the order given by `parameters`
    /// (e.g. "S_xx", …, "q_z"); empty when the method has none.
    std::vector<std::string> parameters;
    std::vector<double> covariance;
};

struct calibration_result {
    std::string format = "triaxcal-results/1";
    std::string method;
    std::string dut_id;
    std::string unit;          ///< sensitivity unit: "<output unit> per m/s^2"
    std::vector<calibration_point> points;
    verdict outcome = verdict::not_set;
    std::vector<std::string> notes;   ///< limit checks, clipping, warnings
};

}  // namespace triaxcal
