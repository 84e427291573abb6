#include "triaxcal/modbus/errors.hpp"

#include <cstdio>

namespace triaxcal::modbus {

std::string_view function_name(function f) noexcept {
    switch (f) {
        case function::connect:
            return "connect";
        case function::read_coils:
            return "read coils";
        case function::read_discrete_inputs:
            return "read discrete inputs";
        case function::read_holding_registers:
            return "read holding registers";
        case function::read_input_registers:
            return "read input registers";
        case function::write_single_coil:
            return "write single coil";
        case function::write_single_register:
            return "write single register";
        case function::write_multiple_coils:
            return "write multiple coils";
        case function::write_multiple_registers:
            return "write multiple registers";
    }
    return "unknown function";
}

std::string_view exception_name(int code) noexcept {
    switch (code) {
        case 0x01:
            return "illegal function";
        case 0x02:
            return "illegal data address";
        case 0x03:
            return "illegal data value";
        case 0x04:
            return "server device failure";
        case 0x05:
            return "acknowledge";
        case 0x06:
            return "server device busy";
        case 0x07:
            return "negative acknowledge";
        case 0x08:
            return "memory parity error";
        case 0x0A:
            return "gateway path unavailable";
        case 0x0B:
            return "gateway target device failed to respond";
        default:
            return "unknown exception";
    }
}

std::string request::str() const {
    std::string s = "unit " + std::to_string(unit) + ", " + std::string(function_name(code));
    if (code == function::connect) return s;
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(code));
    return s + " (" + hex + ") at address " + std::to_string(address) + ", count " +
           std::to_string(count);
}

namespace {
std::string describe(const request& r, const std::string& reason, int attempts) {
    std::string s = r.str() + ": " + reason;
    if (attempts > 1) s += " (after " + std::to_string(attempts) + " attempts)";
    return s;
}

std::string exception_reason(int code) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(code));
    return "Modbus exception " + std::string(hex) + " (" + std::string(exception_name(code)) + ")";
}
}  // namespace

modbus_error::modbus_error(std::string uri, const request& failed, const std::string& reason,
                           int attempts, int system_error)
    : instrument_error(std::move(uri), describe(failed, reason, attempts)),
      request_(failed),
      attempts_(attempts),
      system_error_(system_error) {}

exception_error::exception_error(std::string uri, const request& failed, int exception_code,
                                 int attempts)
    : modbus_error(std::move(uri), failed, exception_reason(exception_code), attempts),
      code_(exception_code) {}

modbus_error::~modbus_error() = default;
exception_error::~exception_error() = default;
timeout_error::~timeout_error() = default;
connection_error::~connection_error() = default;
protocol_error::~protocol_error() = default;

}  // namespace triaxcal::modbus
