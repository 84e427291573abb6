#pragma once
// A Method-3 run of the shipped procedure against a fresh emulator, and what the tests read
// back from its output directory.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "processes.hpp"

namespace triaxcal::emulated {

inline constexpr const char* own_clock_dut = "examples/duts/mems-own-clock.yaml";

struct emulated_run {
    finished host;             ///< the triaxcal process
    fs::path out;              ///< its output directory
    std::string emulator_err;  ///< the emulator's standard error after SIGTERM
};

/// The triaxcal command line running procedures/method3-matrix.yaml on `bench` into `out`.
std::vector<std::string> method3_command(const fs::path& bench, const fs::path& out);
/// Starts an emulator with `emulator_args`, runs Method 3 over it on examples/benches/`bench`
/// (bounded by `timeout_s`), stops the emulator.
emulated_run run_method3(const std::vector<std::string>& emulator_args, double timeout_s = 120,
                         const std::string& bench = "emulated.yaml");

/// Starts an emulator serving `dut` with `emulator_args`, runs `procedure` (a path) on
/// examples/benches/`bench` over it with that DUT, stops the emulator.
emulated_run run_procedure(const std::vector<std::string>& emulator_args,
                           const std::string& procedure, const std::string& bench,
                           const std::string& dut, double timeout_s = 120);

/// Records kept in a run's directory (reference files on disk).
int records_on_disk(const fs::path& run);
/// The roles of the journal's "close ROLE PLUGIN" lines, in order.
std::vector<std::string> closed_roles(const fs::path& run);
nlohmann::json results(const fs::path& run);

}  // namespace triaxcal::emulated
