#include "sequencer/plan.hpp"

#include <cstdio>

namespace triaxcal::sequencer {

const char* to_string(step_kind k) {
    switch (k) {
        case step_kind::mount: return "mount";
        case step_kind::excite: return "excite";
        case step_kind::acquire: return "acquire";
        case step_kind::ramp_down: return "ramp-down";
        case step_kind::analyze: return "analyze";
        case step_kind::report: return "report";
    }
    return "?";
}

double plan::total_bench_time_s() const {
    double t = 0;
    for (const auto& s : steps) t += s.bench_time_s;
    return t;
}

namespace {
std::string format(const char* fmt, double a, double b = 0, double c = 0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, fmt, a, b, c);
    return buf;
}
}  // namespace

plan make_plan(const procedure::procedure& p, std::vector<procedure::excitation_point> points,
               double ramp_s) {
    plan out;
    out.points = std::move(points);
    int current_mounting = -1;
    bool running = false;
    for (std::size_t i = 0; i < out.points.size(); ++i) {
        const auto& pt = out.points[i];
        if (pt.mounting_index != current_mounting) {
            if (running) {
                out.steps.push_back({step_kind::ramp_down, current_mounting, -1, 0, ramp_s,
                                     "ramp down before remounting"});
                running = false;
            }
            current_mounting = pt.mounting_index;
            const auto& m = p.mountings.at(static_cast<std::size_t>(current_mounting));
            out.steps.push_back({step_kind::mount, current_mounting, -1, 0, 0,
                                 "mounting " + std::to_string(current_mounting + 1) + ": " + m.label});
        }
        // Changing frequency while running ramps down to rest and up again.
        const double ramp = running ? 2 * ramp_s : ramp_s;
        out.steps.push_back({step_kind::excite, current_mounting, static_cast<int>(i), 0,
                             ramp + pt.settle_s,
                             format("%g Hz at %.4g m/s^2, settle %.3g s", pt.frequency_hz,
                                    pt.acceleration_mps2, pt.settle_s)});
        running = true;
        for (int r = 0; r < pt.repeats; ++r)
            out.steps.push_back({step_kind::acquire, current_mounting, static_cast<int>(i), r,
                                 pt.acquire_s,
                                 format("%g Hz, %.4g s", pt.frequency_hz, pt.acquire_s) +
                                     (pt.repeats > 1 ? ", repeat " + std::to_string(r + 1) : "")});
    }
    if (running)
        out.steps.push_back({step_kind::ramp_down, current_mounting, -1, 0, ramp_s, "ramp down"});
    out.steps.push_back({step_kind::analyze, -1, -1, 0, 0, p.method});
    for (const auto& r : p.reports) out.steps.push_back({step_kind::report, -1, -1, 0, 0, r.format});
    return out;
}

}  // namespace triaxcal::sequencer
