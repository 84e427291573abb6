#pragma once
/// The triaxcal command line (docs/cli.md). Each command returns the process exit code.
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace triaxcal::cli {

int main(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
         std::ostream& err);

int run(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);
int validate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int analyze(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int plugins(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int budget(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int compare(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// Runs a command body, turning the errors every command can meet into messages and exit codes.
int guarded_command(std::ostream& err, const std::function<int()>& body);

}  // namespace triaxcal::cli
