#pragma once
/// Report plugins are listeners: they get run, step and result events and never touch
/// instruments. Each writes its files into the run's output directory.
#include <memory>
#include <string>

#include "triaxcal/parameters.hpp"
#include "triaxcal/result.hpp"

namespace triaxcal {

struct run_info {
    std::string procedure;     ///< path of the procedure file (or record set for analyze)
    std::string output_dir;    ///< where reports write
    std::string bench_id;
    std::string dut_id;
    std::string method;
    unsigned long long seed = 0;
    std::string started_utc;   ///< ISO 8601
    std::string triaxcal_version;
};

struct step_event {
    int index = 0;             ///< 1-based
    int total = 0;
    std::string kind;          ///< "mount", "excite", "acquire", "ramp-down", "analyze", "report"
    std::string label;
    double bench_time_s = 0;
};

class TRIAXCAL_API report {
public:
    virtual ~report() = default;
    virtual void on_run_start(const run_info&) {}
    virtual void on_step(const step_event&) {}
    /// Write the report for the final result. Throws triaxcal::error on failure.
    virtual void on_result(const run_info& run, const calibration_result& result) = 0;
};

using report_factory = std::unique_ptr<report> (*)(const parameter_map& settings);

}  // namespace triaxcal
