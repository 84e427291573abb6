#pragma once
/// `triaxcal due`: the assets due or overdue for recalibration (docs/cli.md, docs/lab-store.md).
#include <chrono>
#include <iosfwd>
#include <string>
#include <vector>

namespace triaxcal::cli {

int due(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// The seconds of a --within value: digits then d (days) or w (weeks), e.g. 30d, 12w, 0d, at
/// most 100 years. Throws usage_error naming the option and the value otherwise.
std::chrono::seconds parse_within(const std::string& text);

}  // namespace triaxcal::cli
