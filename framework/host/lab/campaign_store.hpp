#pragma once
/// Campaigns and their items in the lab store (tables campaigns, campaign_items; docs/campaigns.md).
/// Every change of state is one transaction; a finished item's verdict is written in the same
/// transaction as its calibration (campaign_runner.cpp), so a kill never leaves one without the other.
#include <optional>
#include <string>
#include <vector>

#include "store/database.hpp"

namespace triaxcal::lab {

struct campaign_item_row {
    int position = 0;
    std::string asset_id;
    std::string dut_file;
    std::string status = "pending";  ///< pending, running (started, not finished), done, skipped
    std::string verdict;             ///< of a done item: pass, fail, conditional-pass, …
    std::optional<long long> calibration_id;
    std::string run_dir;
    std::string reason;              ///< why a done item did not pass (one line per check)
    std::vector<std::string> earlier_run_dirs;  ///< kept from attempts that could not be resumed
    std::string started_utc, finished_utc;
};

struct campaign_row {
    std::string id;
    std::string name;
    std::string file, file_sha256;
    std::string status = "running";  ///< running, finished, aborted
    std::string started_utc, finished_utc;
    std::string out_dir;
    unsigned long long seed = 1;
    std::vector<campaign_item_row> items;  ///< by position
};

/// Inserts the campaign and its items in one transaction. Throws error when a campaign with its
/// id exists (naming its state), or an item's asset is unknown; nothing is written then.
void create_campaign(store::database& db, const campaign_row& c);

std::optional<campaign_row> find_campaign(store::database& db, const std::string& id);
/// The campaign `id`, or an error naming it.
campaign_row require_campaign(store::database& db, const std::string& id);
/// Every campaign, oldest first, with its items.
std::vector<campaign_row> list_campaigns(store::database& db);

void set_campaign_status(store::database& db, const std::string& id, const std::string& status);

/// The item starts (or restarts) in `run_dir`; `earlier` are the directories kept from attempts
/// before it. One transaction.
void start_item(store::database& db, const std::string& campaign, const campaign_item_row& item);

/// Marks the item done with its verdict, calibration and reason: no transaction of its own (it
/// runs inside the calibration's, or inside finish_item_alone's).
void finish_item_in(store::database& db, const std::string& campaign, const campaign_item_row& item);
/// finish_item_in in a transaction of its own (the calibration was recorded already).
void finish_item_alone(store::database& db, const std::string& campaign,
                       const campaign_item_row& item);

}  // namespace triaxcal::lab
