#include "sequencer/analysis.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sequencer/conformity.hpp"
#include "sequencer/dft_coherence.hpp"
#include "sequencer/point_uncertainty.hpp"
#include "triaxcal/error.hpp"
#include "triaxcal/method_support.hpp"

namespace triaxcal::sequencer {

parameter_map method_parameters(const registry::plugin_registry& plugins, const std::string& method,
                                const std::vector<std::pair<std::string, std::string>>& given) {
    const registry::manifest* m = plugins.find(method, "method");
    if (!m) {
        const std::string s = plugins.suggest(method, "method");
        throw plugin_error("no method plugin \"" + method + "\"" +
                           (s.empty() ? std::string() : "; did you mean \"" + s + "\"?"));
    }
    YAML::Node node(YAML::NodeType::Map);
    for (const auto& [k, v] : given) node[k] = YAML::Load(v);
    parameter_map out;
    std::vector<diagnostic> diags;
    registry::check_parameters(*m, node, "method_parameters", "<command line>", out, diags);
    if (!diags.empty()) throw validation_error(diags);
    return out;
}

uncertainty_settings bench_uncertainty(const procedure::bench_description& bench, bool monte_carlo,
                                       unsigned long long seed) {
    uncertainty_settings u;
    u.budget = bench.budget;
    if (u.budget) u.options = {u.budget->coverage_probability, u.budget->coverage_factor};
    u.monte_carlo = monte_carlo;
    u.seed = seed;
    return u;
}

calibration_result analyze(registry::plugin_registry& plugins, const record_set& records,
                           const std::string& method, const parameter_map& params,
                           const uncertainty_settings& u) {
    if (records.records.empty()) throw analysis_error("the record set holds no records");
    auto estimator = plugins.make_method(method);
    calibration_result result;
    result.method = method;
    result.dut_id = records.header.dut_id;
    result.unit = records.header.unit + " per m/s^2";
    try {
        result.points = estimator->analyze(records, params);
    } catch (...) {
        rethrow_as_framework_error("method " + method);
    }
    add_uncertainties(*estimator, method, params, records, u, result);
    // A DFT estimator on records that are not whole periods is biased: said, with the bias.
    const auto it = params.values().find("estimator");
    const std::string estimator_name =
        it != params.values().end() && std::holds_alternative<std::string>(it->second)
            ? std::get<std::string>(it->second)
            : std::string();
    if (estimator_name == "dft-hann" || estimator_name == "dft-flattop" ||
        estimator_name == "dft-rectangular")
        for (auto& w : dft_coherence_warnings(records, estimator_parameter(params), estimator_name))
            result.notes.push_back(std::move(w));
    return result;
}

void apply_limits(calibration_result& result, const procedure::limits_spec& limits,
                  double nominal) {
    result.conformity.clear();
    result.decision.reset();
    if (!limits.main_tolerance_percent && !limits.transverse_max_percent && !limits.offset_max) {
        result.outcome = verdict::not_set;
        return;
    }
    verdict worst = verdict::pass;
    static const char* axis = "xyz";
    char buf[320];
    const auto describe = [&](const conformity_check& c) {
        std::snprintf(buf, sizeof buf, "%s: %g Hz: %s = %.6g", to_string(c.outcome),
                      c.frequency_hz, c.quantity.c_str(), c.value);
        std::string s = buf;
        if (std::isfinite(c.expanded)) {
            std::snprintf(buf, sizeof buf, " ± %.2g (k = %.2f)", c.expanded, c.coverage_factor);
            s += buf;
        } else {
            s += " (U not known: decided on the value alone)";
        }
        return s;
    };
    for (const auto& p : result.points) {
        std::string unchecked_main, unchecked_transverse;  // entries a limit cannot be checked on
        const auto name = [](int i, int j) { return std::string("S_") + axis[i] + axis[j]; };
        const auto add = [](std::string& list, const std::string& entry) {
            list += (list.empty() ? "" : ", ") + entry;
        };
        const auto check = [&](conformity_check c, const std::string& limit_text) {
            decide(c, limits.rule, limits.guard_factor);
            if (static_cast<int>(c.outcome) > static_cast<int>(worst)) worst = c.outcome;
            if (c.outcome != verdict::pass) result.notes.push_back(describe(c) + " " + limit_text);
            result.conformity.push_back(std::move(c));
        };
        for (int i = 0; i < 3; ++i) {
            const auto& s = p.sensitivity[i][i];
            if (limits.main_tolerance_percent && !s) add(unchecked_main, name(i, i));
            if (limits.main_tolerance_percent && s) {
                const double tol = *limits.main_tolerance_percent;
                conformity_check c;
                c.frequency_hz = p.frequency_hz;
                c.quantity = name(i, i);
                c.value = *s;
                c.unit = result.unit;
                c.expanded = std::nan("");
                if (p.uncertainty && p.uncertainty->main[i]) {
                    c.expanded = p.uncertainty->main[i]->expanded_relative * std::abs(*s);
                    c.coverage_factor = p.uncertainty->main[i]->coverage_factor;
                }
                const double a = nominal * (1 - tol / 100), b = nominal * (1 + tol / 100);
                c.lower = std::min(a, b);
                c.upper = std::max(a, b);
                std::snprintf(buf, sizeof buf, "deviates %.3g %% from nominal %.6g (limit ±%g %%)",
                              100.0 * (*s / nominal - 1.0), nominal, tol);
                check(std::move(c), buf);
            }
            for (int j = 0; j < 3; ++j) {
                const auto& t = p.sensitivity[i][j];
                const auto& main = p.sensitivity[j][j];
                if (i == j || !limits.transverse_max_percent) continue;
                if (!t || !main || *main == 0) {
                    add(unchecked_transverse, name(i, j));
                    continue;
                }
                conformity_check c;
                c.frequency_hz = p.frequency_hz;
                c.quantity = name(i, j) + "/" + name(j, j);
                c.value = std::abs(*t / *main);
                c.unit = "1";
                c.expanded = std::nan("");
                if (p.uncertainty && p.uncertainty->transverse[i][j]) {
                    c.expanded = p.uncertainty->transverse[i][j]->expanded / std::abs(*main);
                    c.coverage_factor = p.uncertainty->transverse[i][j]->coverage_factor;
                }
                c.upper = *limits.transverse_max_percent / 100;
                std::snprintf(buf, sizeof buf, "(transverse |S_%c%c / S_%c%c| = %.3g %%, limit %g %%)",
                              axis[i], axis[j], axis[j], axis[j], 100 * c.value,
                              *limits.transverse_max_percent);
                check(std::move(c), buf);
            }
        }
        // Offsets q_i (output unit): the pooled fit's, else the static fit's; U = k·u from the
        // fit's own covariance with k = 2 (its Type A part: no budget row covers the offsets).
        std::string unchecked_offset;
        if (limits.offset_max) {
            const std::optional<vec3>* q = &p.offset;
            const std::vector<std::string>* names = &p.parameters;
            const std::vector<double>* cov = &p.covariance;
            if (!p.offset && p.static_fit && p.static_fit->offset) {
                q = &p.static_fit->offset;
                names = &p.static_fit->parameters;
                cov = &p.static_fit->covariance;
            }
            for (int i = 0; i < 3; ++i) {
                const std::string qname = std::string("q_") + axis[i];
                if (!*q) {
                    add(unchecked_offset, qname);
                    continue;
                }
                conformity_check c;
                c.frequency_hz = p.frequency_hz;
                c.quantity = qname;
                c.value = (**q)[static_cast<std::size_t>(i)];
                c.unit = result.unit.substr(0, result.unit.find(" per "));
                c.expanded = std::nan("");
                const std::size_t n = names->size();
                for (std::size_t k = 0; k < n; ++k)
                    if ((*names)[k] == qname && cov->size() == n * n && (*cov)[k * n + k] >= 0) {
                        c.expanded = 2 * std::sqrt((*cov)[k * n + k]);
                        c.coverage_factor = 2;
                    }
                c.lower = -*limits.offset_max;
                c.upper = *limits.offset_max;
                std::snprintf(buf, sizeof buf, "(offset limit ±%g %s)", *limits.offset_max,
                              c.unit.c_str());
                check(std::move(c), buf);
            }
        }
        // A limit the results cannot show is not passed: the method leaves the entry undetermined
        // (tilted-clamp: every transverse one), so the verdict is at best inconclusive.
        const auto say = [&](const std::string& entries, const char* limit) {
            if (entries.empty()) return;
            if (static_cast<int>(verdict::inconclusive) > static_cast<int>(worst))
                worst = verdict::inconclusive;
            std::snprintf(buf, sizeof buf, "inconclusive: %g Hz: %s not checked: the method does not determine %s",
                          p.frequency_hz, limit, entries.c_str());
            result.notes.push_back(buf);
        };
        say(unchecked_main, "main_tolerance_percent");
        say(unchecked_transverse, "transverse_max_percent");
        say(unchecked_offset, "offset_max");
    }
    result.outcome = worst;
    result.decision = make_statement(result, limits);
}

}  // namespace triaxcal::sequencer
