#pragma once
/// Running a campaign (docs/campaigns.md): each DUT in turn on the bench as a normal run into
/// OUT/<nn>-<asset>/, its calibration and the item's verdict recorded in one transaction, then
/// the campaign summary. Takes a resolved list of items, so a caller other than `campaign run`
/// (a schedule of the assets that are due) can build a campaign and run it the same way.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "lab/campaign_file.hpp"
#include "lab/campaign_store.hpp"
#include "registry/registry.hpp"
#include "sequencer/console_host.hpp"
#include "sequencer/run.hpp"
#include "store/database.hpp"

namespace triaxcal::lab {

/// A campaign refused before anything ran (exists already, held by another process, its file
/// changed since it started): exit code 2 on the command line.
class campaign_refused : public error {
public:
    using error::error;
    ~campaign_refused() override;
};

struct campaign_settings {
    sequencer::console_options console;
    bool monte_carlo = false;
    std::string operator_name;  ///< "" : default_operator()
    /// The traceability guard's outcome over the campaign's bench (cli/traceability_guard.hpp),
    /// checked before the campaign starts or resumes: every DUT's run keeps the record and, when
    /// the guard was overridden, carries the note (run_settings::traceability, override_note).
    std::string traceability;
    std::string override_note;
    /// Prints a DUT's run as `triaxcal run` does (its summary and end lines).
    std::function<void(const sequencer::run_outcome&, const std::filesystem::path&)> print_run;
};

/// The row of a new campaign of `def` over `items`, into `out_dir` with `seed` (not stored).
campaign_row new_campaign(const campaign_definition& def, const std::vector<campaign_item>& items,
                          const std::filesystem::path& out_dir, unsigned long long seed);

/// Loads every item's procedure, bench and DUT with the campaign's limits and reports, as a run
/// would (a Lua procedure: in plan mode, as `validate` does): every problem of every item as one validation_error, before anything is written.
void check_campaign_inputs(registry::plugin_registry& plugins, const campaign_definition& def,
                           const std::vector<campaign_item>& items);

/// Holds a campaign for one process: an exclusive lock on OUT/campaign.lock and, on PostgreSQL,
/// an advisory lock on the campaign id (benches on other machines). Refuses (campaign_refused)
/// when another process holds either.
class campaign_lock {
public:
    campaign_lock(store::database& db, const std::string& id, const std::filesystem::path& out_dir);
    ~campaign_lock();
    campaign_lock(const campaign_lock&) = delete;
    campaign_lock& operator=(const campaign_lock&) = delete;

private:
    store::database& db_;
    long long key_ = 0;
    bool advisory_ = false;
    int fd_ = -1;
};

/// Runs the items of `row` that are not done (the caller holds its campaign_lock; the row is in
/// the store). Pending items start in OUT/<nn>-<asset>/; an item that was running when the
/// process died is resumed in its directory (run --resume), or, when that directory holds no
/// record set to resume, re-run in a fresh one with the old one kept and noted. Returns the
/// exit code: 0 every DUT passed, 1 any failed, or the code of the run that stopped the
/// campaign (3 aborted, 4 error, 5 bench not safe) with the campaign marked aborted.
int run_campaign(store::database& db, registry::plugin_registry& plugins,
                 const campaign_definition& def, campaign_row& row, const campaign_settings& s,
                 std::istream& in, std::ostream& out, std::ostream& err);

/// The exit code of a finished campaign from its items' verdicts.
int campaign_exit_code(const campaign_row& row);

}  // namespace triaxcal::lab
