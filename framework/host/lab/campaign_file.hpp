#pragma once
/// Campaign files (format triaxcal-campaign/1, docs/campaigns.md): which assets to qualify, with
/// which procedure, bench, acceptance limits and reports; and their resolution against the lab
/// store into the ordered list of items a campaign runs.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "procedure/model.hpp"
#include "registry/registry.hpp"
#include "store/database.hpp"
#include "triaxcal/error.hpp"

namespace triaxcal::lab {

inline constexpr const char* campaign_format = "triaxcal-campaign/1";

/// One `duts:` entry naming an asset (its DUT file given, or found in `dut_files:` by model).
struct campaign_dut_entry {
    std::string asset;
    std::string dut_file;  ///< resolved; "" when the entry names none
    source_location where;
};

/// `duts: {query: {...}}`: the store's non-retired DUT assets matching every field given.
struct campaign_query {
    std::string model, owner, location;
    source_location where;
};

/// A campaign file as read (relative paths resolved against its directory).
struct campaign_definition {
    std::string file;
    std::string file_sha256;
    std::string id;
    std::string name;
    std::vector<campaign_dut_entry> duts;  ///< the list form
    std::optional<campaign_query> query;   ///< or the query form
    struct model_file {
        std::string file;
        source_location where;
    };
    std::map<std::string, model_file> dut_files;  ///< model → DUT file
    std::string procedure;
    std::string bench;
    procedure::limits_spec limits;
    bool limits_given = false;
    /// The reports of each DUT's run (replacing the procedure's) when `reports_given`.
    std::vector<procedure::report_spec> reports;
    bool reports_given = false;
};

/// Reads and checks `text` as the campaign file `file`: every key, type and range, the files it
/// names (relative to its directory) and the report ids against `plugins`. Every problem is
/// collected and thrown as one validation_error (file:line:col each).
campaign_definition parse_campaign(const std::string& text, const std::string& file,
                                   const registry::plugin_registry& plugins);
/// parse_campaign of the file's contents (a file that cannot be read is a validation_error).
campaign_definition read_campaign_file(const std::string& file,
                                       const registry::plugin_registry& plugins);

/// One DUT of a campaign, in the order it is run.
struct campaign_item {
    int position = 0;  ///< 1, 2, …
    std::string asset_id;
    std::string dut_file;
    std::string model, serial;
};

/// The items of `def` against the store: the listed assets (each must exist, be a DUT and not be
/// retired, and be listed once), or those the query matches (non-retired DUTs, in id order; none
/// is an error); each with its DUT file (its entry's, else `dut_files:` by its model). Every
/// problem is thrown as one validation_error at the campaign file's line and column.
std::vector<campaign_item> resolve_campaign_items(store::database& db,
                                                  const campaign_definition& def);

}  // namespace triaxcal::lab
