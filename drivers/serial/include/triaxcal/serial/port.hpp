#pragma once
/// A serial port (Boost.Asio serial_port, kept out of this header) and the DUT sample stream
/// read through it. Every read and write has a deadline. Not thread-safe.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "triaxcal/serial/decoders.hpp"
#include "triaxcal/serial/errors.hpp"
#include "triaxcal/serial/options.hpp"

namespace triaxcal::serial {

using timeout_override = std::optional<std::chrono::milliseconds>;

class TRIAXCAL_API port {
public:
    explicit port(options settings);
    ~port();
    port(port&&) noexcept;
    port& operator=(port&&) noexcept;

    /// Opens and configures the line (raw mode, baud, parity, bits, flow); connection_error.
    void open();
    void close() noexcept;
    bool is_open() const noexcept;
    /// Waits up to `timeout` for bytes; returns how many were read (0: none arrived, which is
    /// not an error here). connection_error if the device went away.
    std::size_t read_some(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout);
    /// Writes all of `bytes` within `timeout`, or throws timeout_error.
    void write(std::span<const std::uint8_t> bytes, std::chrono::milliseconds timeout);
    /// Drops whatever the driver has received but nobody read yet.
    void discard_input() noexcept;
    const options& settings() const noexcept;

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

/// The DUT's samples: a port and the decoder for its format.
class TRIAXCAL_API sample_stream {
public:
    explicit sample_stream(options settings);
    /// Parses `uri` with parse_options.
    explicit sample_stream(std::string_view uri);
    ~sample_stream();
    sample_stream(sample_stream&&) noexcept;
    sample_stream& operator=(sample_stream&&) noexcept;

    void open();
    void close() noexcept;
    bool is_open() const noexcept;
    /// The samples decoded from what arrives within `timeout` (perhaps none).
    std::vector<stream_sample> poll(std::chrono::milliseconds timeout);
    /// Exactly `count` samples (those decoded beyond are kept for the next call); throws
    /// timeout_error if they have not all come within the timeout (options::timeout).
    std::vector<stream_sample> read(std::size_t count, timeout_override timeout = {});
    /// Drops queued bytes, held samples and any partial frame: the next sample read is one
    /// that arrives after this call (at arm(), say).
    void discard() noexcept;
    stream_statistics statistics() const noexcept;
    const options& settings() const noexcept;

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

}  // namespace triaxcal::serial
