#pragma once
/// Resending, the SCPI plugin's decision (the client never resends: commands can have effects).
/// For an operation the plugin knows to be safe to repeat — a query, or commands that set a
/// value — retry_transient runs it again after a timeout or a lost connection (the client has
/// already closed the socket, so the next attempt reconnects and no late reply is misread).
#include <functional>

#include "triaxcal/scpi/errors.hpp"

namespace triaxcal::scpi {

/// Told about each failed attempt before the next one (for the run log).
using retry_notice = std::function<void(const scpi_error& failure, int attempt)>;

/// Runs `op` up to 1 + `retries` times while it throws timeout_error or connection_error;
/// the last attempt's error propagates. Other errors (a command_error, a protocol_error from
/// a reply of the wrong form) are the instrument's answer and propagate at once.
template <class Op>
auto retry_transient(int retries, const retry_notice& notice, Op&& op) -> decltype(op()) {
    for (int attempt = 1;; ++attempt) {
        try {
            return op();
        } catch (const timeout_error& e) {
            if (attempt > retries) throw;
            if (notice) notice(e, attempt);
        } catch (const connection_error& e) {
            if (attempt > retries) throw;
            if (notice) notice(e, attempt);
        }
    }
}

}  // namespace triaxcal::scpi
