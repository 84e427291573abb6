/// The tilted-clamp method plugin (Method 2): a thin adapter from the method interface to the
/// estimator in tilted_clamp_core.
#include "tilted_clamp_core.hpp"
#include "triaxcal/plugin.hpp"

namespace triaxcal::methods {

class tilted_clamp final : public method {
public:
    std::vector<calibration_point> analyze(const record_set& records,
                                           const parameter_map& params) override {
        return analyze_tilted_clamp(records, params);
    }
};

}  // namespace triaxcal::methods

TRIAXCAL_METHOD_PLUGIN("tilted-clamp", "1.0.0", triaxcal::methods::tilted_clamp)
