#pragma once
/// A SCPI client over raw TCP (Boost.Asio, kept out of this header). Every operation has a
/// deadline (options::timeout, or the one passed in): nothing waits without bound. After a
/// timeout, a lost connection or a malformed reply the socket is closed, because a late reply
/// would otherwise be read as the answer to the next query; the next call reconnects. Commands
/// are not retried here: SCPI commands can have effects (INIT, *TRG), so whether to resend is
/// the instrument plugin's decision. Not thread-safe.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "triaxcal/scpi/errors.hpp"
#include "triaxcal/scpi/options.hpp"

namespace triaxcal::scpi {

/// The four fields of an IEEE 488.2 `*IDN?` reply, for the run's record set.
struct identity {
    std::string manufacturer;
    std::string model;
    std::string serial;
    std::string firmware;
};

/// Parses "manufacturer,model,serial,firmware" (fields trimmed); nullopt unless four fields.
TRIAXCAL_API std::optional<identity> parse_identity(std::string_view reply);
/// Parses a `SYST:ERR?` reply, `-113,"Undefined header"` (quotes optional, "" inside the
/// quotes is one "); nullopt if it is not of that form.
TRIAXCAL_API std::optional<error_entry> parse_error_entry(std::string_view reply);
/// An IEEE 488.2 definite-length block, `#<n><length><bytes>`, for a server or emulator.
TRIAXCAL_API std::string encode_block(std::string_view bytes);

using timeout_override = std::optional<std::chrono::milliseconds>;

class TRIAXCAL_API client {
public:
    explicit client(options settings);
    /// Parses `uri` with parse_options.
    explicit client(std::string_view uri);
    ~client();
    client(client&&) noexcept;
    client& operator=(client&&) noexcept;
    client(const client&) = delete;
    client& operator=(const client&) = delete;

    /// Connects now (any operation also connects on demand).
    void connect();
    void close() noexcept;
    bool connected() const noexcept;

    /// Sends `command` and its terminator.
    void write(std::string_view command);
    /// Reads one reply line, without its "\n" or "\r\n".
    std::string read_line(timeout_override timeout = {});
    /// write() then read_line(), under one deadline.
    std::string query(std::string_view command, timeout_override timeout = {});
    /// A query whose reply is one number ("+1.0000E+03"); protocol_error otherwise.
    double query_number(std::string_view command, timeout_override timeout = {});
    /// A query answered by a definite-length block (`CURV?`, `FETC:WAV?`): its bytes.
    std::vector<std::uint8_t> query_block(std::string_view command, timeout_override timeout = {});

    /// `*IDN?`, parsed.
    identity identify();
    /// `*OPC?`: returns once the instrument has finished every pending operation.
    void wait_complete(timeout_override timeout = {});
    /// Sends `command`, then reads `SYST:ERR?` until the queue is empty; throws command_error
    /// with every error the instrument reported, if any.
    void send_checked(std::string_view command);
    /// Drains the error queue (`SYST:ERR?` until code 0, at most 32 entries).
    std::vector<error_entry> read_errors();

    const options& settings() const noexcept;
    void set_timeout(std::chrono::milliseconds timeout) noexcept;

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

}  // namespace triaxcal::scpi
