#pragma once
/// `triaxcal campaign run|resume|list|show` (docs/campaigns.md).
#include <iosfwd>
#include <string>
#include <vector>

namespace triaxcal::cli {

int campaign(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
             std::ostream& err);

}  // namespace triaxcal::cli
