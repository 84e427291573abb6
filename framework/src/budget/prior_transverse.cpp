#include "budget/prior_transverse.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "triaxcal/error.hpp"

namespace triaxcal::budget {

namespace {

budget_row row_from(const nlohmann::json& j, const std::string& results_file, double frequency_hz,
                    const mounting& nominal, const point_estimate& e0) {
    const nlohmann::json* point = nullptr;
    if (j.contains("points"))
        for (const auto& p : j.at("points"))
            if (p.contains("frequency_hz") &&
                std::abs(p.at("frequency_hz").get<double>() / frequency_hz - 1.0) < 1e-6)
                point = &p;
    if (!point)
        throw analysis_error("transverse: prior results " + results_file + " have no point at " +
                             std::to_string(frequency_hz) + " Hz");
    const auto& s = point->at("sensitivity");
    budget_row row{"transverse sensitivities", "model", "normal", 1, 0,
                   "Eq. 19 bias from the prior matrix calibration " + results_file, {}};
    for (int i = 0; i < 3; ++i) {
        if (!e0.determined[i][i] || nominal.motion[static_cast<std::size_t>(i)] == 0) continue;
        double bias = 0;
        for (int j = 0; j < 3; ++j) {
            if (j == i) continue;
            const auto& v = s.at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(j));
            if (v.is_null())
                throw analysis_error("transverse: prior results " + results_file +
                                     " do not determine S_" + std::string(1, "xyz"[i]) + "xyz"[j]);
            bias += v.get<double>() * nominal.motion[static_cast<std::size_t>(j)];
        }
        const double sii = s.at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(i)).get<double>();
        const double rel = std::abs(bias / (sii * nominal.motion[static_cast<std::size_t>(i)]));
        row.axes[static_cast<std::size_t>(i)] = budget_entry{1, rel};
    }
    return row;
}

}  // namespace

budget_row prior_transverse_row(const std::string& results_file, double frequency_hz,
                                const mounting& nominal, const point_estimate& e0) {
    std::ifstream in(results_file);
    if (!in) throw analysis_error("transverse: cannot read prior results " + results_file);
    nlohmann::json j;
    try {
        in >> j;
    } catch (const nlohmann::json::exception& e) {
        throw analysis_error("transverse: " + results_file + " is not JSON: " + e.what());
    }
    try {
        return row_from(j, results_file, frequency_hz, nominal, e0);
    } catch (const nlohmann::json::exception& e) {
        throw analysis_error("transverse: prior results " + results_file + " are not a results file: " + e.what());
    }
}

}  // namespace triaxcal::budget
