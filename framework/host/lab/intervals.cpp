#include "lab/intervals.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <set>
#include <sstream>

#include "lab/history.hpp"
#include "triaxcal/error.hpp"
#include "triaxcal/yaml_check.hpp"

namespace triaxcal::lab {

namespace {

constexpr double seconds_per_day = 86400.0;
constexpr double days_per_year = 365.25;
constexpr long long longest_days = 36500;  // a hundred years: no interval is longer
constexpr double coverage_k = 2;           // the control chart's expanded uncertainty

using json = nlohmann::json;

struct policy_error {
    std::string what;
};

std::string num(double v, int digits = 4) {
    std::ostringstream s;
    s << std::setprecision(digits) << v;
    return s.str();
}

std::string days_text(long long d) { return std::to_string(d) + " d"; }

const std::vector<std::string>& keys_of(policy_kind k) {
    static const std::vector<std::string> fixed = {"policy", "interval_days"};
    static const std::vector<std::string> staircase = {"policy",         "initial_days",
                                                       "lengthen_factor", "shorten_factor",
                                                       "min_days",        "max_days"};
    static const std::vector<std::string> chart = {"policy",   "tolerance_percent", "min_days",
                                                   "max_days", "min_points",        "fallback_days"};
    static const std::vector<std::string> in_use = {"policy", "max_runs", "max_hours", "max_days"};
    switch (k) {
        case policy_kind::fixed: return fixed;
        case policy_kind::staircase: return staircase;
        case policy_kind::control_chart: return chart;
        case policy_kind::in_use: return in_use;
    }
    return fixed;
}

/// A whole number in [lo, hi] under `key`, or nothing when absent.
std::optional<long long> whole(const json& j, const std::string& key, long long lo, long long hi,
                               const std::string& unit) {
    if (!j.contains(key)) return std::nullopt;
    const json& v = j.at(key);
    const std::string expected = "\"" + key + "\" must be a whole number of " + unit + " from " +
                                 std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                                 v.dump();
    if (!v.is_number_integer()) throw policy_error{expected};
    const long long x = v.get<long long>();
    if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi))
        throw policy_error{expected};
    if (x < lo || x > hi) throw policy_error{expected};
    return x;
}

/// A finite number under `key` with `ok(x)`, or nothing when absent.
template <class Ok>
std::optional<double> real(const json& j, const std::string& key, const std::string& range, Ok ok) {
    if (!j.contains(key)) return std::nullopt;
    const json& v = j.at(key);
    if (!v.is_number() || !std::isfinite(v.get<double>()) || !ok(v.get<double>()))
        throw policy_error{"\"" + key + "\" must be a number " + range + ", got " + v.dump()};
    return v.get<double>();
}

