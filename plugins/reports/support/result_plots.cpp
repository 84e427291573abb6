#include "result_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "gum_rounding.hpp"
#include "triaxcal/signal.hpp"

namespace triaxcal::report_support {
namespace {

/// "m/s^2 per m/s^2" as an axis label shows it: "m/s² per m/s²".
std::string display_unit(std::string u) {
    for (std::size_t at; (at = u.find("^2")) != std::string::npos;) u.replace(at, 2, "²");
    return u;
}

const std::string frequency_label = "frequency / Hz";

}  // namespace

std::optional<plot::figure> main_sensitivity_figure(const std::vector<labelled_result>& runs) {
    plot::figure f;
    f.title = "Main sensitivity against frequency (error bars: expanded uncertainty U)";
    for (int i = 0; i < 3; ++i) {
        plot::chart c;
        const std::string name = std::string("S_") + axis_name(i) + axis_name(i);
        c.title = name;
        c.x_label = frequency_label;
        c.log_x = true;
        std::string unit;
        for (std::size_t n = 0; n < runs.size(); ++n) {
            const calibration_result& r = *runs[n].result;
            plot::series s;
            s.name = runs[n].label;
            s.colour = plot::colour(n);
            for (const auto& p : r.points) {
                const auto& v = p.sensitivity[i][i];
                if (!v) continue;
                plot::point pt{p.frequency_hz, *v, std::nullopt};
                if (p.uncertainty && p.uncertainty->main[i])
                    pt.error = p.uncertainty->main[i]->expanded_relative * std::fabs(*v);
                s.points.push_back(pt);
            }
            std::sort(s.points.begin(), s.points.end(), [](auto& a, auto& b) { return a.x < b.x; });
            if (!s.points.empty()) {
                unit = r.unit;
                c.lines.push_back(std::move(s));
            }
        }
        if (c.lines.empty()) continue;
        c.y_label = name + " / (" + display_unit(unit) + ")";
        f.charts.push_back(std::move(c));
    }
    if (f.charts.empty()) return std::nullopt;
    return f;
}

std::optional<double> decimal_year(const std::string& utc) {
    std::tm t{};
    char z = 0;
    if (std::sscanf(utc.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%c", &t.tm_year, &t.tm_mon, &t.tm_mday,
                    &t.tm_hour, &t.tm_min, &t.tm_sec, &z) != 7 ||
        z != 'Z')
        return std::nullopt;
    const int year = t.tm_year;
    t.tm_year -= 1900;
    t.tm_mon -= 1;
    const std::time_t at = timegm(&t);
    std::tm start{};
    start.tm_year = year - 1900;
    start.tm_mday = 1;
    std::tm next = start;
    next.tm_year += 1;
    const std::time_t a = timegm(&start), b = timegm(&next);
    if (at == -1 || a == -1 || b <= a) return std::nullopt;
    return year + static_cast<double>(at - a) / static_cast<double>(b - a);
}

std::optional<plot::figure> history_figure(std::vector<dated_result> runs) {
    std::sort(runs.begin(), runs.end(), [](auto& a, auto& b) { return a.year < b.year; });
    if (runs.size() < 2 || runs.back().year - runs.front().year < 1.0 / 365.25) return std::nullopt;
    std::vector<double> frequencies;
    for (const auto& d : runs)
        for (const auto& p : d.result->points) frequencies.push_back(p.frequency_hz);
    std::sort(frequencies.begin(), frequencies.end());
    frequencies.erase(std::unique(frequencies.begin(), frequencies.end()), frequencies.end());
    plot::figure f;
    f.title = "Main sensitivity against calibration date (error bars: expanded uncertainty U)";
    for (int i = 0; i < 3; ++i) {
        plot::chart c;
        const std::string name = std::string("S_") + axis_name(i) + axis_name(i);
        c.title = name;
        c.x_label = "calibration date / year";
        std::string unit;
        for (std::size_t n = 0; n < frequencies.size(); ++n) {
            plot::series s;
            char label[48];
            std::snprintf(label, sizeof label, "%g Hz", frequencies[n]);
            s.name = label;
            s.colour = plot::colour(n);
            for (const auto& d : runs)
                for (const auto& p : d.result->points) {
                    const auto& v = p.sensitivity[i][i];
                    if (p.frequency_hz != frequencies[n] || !v) continue;
                    plot::point pt{d.year, *v, std::nullopt};
                    if (p.uncertainty && p.uncertainty->main[i])
                        pt.error = p.uncertainty->main[i]->expanded_relative * std::fabs(*v);
                    s.points.push_back(pt);
                    unit = d.result->unit;
                }
            if (!s.points.empty()) c.lines.push_back(std::move(s));
        }
        if (c.lines.empty()) continue;
        c.y_label = name + " / (" + display_unit(unit) + ")";
        f.charts.push_back(std::move(c));
    }
    if (f.charts.empty()) return std::nullopt;
    return f;
}

std::optional<plot::figure> frequency_response_figure(const calibration_result& r) {
    plot::figure f;
    f.title = "Frequency response of the main sensitivities";
    plot::chart mag, phase;
    mag.title = "magnitude";
    mag.x_label = phase.x_label = frequency_label;
    mag.log_x = phase.log_x = true;
    mag.y_label = "|S_ii| / (" + display_unit(r.unit) + ")";
    phase.title = "phase (error bars: expanded uncertainty U)";
    phase.y_label = "phase of S_ii / °";
    for (int i = 0; i < 3; ++i) {
        plot::series m, ph;
        m.name = ph.name = std::string("S_") + axis_name(i) + axis_name(i);
        m.colour = ph.colour = plot::colour(static_cast<std::size_t>(i));
        for (const auto& p : r.points) {
            if (p.sensitivity[i][i])
                m.points.push_back({p.frequency_hz, std::fabs(*p.sensitivity[i][i]), std::nullopt});
            if (p.phase_deg[i][i]) {
                plot::point pt{p.frequency_hz, *p.phase_deg[i][i], std::nullopt};
                if (p.uncertainty && p.uncertainty->phase[i])
                    pt.error = p.uncertainty->phase[i]->expanded_deg;
                ph.points.push_back(pt);
            }
        }
        auto by_x = [](auto& a, auto& b) { return a.x < b.x; };
        std::sort(m.points.begin(), m.points.end(), by_x);
        std::sort(ph.points.begin(), ph.points.end(), by_x);
        if (!m.points.empty()) mag.lines.push_back(std::move(m));
        if (!ph.points.empty()) phase.lines.push_back(std::move(ph));
    }
    if (!mag.lines.empty()) f.charts.push_back(std::move(mag));
    if (!phase.lines.empty()) f.charts.push_back(std::move(phase));
    if (f.charts.empty()) return std::nullopt;
    return f;
}

std::optional<plot::figure> transverse_figure(const calibration_result& r) {
    plot::figure f;
    f.title = "Transverse sensitivity ratios S_ij/S_jj (error bars: U(S_ij)/|S_jj|)";
    plot::chart c;
    c.x_label = frequency_label;
    c.log_x = true;
    c.y_label = "S_ij / S_jj / %";
    std::size_t n = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            if (i == j) continue;
            plot::series s;
            s.name = std::string("S_") + axis_name(i) + axis_name(j) + "/S_" + axis_name(j) +
                     axis_name(j);
            s.colour = plot::colour(n);
            for (const auto& p : r.points) {
                const auto& v = p.sensitivity[i][j];
                const auto& main = p.sensitivity[j][j];
                if (!v || !main || *main == 0) continue;
                plot::point pt{p.frequency_hz, 100 * *v / *main, std::nullopt};
                if (p.uncertainty && p.uncertainty->transverse[i][j])
                    pt.error = 100 * p.uncertainty->transverse[i][j]->expanded / std::fabs(*main);
                s.points.push_back(pt);
            }
            std::sort(s.points.begin(), s.points.end(), [](auto& a, auto& b) { return a.x < b.x; });
            if (s.points.empty()) continue;
            c.lines.push_back(std::move(s));
            ++n;
        }
    if (c.lines.empty()) return std::nullopt;
    f.charts.push_back(std::move(c));
    return f;
}

