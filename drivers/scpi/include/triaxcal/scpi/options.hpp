#pragma once
/// How to reach a SCPI instrument over a raw TCP socket (the "port 5025" convention):
///
///     scpi+tcp://HOST[:PORT]?timeout_ms=2000&terminator=lf&max_block_bytes=67108864
///
/// Every key is optional; docs/drivers.md lists them with their ranges and defaults.
#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>

#include "triaxcal/abi.hpp"

namespace triaxcal::scpi {

struct options {
    std::string uri;  ///< names the instrument in every error message
    std::string host;
    int port = 5025;
    /// Bounds every operation as a whole: a connect, a command, a query (write and read).
    std::chrono::milliseconds timeout{2000};
    std::string terminator = "\n";  ///< appended to each command ("\n" or "\r\n")
    /// A definite-length block announcing more than this is refused before it is read.
    std::size_t max_block_bytes = 64u << 20;
};

/// Parses and checks a `scpi+tcp` URI; throws drivers::uri_error naming the bad part.
TRIAXCAL_API options parse_options(std::string_view uri);

}  // namespace triaxcal::scpi
