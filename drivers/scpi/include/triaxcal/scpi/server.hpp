#pragma once
/// A line-oriented SCPI TCP server on its own thread: what a bench emulator and the driver
/// tests stand a client against. Each received line goes to a handler, which returns what to
/// send back and may inject a fault (a late answer, silence, a dropped connection).
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "triaxcal/abi.hpp"

namespace triaxcal::scpi {

/// The server's answer to one line.
struct server_response {
    /// Sent followed by "\n" (may hold binary block bytes); nullopt: nothing is sent, as for a
    /// command, or a query the instrument stays silent on.
    std::optional<std::string> reply;
    std::chrono::milliseconds delay{0};  ///< wait this long before sending
    bool drop_connection = false;        ///< close the connection instead of answering
};

/// Called on the server thread with each line (terminator stripped). Should not throw: an
/// exception escaping it drops that connection.
using line_handler = std::function<server_response(const std::string& line)>;

class TRIAXCAL_API server {
public:
    /// Listens on `host`:`port` (0: a free port; see port()). Throws connection_error.
    explicit server(line_handler handler, std::string host = "127.0.0.1", int port = 0);
    /// Stops, closing every connection (joins the server thread).
    ~server();
    server(const server&) = delete;
    server& operator=(const server&) = delete;

    int port() const noexcept;
    /// "scpi+tcp://host:port" plus "?query" when given.
    std::string uri(const std::string& query = "") const;
    std::uint64_t connections() const noexcept;  ///< accepted so far
    std::uint64_t lines() const noexcept;        ///< received so far

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

}  // namespace triaxcal::scpi
