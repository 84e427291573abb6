#pragma once
/// A procedure expanded into the steps the bench will take: mount → excite and settle →
/// acquire (× repeats) → next point → ramp down → next mounting → analyse → report.
#include <string>
#include <vector>

#include "procedure/model.hpp"

namespace triaxcal::sequencer {

enum class step_kind { mount, excite, acquire, ramp_down, analyze, report };
const char* to_string(step_kind k);

struct step {
    step_kind kind = step_kind::mount;
    int mounting_index = -1;
    int point_index = -1;        ///< into plan::points (excite, acquire)
    int repeat = 0;              ///< acquire
    double bench_time_s = 0;     ///< estimated duration on the bench
    std::string label;
};

struct plan {
    std::vector<procedure::excitation_point> points;
    std::vector<step> steps;
    double total_bench_time_s() const;
};

/// Expand the preflighted points (mounting-major, as preflight() returns them) into steps.
/// `ramp_s` is the exciter's ramp time (bench.yaml roles.exciter.ramp_s).
plan make_plan(const procedure::procedure& p, std::vector<procedure::excitation_point> points,
               double ramp_s);

}  // namespace triaxcal::sequencer