interval_policy parse(const std::string& text, std::optional<long long> asset_days) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception&) {
        throw policy_error{"is not JSON text"};
    }
    if (!j.is_object()) throw policy_error{"must be a JSON object with a \"policy\""};
    if (!j.contains("policy") || !j.at("policy").is_string())
        throw policy_error{
            "needs \"policy\": one of \"fixed\", \"staircase\", \"control-chart\", \"in-use\""};
    const std::string name = j.at("policy").get<std::string>();
    interval_policy p;
    if (name == "fixed")
        p.kind = policy_kind::fixed;
    else if (name == "staircase")
        p.kind = policy_kind::staircase;
    else if (name == "control-chart")
        p.kind = policy_kind::control_chart;
    else if (name == "in-use")
        p.kind = policy_kind::in_use;
    else {
        const std::string s =
            yaml_check::closest(name, {"fixed", "staircase", "control-chart", "in-use"});
        throw policy_error{"\"policy\": expected fixed, staircase, control-chart or in-use, got \"" +
                           name + "\"" + (s.empty() ? "" : "; did you mean \"" + s + "\"?")};
    }
    const auto& keys = keys_of(p.kind);
    for (const auto& [key, value] : j.items())
        if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
            const std::string s = yaml_check::closest(key, keys);
            throw policy_error{name + ": unknown field \"" + key + "\"" +
                               (s.empty() ? "" : "; did you mean \"" + s + "\"?")};
        }
    try {
        switch (p.kind) {
            case policy_kind::fixed:
                p.interval_days = whole(j, "interval_days", 1, longest_days, "days");
                if (!p.interval_days && !asset_days)
                    throw policy_error{"needs \"interval_days\" (here, or the asset's interval_days)"};
                break;
            case policy_kind::staircase: {
                p.initial_days = whole(j, "initial_days", 1, longest_days, "days");
                const auto lengthen = real(j, "lengthen_factor", "of at least 1",
                                           [](double x) { return x >= 1 && x <= 100; });
                const auto shorten = real(j, "shorten_factor", "in (0, 1]",
                                          [](double x) { return x > 0 && x <= 1; });
                const auto lo = whole(j, "min_days", 1, longest_days, "days");
                const auto hi = whole(j, "max_days", 1, longest_days, "days");
                for (const auto& [key, v] : std::vector<std::pair<const char*, bool>>{
                         {"lengthen_factor", lengthen.has_value()},
                         {"shorten_factor", shorten.has_value()},
                         {"min_days", lo.has_value()},
                         {"max_days", hi.has_value()}})
                    if (!v) throw policy_error{std::string("needs \"") + key + "\""};
                p.lengthen_factor = *lengthen;
                p.shorten_factor = *shorten;
                p.min_days = *lo;
                p.max_days = *hi;
                if (p.min_days > p.max_days)
                    throw policy_error{"\"min_days\" (" + std::to_string(p.min_days) +
                                       ") must not exceed \"max_days\" (" +
                                       std::to_string(p.max_days) + ")"};
                const auto initial = p.initial_days ? p.initial_days : asset_days;
                if (!initial)
                    throw policy_error{"needs \"initial_days\" (here, or the asset's interval_days)"};
                if (*initial < p.min_days || *initial > p.max_days)
                    throw policy_error{"the initial interval (" + std::to_string(*initial) +
                                       " d) must be within \"min_days\" and \"max_days\" (" +
                                       std::to_string(p.min_days) + " to " +
                                       std::to_string(p.max_days) + ")"};
                break;
            }
            case policy_kind::control_chart: {
                const auto tol = real(j, "tolerance_percent", "in (0, 100)",
                                      [](double x) { return x > 0 && x < 100; });
                const auto lo = whole(j, "min_days", 1, longest_days, "days");
                const auto hi = whole(j, "max_days", 1, longest_days, "days");
                if (!tol) throw policy_error{"needs \"tolerance_percent\""};
                if (!lo) throw policy_error{"needs \"min_days\""};
                if (!hi) throw policy_error{"needs \"max_days\""};
                p.tolerance_percent = *tol;
                p.min_days = *lo;
                p.max_days = *hi;
                if (p.min_days > p.max_days)
                    throw policy_error{"\"min_days\" (" + std::to_string(p.min_days) +
                                       ") must not exceed \"max_days\" (" +
                                       std::to_string(p.max_days) + ")"};
                p.min_points = whole(j, "min_points", 2, 1000, "calibrations").value_or(3);
                p.fallback_days = whole(j, "fallback_days", 1, longest_days, "days");
                break;
            }
            case policy_kind::in_use:
                p.max_runs = whole(j, "max_runs", 1, 1000000000, "runs");
                p.max_hours =
                    real(j, "max_hours", "above 0", [](double x) { return x > 0 && x < 1e9; });
                p.cap_days = whole(j, "max_days", 1, longest_days, "days");
                if (!p.max_runs && !p.max_hours)
                    throw policy_error{"needs \"max_runs\" or \"max_hours\" (or both)"};
                break;
        }
    } catch (const policy_error& e) {
        throw policy_error{name + ": " + e.what};
    }
    return p;
}

std::string date_of(const calibration_record& c) { return c.finished_utc; }

due_decision decided(const interval_policy& p, double due_s, std::string reason,
                     const calibration_record& last) {
    due_decision d;
    d.due_s = due_s;
    d.policy = to_string(p.kind);
    d.reason = std::string(to_string(p.kind)) + ": " + std::move(reason);
    d.calibration_id = last.id;
    return d;
}

constexpr const char* quantity_names[] = {"S_xx", "S_yy", "S_zz"};

