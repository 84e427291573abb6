// Calls a function that exists nowhere (a plugin linked against a newer SDK than the one
// installed). A MODULE may leave symbols undefined at link time, so dlopen must report it.
#include "../echo_method.hpp"
#include "triaxcal/plugin.hpp"

extern "C" double triaxcal_loader_function_nobody_defines(double);

namespace loader_test {

class needy_method final : public triaxcal::method {
public:
    std::vector<triaxcal::calibration_point> analyze(const triaxcal::record_set&,
                                                     const triaxcal::parameter_map& p) override {
        triaxcal::calibration_point point;
        point.frequency_hz = triaxcal_loader_function_nobody_defines(p.number_or("gain", 1));
        return {point};
    }
};

}  // namespace loader_test

TRIAXCAL_METHOD_PLUGIN("undefined-symbol", "1.0.0", loader_test::needy_method)
