/// The matrix-lsq method plugin (Method 3): a thin adapter from the method interface to the
/// estimator in matrix_lsq_core.
#include "matrix_lsq_core.hpp"
#include "triaxcal/plugin.hpp"

namespace triaxcal::methods {

class matrix_lsq final : public method {
public:
    std::vector<calibration_point> analyze(const record_set& records,
                                           const parameter_map& params) override {
        return analyze_matrix_lsq(records, params);
    }
};

}  // namespace triaxcal::methods

TRIAXCAL_METHOD_PLUGIN("matrix-lsq", "1.0.0", triaxcal::methods::matrix_lsq)
