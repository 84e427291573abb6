#pragma once
/// A Modbus master (client) over libmodbus, TCP or RTU, owning its libmodbus context.
///
/// Every request is bounded: each attempt waits at most `response_timeout`; a failed attempt
/// (timeout, lost connection, garbled reply, or the exceptions "acknowledge" and "busy") is
/// retried up to `retries` times after an exponential back-off, reconnecting first when the
/// connection was lost or timed out. Other exception responses are the device's answer and are
/// thrown at once. What is thrown is a typed modbus_error (errors.hpp) naming the device, unit,
/// function and address. Not thread-safe: one client per thread, or a lock around it.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "triaxcal/modbus/errors.hpp"
#include "triaxcal/modbus/options.hpp"

namespace triaxcal::modbus {

/// Which 16-bit table a read addresses.
enum class register_table { holding, input };

/// Counters over the client's life, for the run log and the record set.
struct link_statistics {
    std::uint64_t requests = 0;    ///< requests that succeeded
    std::uint64_t retries = 0;     ///< attempts repeated after a transient failure
    std::uint64_t reconnects = 0;  ///< connections re-established after a loss or timeout
};

/// Told about each transient failure before its retry: the error that would be thrown if it
/// were the last attempt, and the attempt number (1-based) that failed. For the run log.
using retry_observer = std::function<void(const modbus_error& failure, int attempt)>;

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

    /// Connects now (requests also connect on demand), retrying like a request.
    void connect();
    /// Closes the connection; the next request reconnects.
    void close() noexcept;
    bool connected() const noexcept;

    std::vector<std::uint16_t> read_registers(register_table table, int address, int count);
    std::vector<std::uint16_t> read_holding_registers(int address, int count) {
        return read_registers(register_table::holding, address, count);
    }
    std::vector<std::uint16_t> read_input_registers(int address, int count) {
        return read_registers(register_table::input, address, count);
    }
    std::vector<bool> read_coils(int address, int count);
    std::vector<bool> read_discrete_inputs(int address, int count);

    void write_register(int address, std::uint16_t value);
    void write_registers(int address, std::span<const std::uint16_t> values);
    void write_coil(int address, bool value);
    void write_coils(int address, const std::vector<bool>& values);

    /// 32-bit values in two consecutive registers (one request), in the configured word order.
    float read_float(register_table table, int address);
    std::int32_t read_int32(register_table table, int address);
    std::uint32_t read_uint32(register_table table, int address);
    void write_float(int address, float value);
    void write_int32(int address, std::int32_t value);
    void write_uint32(int address, std::uint32_t value);

    const options& settings() const noexcept;
    link_statistics statistics() const noexcept;
    void set_retry_observer(retry_observer observer);

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

}  // namespace triaxcal::modbus
