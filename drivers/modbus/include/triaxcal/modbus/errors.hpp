#pragma once
/// Typed Modbus errors. Each is an instrument_error whose instrument is the device's URI and
/// whose message names the unit, the function and the register address, e.g.
///
///     modbus+tcp://127.0.0.1:1502?unit=1: unit 1, read holding registers (0x03) at address 100,
///     count 2: Modbus exception 0x02 (illegal data address)
///
/// so a bench fault reads the same whatever instrument plugin met it.
#include <cstdint>
#include <string>
#include <string_view>

#include "triaxcal/error.hpp"

namespace triaxcal::modbus {

/// The Modbus function codes this driver issues (`connect` names a failed connection).
enum class function : std::uint8_t {
    connect = 0x00,
    read_coils = 0x01,
    read_discrete_inputs = 0x02,
    read_holding_registers = 0x03,
    read_input_registers = 0x04,
    write_single_coil = 0x05,
    write_single_register = 0x06,
    write_multiple_coils = 0x0F,
    write_multiple_registers = 0x10,
};

/// "read holding registers", "write single coil", …
TRIAXCAL_API std::string_view function_name(function f) noexcept;
/// Name of a Modbus exception code: 1 "illegal function", 2 "illegal data address", …
TRIAXCAL_API std::string_view exception_name(int code) noexcept;

/// The request that failed.
struct request {
    int unit = 0;
    function code = function::connect;
    int address = 0;  ///< first register or coil (0-based protocol address)
    int count = 0;    ///< registers or coils asked for or written
    /// "unit 1, read holding registers (0x03) at address 100, count 2"
    TRIAXCAL_API std::string str() const;
};

/// Any Modbus failure. `attempts` is how many times the request was tried before giving up.
class TRIAXCAL_API modbus_error : public instrument_error {
public:
    modbus_error(std::string uri, const request& failed, const std::string& reason,
                 int attempts = 1, int system_error = 0);
    ~modbus_error() override;
    const request& failed_request() const noexcept { return request_; }
    int attempts() const noexcept { return attempts_; }
    /// errno from the transport (ETIMEDOUT, ECONNRESET, …); 0 when the device answered.
    int system_error() const noexcept { return system_error_; }

private:
    request request_;
    int attempts_;
    int system_error_;
};

/// The device answered with a Modbus exception response.
class TRIAXCAL_API exception_error : public modbus_error {
public:
    exception_error(std::string uri, const request& failed, int exception_code, int attempts = 1);
    ~exception_error() override;
    int exception_code() const noexcept { return code_; }

private:
    int code_;
};

/// No (complete) reply within the response timeout, on every attempt.
class TRIAXCAL_API timeout_error : public modbus_error {
public:
    using modbus_error::modbus_error;
    ~timeout_error() override;
};

/// The connection could not be made or was lost, on every attempt.
class TRIAXCAL_API connection_error : public modbus_error {
public:
    using modbus_error::modbus_error;
    ~connection_error() override;
};

/// A reply that does not belong to the request: bad CRC, wrong unit, wrong length or data.
class TRIAXCAL_API protocol_error : public modbus_error {
public:
    using modbus_error::modbus_error;
    ~protocol_error() override;
};

}  // namespace triaxcal::modbus
