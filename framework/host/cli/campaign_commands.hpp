#pragma once
/// `triaxcal campaign run|resume|list|show` (docs/campaigns.md).
#include <iosfwd>
#include <string>
#include <vector>

namespace triaxcal::cli {

int campaign(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
             std::ostream& err);
/// `triaxcal schedule run FILE` and `triaxcal scheduler FILE` (docs/campaigns.md, "Schedules").
int schedule(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
             std::ostream& err);
int scheduler(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
              std::ostream& err);

}  // namespace triaxcal::cli
