#include "lab/history.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>

#include "triaxcal/error.hpp"

namespace triaxcal::lab {

namespace {
constexpr double seconds_per_year = 365.25 * 86400.0;
}

double utc_seconds(const std::string& iso) {
    std::tm tm{};
    int consumed = 0;
    if (std::sscanf(iso.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%n", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                    &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &consumed) != 6)
        throw error("\"" + iso + "\" is not an ISO 8601 UTC time (YYYY-MM-DDTHH:MM:SSZ)");
    double fraction = 0;
    std::size_t i = static_cast<std::size_t>(consumed);
    if (i < iso.size() && iso[i] == '.') {
        const std::size_t start = i;
        ++i;
        while (i < iso.size() && std::isdigit(static_cast<unsigned char>(iso[i]))) ++i;
        fraction = std::stod("0" + iso.substr(start, i - start));
    }
    if (i + 1 != iso.size() || iso[i] != 'Z')
        throw error("\"" + iso + "\" is not an ISO 8601 UTC time (YYYY-MM-DDTHH:MM:SSZ)");
    tm.tm_year -= 1900;
    tm.tm_mon -= 1;
    return static_cast<double>(timegm(&tm)) + fraction;
}

std::optional<drift_fit> weighted_drift(const std::vector<double>& t, const std::vector<double>& y,
                                        const std::vector<double>& u) {
    const std::size_t n = t.size();
    if (n < 2 || y.size() != n || u.size() != n) return std::nullopt;
    for (double ui : u)
        if (!(ui > 0) || !std::isfinite(ui)) return std::nullopt;
    // Centre the times for a well-conditioned sum (the slope does not depend on the origin).
    double t0 = 0;
    for (double ti : t) t0 += ti;
    t0 /= static_cast<double>(n);
    double sw = 0, swt = 0, swy = 0, swtt = 0, swty = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double w = 1 / (u[i] * u[i]), ti = t[i] - t0;
        sw += w;
        swt += w * ti;
        swy += w * y[i];
        swtt += w * ti * ti;
        swty += w * ti * y[i];
    }
    const double delta = sw * swtt - swt * swt;
    if (!(delta > 0) || delta <= 1e-12 * sw * swtt) return std::nullopt;  // one distinct time
    drift_fit f;
    f.n = n;
    f.per_year = (sw * swty - swt * swy) / delta;
    f.standard = std::sqrt(sw / delta);
    const double intercept = (swtt * swy - swt * swty) / delta;  // at t0
    const double mean = swy / sw;
    f.relative_per_year = mean != 0 ? f.per_year / mean : 0;
    f.mean_time_years = t0 + swt / sw;
    f.at_mean_time = intercept + f.per_year * (swt / sw);
    f.at_mean_time_standard = std::sqrt(1 / sw);
    if (n > 2) {
        double chi2 = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const double r = (y[i] - intercept - f.per_year * (t[i] - t0)) / u[i];
            chi2 += r * r;
        }
        f.birge_ratio = std::sqrt(chi2 / static_cast<double>(n - 2));
    }
    return f;
}

std::vector<history_series> asset_history(const std::vector<calibration_record>& calibrations) {
    std::map<std::pair<double, int>, history_series> by_key;
    for (const auto& c : calibrations)
        for (const auto& p : c.points) {
            auto& s = by_key[{p.frequency_hz, p.axis}];
            s.frequency_hz = p.frequency_hz;
            s.axis = p.axis;
            history_entry e;
            e.calibration_id = c.id;
            e.finished_utc = c.finished_utc;
            e.state = c.state;
            e.verdict = c.verdict;
            e.sensitivity = p.sensitivity;
            if (p.expanded_relative) e.expanded = *p.expanded_relative * std::abs(p.sensitivity);
            e.coverage_factor = p.coverage_factor;
            s.entries.push_back(e);
        }
    std::vector<history_series> out;
    for (auto& [key, s] : by_key) {
        std::vector<double> t, y, u;
        bool all_u = true;
        for (const auto& e : s.entries) {
            t.push_back(utc_seconds(e.finished_utc) / seconds_per_year);
            y.push_back(e.sensitivity);
            if (!e.expanded || !e.coverage_factor || !(*e.coverage_factor > 0)) {
                all_u = false;
                continue;
            }
            u.push_back(*e.expanded / *e.coverage_factor);
        }
        if (s.entries.size() < 2)
            s.no_drift_reason = "one calibration";
        else if (!all_u)
            s.no_drift_reason = "a calibration without an uncertainty";
        else if (!(s.drift = weighted_drift(t, y, u)))
            s.no_drift_reason = "all calibrations at one time, or a zero uncertainty";
        out.push_back(std::move(s));
    }
    return out;
}

}  // namespace triaxcal::lab