due_decision control_chart(const interval_policy& p, std::optional<long long> asset_days,
                           const std::vector<calibration_record>& history, double t_last) {
    const calibration_record& last = history.back();
    const std::vector<history_series> series = asset_history(history);
    const double tol = p.tolerance_percent / 100;
    std::size_t most_points = 0;
    std::string no_drift;
    bool any = false;
    long long best_days = 0;
    std::string best;
    for (const auto& s : series) {
        most_points = std::max(most_points, s.entries.size());
        if (s.entries.size() < static_cast<std::size_t>(p.min_points)) continue;
        if (!s.drift) {
            if (no_drift.empty())
                no_drift = std::string(quantity_names[s.axis]) + " at " + num(s.frequency_hz) +
                           " Hz: " + s.no_drift_reason;
            continue;
        }
        const drift_fit& f = *s.drift;
        const double reference = s.entries.front().sensitivity;
        const double limit = tol * std::abs(reference);
        // Scatter beyond the stated uncertainties (Birge ratio above 1) widens the prediction.
        const double inflate = std::max(1.0, f.birge_ratio);
        const double ua = f.at_mean_time_standard * inflate, ub = f.standard * inflate;
        const double t0 = t_last / (days_per_year * seconds_per_day);
        long long reached = -1;
        for (long long d = 0; d <= p.max_days; ++d) {
            const double tau = t0 + static_cast<double>(d) / days_per_year - f.mean_time_years;
            const double deviation = std::abs(f.at_mean_time + f.per_year * tau - reference);
            const double u = std::sqrt(ua * ua + tau * tau * ub * ub);
            if (deviation + coverage_k * u >= limit) {
                reached = d;
                break;
            }
        }
        const long long days = reached < 0 ? p.max_days : std::clamp(reached, p.min_days, p.max_days);
        const std::string who = std::string(quantity_names[s.axis]) + " at " +
                                num(s.frequency_hz) + " Hz (drift " +
                                num(100 * f.relative_per_year, 3) + " %/year over " +
                                std::to_string(f.n) + " calibrations" +
                                (f.birge_ratio > 1 ? ", Birge ratio " + num(f.birge_ratio, 3) : "") +
                                ")";
        std::string why;
        if (reached < 0)
            why = "|deviation from the first value| + U (k=2) of " + who + " stays within ±" +
                  num(p.tolerance_percent) + " % up to the maximum " + days_text(p.max_days);
        else {
            why = "|deviation from the first value| + U (k=2) of " + who + " reaches ±" +
                  num(p.tolerance_percent) + " % " + days_text(reached) + " after the last calibration";
            if (reached < p.min_days) why += ", raised to the minimum " + days_text(p.min_days);
        }
        if (!any || days < best_days) {
            best_days = days;
            best = why;
        }
        any = true;
    }
    if (any)
        return decided(p, t_last + static_cast<double>(best_days) * seconds_per_day,
                       best + "; due " + days_text(best_days) + " after " + date_of(last), last);
    // Fallback: no series can be charted.
    long long days = 0;
    std::string source;
    if (p.fallback_days) {
        days = *p.fallback_days;
        source = "fallback_days";
    } else if (asset_days) {
        days = *asset_days;
        source = "the asset's interval_days";
    } else {
        days = p.min_days;
        source = "min_days, no fallback_days or interval_days given";
    }
    std::string why;
    if (most_points < static_cast<std::size_t>(p.min_points))
        why = std::to_string(most_points) +
              (most_points == 1 ? " calibration, fewer than the " : " calibrations, fewer than the ") +
              std::to_string(p.min_points) + " the chart needs";
    else
        why = "no drift to chart (" + no_drift + ")";
    const long long clamped = std::clamp(days, p.min_days, p.max_days);
    return decided(p, t_last + static_cast<double>(clamped) * seconds_per_day,
                   why + "; fallback " + days_text(days) + " (" + source + ")" +
                       (clamped != days ? ", clamped to " + days_text(clamped) : "") + " after " +
                       date_of(last),
                   last);
}

due_decision staircase(const interval_policy& p, std::optional<long long> asset_days,
                       const std::vector<calibration_record>& history, double t_last) {
    long long interval = p.initial_days ? *p.initial_days : *asset_days;
    std::string reason, note;
    for (std::size_t i = 0; i < history.size(); ++i) {
        const calibration_record& c = history[i];
        const std::string what = c.state + " " + c.verdict + " on " + c.finished_utc;
        if (i == 0) {
            reason = "first calibration (" + what + "), initial " + days_text(interval);
            note.clear();
            continue;
        }
        const std::optional<bool> in = verdict_in_tolerance(c.verdict);
        if (c.state != "as-found") {
            note = "unchanged by the " + what + " (only an as-found result adjusts it)";
            continue;
        }
        if (!in) {
            note = "unchanged by the " + what + " (no tolerance decision)";
            continue;
        }
        const double factor = *in ? p.lengthen_factor : p.shorten_factor;
        const long long raw = std::llround(static_cast<double>(interval) * factor);
        const long long next = std::clamp(raw, p.min_days, p.max_days);
        reason = what + (*in ? " (in tolerance), " : " (out of tolerance), ") + days_text(interval) +
                 " × " + num(factor) + " = " + days_text(raw);
        if (next > raw) reason += ", raised to the minimum " + days_text(p.min_days);
        if (next < raw) reason += ", clamped to the maximum " + days_text(p.max_days);
        note.clear();
        interval = next;
    }
    if (!note.empty()) reason += "; " + note;
    return decided(p, t_last + static_cast<double>(interval) * seconds_per_day,
                   reason + "; due " + days_text(interval) + " after " + history.back().finished_utc,
                   history.back());
}

