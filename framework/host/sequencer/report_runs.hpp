#pragma once
/// `triaxcal report DIR... --format ID...`: the reports of existing runs, rendered from each run
/// directory's results.json (through the one codec) and what the run directory records: one
/// run (on_run_start, on_result, on_run_end per format) or several runs of one DUT together
/// (on_runs). The files go to a new directory, never over a run's own (docs/cli.md).
#include <filesystem>
#include <string>
#include <vector>

#include "registry/registry.hpp"
#include "triaxcal/report.hpp"

namespace triaxcal::sequencer {

struct report_request {
    std::vector<std::filesystem::path> dirs;  ///< run directories
    std::vector<std::string> formats;         ///< report plugin ids
    std::string lab;                          ///< --lab FILE: the `lab` setting of reports with one
    std::filesystem::path out_dir;            ///< "" = DIR/reports/<UTC time> of the first DIR
};

struct report_outcome {
    std::filesystem::path out_dir;
    std::vector<run_record> runs;
    std::vector<std::string> failures;  ///< "report <id>: <cause>"
};

/// A refused request: an unknown format, a DIR that is not a run with results, runs of
/// different DUTs, a report that needs a lab file and has none. `option` names the option (or
/// "DIR") for the message; the command turns it into exit code 2.
class report_request_error : public error {
public:
    report_request_error(std::string option, const std::string& what)
        : error(what), option_(std::move(option)) {}
    const std::string& option() const { return option_; }

private:
    std::string option_;
};

/// Reads the runs and checks the request (everything before anything is written).
std::vector<run_record> read_runs(const std::vector<std::filesystem::path>& dirs);

/// Reads, checks and renders. Throws report_request_error (nothing written) or validation_error
/// for a results file that does not read; a report that fails is in `failures`.
report_outcome render_reports(registry::plugin_registry& plugins, const report_request& r);

/// Renders runs that have no directory to read (the results the lab store keeps: `triaxcal
/// history ASSET --report ID`) into `out_dir`, as render_reports does; a report that needs a
/// lab file gets `lab` or is refused (report_request_error).
report_outcome render_run_records(registry::plugin_registry& plugins, std::vector<run_record> runs,
                                  const std::vector<std::string>& formats, const std::string& lab,
                                  const std::filesystem::path& out_dir);

}  // namespace triaxcal::sequencer
