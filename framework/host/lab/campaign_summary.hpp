#pragma once
/// A campaign's summary (docs/campaigns.md): yield, the distribution of each main sensitivity
/// over the DUTs per unit, frequency and axis, and each failure with its reason. Computed from
/// the items in the store and each done item's results.json.
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lab/campaign_store.hpp"

namespace triaxcal::lab {

struct sensitivity_distribution {
    std::string unit;
    double frequency_hz = 0;
    int axis = 0;
    std::size_t n = 0;
    double mean = 0, standard_deviation = 0, min = 0, max = 0;  ///< sd: sample (n − 1); 0 for n = 1
};

struct campaign_summary {
    std::string id, name, status;
    std::size_t items = 0, done = 0;
    std::size_t pass = 0, conditional_pass = 0, inconclusive = 0, not_set = 0;
    std::size_t conditional_fail = 0, fail = 0;
    std::vector<sensitivity_distribution> distributions;
    nlohmann::json item_list;  ///< position, asset, verdict, calibration, run_dir, reasons
};

/// Reads each done item's results.json (error naming it when one cannot be read).
campaign_summary summarise_campaign(const campaign_row& row);

nlohmann::json summary_json(const campaign_summary& s);
/// OUT/campaign-summary.json (atomically); returns its path.
std::filesystem::path write_campaign_summary(const campaign_summary& s,
                                             const std::filesystem::path& out_dir);
void print_campaign_summary(const campaign_summary& s, std::ostream& out);

}  // namespace triaxcal::lab
