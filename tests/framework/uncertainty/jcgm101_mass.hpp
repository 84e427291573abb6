#pragma once
// JCGM 101 §9.3, calibration of a mass (NOTES.md): the model and its inputs, shared by the
// Monte Carlo tests and the throughput benchmark so both measure the same thing.
#include <vector>

#include "triaxcal/uncertainty.hpp"

namespace triaxcal::uncertainty::jcgm101 {

inline measurement_model mass_model() {
    return make_model(5, {"delta_m"}, [](auto x, auto y) {
        y[0] = (x[0] + x[1]) * (1.0 + (x[2] - 1.2) * (1.0 / x[3] - 1.0 / x[4])) - 100000.0;
    });
}

inline std::vector<input_quantity> mass_inputs() {
    return {normal_input("m_Rc", 100000.000, 0.050), normal_input("dm_Rc", 1.234, 0.020),
            from_half_width("rho_a", 1.20, 0.10, distribution::rectangular),
            from_half_width("rho_W", 8000, 1000, distribution::rectangular),
            from_half_width("rho_R", 8000, 50, distribution::rectangular)};
}

}  // namespace triaxcal::uncertainty::jcgm101
