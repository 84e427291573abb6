#pragma once
/// A Modbus TCP slave (server) over libmodbus serving a register map from its own thread: what
/// a bench emulator, the driver tests and the benchmark stand a client against. A filter sees
/// each request before it is answered and may inject a fault (exception, late answer, silence,
/// dropped connection); an observer sees it after the map was updated.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "triaxcal/modbus/errors.hpp"

namespace triaxcal::modbus {

/// Sizes of the four tables, each starting at address 0.
struct register_map_size {
    int coils = 0;
    int discrete_inputs = 0;
    int holding_registers = 0;
    int input_registers = 0;
};

/// A request as the server received it. For writes, `count` is the number of values written.
struct server_request {
    int unit = 0;
    int function = 0;  ///< raw function code (also ones the client never sends)
    int address = 0;
    int count = 0;
};

/// What to do with a request. The default answers it normally.
struct server_action {
    int exception_code = 0;              ///< nonzero: answer with this Modbus exception
    std::chrono::milliseconds delay{0};  ///< wait this long before answering
    bool drop_connection = false;        ///< close the client's connection, no answer
    bool no_reply = false;               ///< read the request and never answer it
};

/// Decides, on the server thread, what to do with each request. Should not throw: an exception
/// escaping it is answered with exception 0x04 (server device failure).
using request_filter = std::function<server_action(const server_request&)>;

/// The map as a request_observer sees it: the server holds the lock, so no further locking.
class TRIAXCAL_API register_access {
public:
    std::uint16_t holding_register(int address) const;
    void set_holding_register(int address, std::uint16_t value);
    std::uint16_t input_register(int address) const;
    void set_input_register(int address, std::uint16_t value);
    bool coil(int address) const;
    void set_coil(int address, bool value);
    bool discrete_input(int address) const;
    void set_discrete_input(int address, bool value);

private:
    friend class tcp_server;
    explicit register_access(void* mapping) : mapping_(mapping) {}
    void* mapping_;  // modbus_mapping_t, kept out of this header
};

/// Called on the server thread after a normal answer, holding the map lock (e.g. an emulator
/// reacting to a write of its enable register). Should not throw: an exception escaping it is
/// dropped, the answer having been sent.
using request_observer = std::function<void(const server_request&, register_access&)>;

class TRIAXCAL_API tcp_server {
public:
    /// Listens on `host`:`port` (port 0: a free port the system picks; see port()) and starts
    /// serving. Throws connection_error if it cannot listen.
    tcp_server(register_map_size size, std::string host = "127.0.0.1", int port = 0);
    /// Stops serving, closing every connection (joins the server thread).
    ~tcp_server();
    tcp_server(const tcp_server&) = delete;
    tcp_server& operator=(const tcp_server&) = delete;

    const std::string& host() const noexcept;
    int port() const noexcept;
    /// "modbus+tcp://host:port?unit=1" plus `query` (appended after '&'), for a client.
    std::string uri(const std::string& query = "") const;

    /// Set before or while serving; called on the server thread.
    void set_filter(request_filter filter);
    void set_observer(request_observer observer);

    /// Thread-safe accessors of the map (addresses outside it throw std::out_of_range).
    std::uint16_t holding_register(int address) const;
    void set_holding_register(int address, std::uint16_t value);
    std::uint16_t input_register(int address) const;
    void set_input_register(int address, std::uint16_t value);
    bool coil(int address) const;
    void set_coil(int address, bool value);
    bool discrete_input(int address) const;
    void set_discrete_input(int address, bool value);

    /// Requests received and connections accepted so far.
    std::uint64_t requests() const noexcept;
    std::uint64_t connections() const noexcept;

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

}  // namespace triaxcal::modbus