plot::figure record_figure(const record_trace& trace) {
    plot::figure f;
    f.title = trace.title;
    const sine_fit fit = fit_sine_3(trace.t, trace.y, trace.frequency_hz);
    const double w = 2 * M_PI * trace.frequency_hz;
    // At most ~3000 points per line: enough for a page or a screen, and a small SVG.
    const std::size_t stride = std::max<std::size_t>(1, trace.t.size() / 3000);
    plot::chart data, residual;
    data.title = "samples and the sine fitted at " + plain_text(trace.frequency_hz) + " Hz";
    data.x_label = residual.x_label = "time / s";
    data.y_label = "output / " + display_unit(trace.unit);
    residual.y_label = "residual / " + display_unit(trace.unit);
    char rms[32];
    std::snprintf(rms, sizeof rms, "%.3g", fit.residual_rms);
    residual.title = "residuals (rms " + std::string(rms) + " " + display_unit(trace.unit) + ")";
    data.height_weight = 2;
    plot::series samples, model, rest;
    samples.name = "samples";
    samples.colour = plot::colour(0);
    samples.markers = false;
    samples.line_width = 1;
    model.name = "fitted sine";
    model.colour = plot::colour(1);
    model.markers = false;
    model.dashed = true;
    model.line_width = 1.6;
    rest.name = "";
    rest.colour = plot::colour(2);
    rest.markers = false;
    rest.line_width = 0.8;
    for (std::size_t n = 0; n < trace.t.size(); n += stride) {
        const double m = (fit.amplitude * std::polar(1.0, w * trace.t[n])).real() + fit.offset;
        samples.points.push_back({trace.t[n], trace.y[n], std::nullopt});
        model.points.push_back({trace.t[n], m, std::nullopt});
        rest.points.push_back({trace.t[n], trace.y[n] - m, std::nullopt});
    }
    data.lines = {std::move(samples), std::move(model)};
    residual.lines = {std::move(rest)};
    f.charts = {std::move(data), std::move(residual)};
    return f;
}

}  // namespace triaxcal::report_support
