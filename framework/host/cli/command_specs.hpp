#pragma once
/// What each command accepts (docs/cli.md): the one declaration its parser, its checks and its
/// `--help` are made from.
#include "cli/arguments.hpp"

namespace triaxcal::cli::specs {

const command_spec& run();
const command_spec& validate();
const command_spec& analyze();
const command_spec& budget();
const command_spec& compare();
const command_spec& report();
const command_spec& plugins();
const command_spec& version();

// The lab store's commands (cli/lab_command_specs.cpp).
const command_spec& asset();
const command_spec& history();
const command_spec& db();
/// `campaign` (cli/campaign_command_specs.cpp).
const command_spec& campaign();
/// `schedule run FILE` and `scheduler FILE`: the campaign of what is due (same file).
const command_spec& schedule();
const command_spec& scheduler();
const command_spec& due();  // cli/schedule_commands.cpp
/// --db PATH|URL, as every lab-store command takes it.
option_spec db_option();
/// The options `run` takes to record its calibration in the lab store (--db, --state).
const std::vector<option_spec>& run_recording();

/// Every command, in the order `triaxcal --help` lists them.
std::vector<const command_spec*> all();
/// The command named `name`, or nullptr.
const command_spec* find(const std::string& name);

/// The options only Lua procedures take (--set, --instruction-budget, --memory-limit-mb).
const std::vector<option_spec>& lua_only();

}  // namespace triaxcal::cli::specs
