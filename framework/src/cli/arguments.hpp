#pragma once
/// A small, strict argument parser: positional arguments, --flag and --option VALUE (or
/// --option=VALUE); unknown options are errors, with a suggestion.
#include <map>
#include <set>
#include <string>
#include <vector>

namespace triaxcal::cli {

struct arguments {
    std::vector<std::string> positional;
    std::map<std::string, std::vector<std::string>> options;  ///< repeated options accumulate
    std::set<std::string> flags;

    bool flag(const std::string& name) const { return flags.count(name) != 0; }
    std::string option(const std::string& name, const std::string& fallback = "") const;
    const std::vector<std::string>& all(const std::string& name) const;
};

/// Throws triaxcal::error with a usage message on an unknown or incomplete option.
arguments parse_arguments(const std::vector<std::string>& args, const std::set<std::string>& options,
                          const std::set<std::string>& flags);

}  // namespace triaxcal::cli
