#pragma once
/// Typed SCPI errors: instrument_errors whose instrument is the URI and whose message names the
/// command, e.g.
///
///     scpi+tcp://127.0.0.1:5025: "SOUR:FREQ 1e9": instrument error -222,"Data out of range"
#include <string>
#include <vector>

#include "triaxcal/error.hpp"

namespace triaxcal::scpi {

/// One entry of the instrument's error queue, as `SYST:ERR?` reports it.
struct error_entry {
    int code = 0;         ///< 0 = no error; negative: SCPI-defined; positive: device-specific
    std::string message;  ///< the quoted text, unquoted
};

class TRIAXCAL_API scpi_error : public instrument_error {
public:
    /// `command` is what was sent ("connect" for a connection).
    scpi_error(std::string uri, std::string command, const std::string& reason);
    ~scpi_error() override;
    const std::string& command() const noexcept { return command_; }

private:
    std::string command_;
};

/// No complete reply (or the write did not finish) within the timeout.
class TRIAXCAL_API timeout_error : public scpi_error {
public:
    using scpi_error::scpi_error;
    ~timeout_error() override;
};

/// Could not connect, or the connection was closed or reset.
class TRIAXCAL_API connection_error : public scpi_error {
public:
    using scpi_error::scpi_error;
    ~connection_error() override;
};

/// A reply that is not what the command calls for (malformed *IDN?, block header, number…).
class TRIAXCAL_API protocol_error : public scpi_error {
public:
    using scpi_error::scpi_error;
    ~protocol_error() override;
};

/// The instrument accepted the bytes but reported errors for the command (SYST:ERR?).
class TRIAXCAL_API command_error : public scpi_error {
public:
    command_error(std::string uri, std::string command, std::vector<error_entry> errors);
    ~command_error() override;
    const std::vector<error_entry>& errors() const noexcept { return errors_; }

private:
    std::vector<error_entry> errors_;
};

}  // namespace triaxcal::scpi
