#pragma once
/// The triaxcal command line (docs/cli.md). Each command returns the process exit code.
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "registry/registry.hpp"
#include "sequencer/analysis.hpp"

namespace triaxcal::cli {

int main(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
         std::ostream& err);

int run(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);
int validate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int analyze(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int plugins(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int budget(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int compare(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// How `run` and `analyze` evaluate uncertainties: the budget file given, else the one the
/// bench file names (if it still exists), and whether to validate by Monte Carlo.
sequencer::uncertainty_settings analysis_uncertainty(const registry::plugin_registry& plugins,
                                                     const std::string& budget_file,
                                                     const std::string& bench_file, bool monte_carlo,
                                                     unsigned long long seed);

/// Runs a command body, turning the errors every command can meet into messages and exit codes.
int guarded_command(std::ostream& err, const std::function<int()>& body);

}  // namespace triaxcal::cli
