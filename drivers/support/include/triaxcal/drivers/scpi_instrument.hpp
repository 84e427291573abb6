#pragma once
/// What the SCPI instrument plugins share: an operation safe to repeat, run again after a timeout
/// or a lost connection with each retry logged, its fault naming the instrument; and a command of
/// the model's table sent line by line, each checked with SYST:ERR?. (Header-only like the rest of
/// drivers/support; the plugin links triaxcal_scpi itself.)
#include <map>
#include <string>

#include "triaxcal/drivers/instrument_support.hpp"
#include "triaxcal/scpi/client.hpp"
#include "triaxcal/scpi/command_table.hpp"
#include "triaxcal/scpi/retry.hpp"

namespace triaxcal::drivers {

/// `op` under scpi::retry_transient (1 + `retries` attempts), a warning in the run log before
/// each retry, and a driver error relabelled with `label` and `doing`.
template <class Op>
auto scpi_retried(const std::string& label, host_services& host, int retries, const std::string& doing,
                  Op&& op) -> decltype(op()) {
    return labelled(label, doing, [&] {
        return scpi::retry_transient(
            retries,
            [&](const scpi::scpi_error& e, int attempt) {
                host.log_warning(label + ": " + doing + ": " + e.detail() + "; retrying (attempt " +
                                 std::to_string(attempt + 1) + " of " + std::to_string(retries + 1) + ")");
            },
            op);
    });
}

/// Sends the lines of command `name` of `table` with `values` filled in, each checked with
/// SYST:ERR? and retried as scpi_retried does.
inline void send_scpi_command(scpi::client& client, const scpi::command_table& table,
                              const std::string& label, host_services& host, int retries,
                              const std::string& name, const std::map<std::string, double>& values) {
    for (const std::string& line : table.expand(name, values))
        scpi_retried(label, host, retries, line, [&] { client.send_checked(line); });
}

}  // namespace triaxcal::drivers