due_decision in_use(const interval_policy& p, const std::vector<calibration_record>& history,
                    std::vector<usage_run> usage, double t_last) {
    const calibration_record& last = history.back();
    std::sort(usage.begin(), usage.end(),
              [](const usage_run& a, const usage_run& b) { return a.finished_s < b.finished_s; });
    std::optional<double> due;
    std::string why;
    auto earlier = [&](double t, std::string w) {
        if (!due || t < *due) {
            due = t;
            why = std::move(w);
        }
    };
    double hours = 0;
    long long runs = 0;
    for (const auto& r : usage) {
        if (r.finished_s <= t_last) continue;  // before (or at) the calibration: not counted
        ++runs;
        const double h = std::max(0.0, r.finished_s - r.started_s) / 3600;
        if (p.max_runs && runs == *p.max_runs)
            earlier(r.finished_s, "run " + std::to_string(runs) + " since the calibration of " +
                                      last.finished_utc + " ended " + utc_text(r.finished_s) +
                                      " (limit " + std::to_string(*p.max_runs) + " runs)");
        if (p.max_hours && hours < *p.max_hours && hours + h >= *p.max_hours) {
            const double at = r.started_s + (*p.max_hours - hours) * 3600;
            earlier(at, num(*p.max_hours) + " h of use since the calibration of " +
                            last.finished_utc + " reached " + utc_text(at) + ", during run " +
                            std::to_string(runs));
        }
        hours += h;
    }
    std::string used = std::to_string(runs) + (p.max_runs ? " of " + std::to_string(*p.max_runs) : "") +
                       ((p.max_runs ? *p.max_runs : runs) == 1 ? " run" : " runs");
    if (p.max_hours) used += ", " + num(hours) + " of " + num(*p.max_hours) + " h";
    used += " used since the calibration of " + last.finished_utc;
    if (p.cap_days) {
        const double cap = t_last + static_cast<double>(*p.cap_days) * seconds_per_day;
        earlier(cap, used + "; calendar cap " + days_text(*p.cap_days));
    }
    if (due) return decided(p, *due, why, last);
    due_decision d = decided(p, no_due_date_s, used + "; due when a limit is reached (no calendar cap)",
                             last);
    d.by_date = false;
    return d;
}

}  // namespace

const char* to_string(policy_kind k) {
    switch (k) {
        case policy_kind::fixed: return "fixed";
        case policy_kind::staircase: return "staircase";
        case policy_kind::control_chart: return "control-chart";
        case policy_kind::in_use: return "in-use";
    }
    return "fixed";
}

std::string interval_policy_problem(const std::string& text,
                                    std::optional<long long> asset_interval_days) {
    if (text.empty()) return "";
    try {
        parse(text, asset_interval_days);
    } catch (const policy_error& e) {
        return e.what;
    }
    return "";
}

std::optional<interval_policy> parse_interval_policy(const std::string& text,
                                                     std::optional<long long> asset_interval_days) {
    if (text.empty()) {
        if (!asset_interval_days) return std::nullopt;
        interval_policy p;  // fixed; interval_days unset: the asset's
        p.kind = policy_kind::fixed;
        return p;
    }
    try {
        return parse(text, asset_interval_days);
    } catch (const policy_error& e) {
        throw error("interval_policy: " + e.what);
    }
}

std::optional<bool> verdict_in_tolerance(const std::string& verdict) {
    if (verdict == "pass" || verdict == "conditional-pass") return true;
    if (verdict == "fail" || verdict == "conditional-fail") return false;
    return std::nullopt;
}

std::string utc_text(double seconds) {
    const std::time_t t = static_cast<std::time_t>(std::floor(seconds));
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

std::optional<due_decision> compute_due(const interval_policy& p,
                                        std::optional<long long> asset_interval_days,
                                        const std::vector<calibration_record>& history,
                                        const std::vector<usage_run>& usage) {
    if (history.empty()) return std::nullopt;
    const calibration_record& last = history.back();
    const double t_last = utc_seconds(last.finished_utc);
    switch (p.kind) {
        case policy_kind::fixed: {
            const long long days = p.interval_days ? *p.interval_days : asset_interval_days.value_or(0);
            if (days <= 0) throw error("fixed interval policy without interval_days");
            return decided(p, t_last + static_cast<double>(days) * seconds_per_day,
                           days_text(days) + " after the calibration of " + last.finished_utc +
                               (p.interval_days ? "" : " (the asset's interval_days)"),
                           last);
        }
        case policy_kind::staircase:
            if (!p.initial_days && !asset_interval_days)
                throw error("staircase interval policy without initial_days or interval_days");
            return staircase(p, asset_interval_days, history, t_last);
        case policy_kind::control_chart:
            return control_chart(p, asset_interval_days, history, t_last);
        case policy_kind::in_use:
            return in_use(p, history, usage, t_last);
    }
    return std::nullopt;
}

}  // namespace triaxcal::lab
