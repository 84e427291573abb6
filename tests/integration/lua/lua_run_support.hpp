#pragma once
// Helpers for the Lua integration tests: scripts in a scratch directory, what a run left on
// disk, and the journal's safe-state order.
#include <filesystem>
#include <set>
#include <string>

namespace triaxcal::it {

/// A fresh scratch directory (created), removed with its contents on destruction.
class scratch {
public:
    explicit scratch(const std::string& name);
    ~scratch();
    scratch(const scratch&) = delete;
    scratch& operator=(const scratch&) = delete;
    const std::filesystem::path& path() const { return path_; }
    /// Writes `text` to path()/name and returns the full path.
    std::filesystem::path write(const std::string& name, const std::string& text) const;

private:
    std::filesystem::path path_;
};

std::string read_text(const std::filesystem::path& file);
/// Every file and directory below `dir`, as paths relative to it.
std::set<std::string> tree(const std::filesystem::path& dir);
/// results.json without the fields that name the run rather than its result: run.procedure
/// (the procedure's file name) and run.started_utc (a time stamp). Text, byte for byte.
std::string results_without_run_names(const std::filesystem::path& file);
/// The journal's safe-state lines, in order (the table ramped down, then every instrument
/// closed in reverse order); "" when they are, else what is missing.
std::string safe_state_problem(const std::string& journal);
/// `procedure{...}` on the simulated bench and MEMS DUT (absolute paths), with `extra` keys.
std::string sim_procedure(const std::string& method, const std::string& extra = "");

}  // namespace triaxcal::it
