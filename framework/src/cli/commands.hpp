#pragma once
/// The triaxcal command line (docs/cli.md). Each command returns the process exit code.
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

}  // namespace triaxcal::cli
