#pragma once
/// A pseudo-terminal pair: the device end (/dev/pts/N) is what a reader opens as its serial
/// port; the program holding this object writes the stream into the other end. For an emulator
/// of a streaming sensor, and for tests of the port reader without hardware.
#include <chrono>
#include <cstdint>
#include <span>
#include <string>

#include "triaxcal/abi.hpp"

namespace triaxcal::serial {

class TRIAXCAL_API pseudo_terminal {
public:
    /// Opens the pair, with the device end in raw mode (no echo, no line editing, 8 bits);
    /// throws connection_error.
    pseudo_terminal();
    /// Closes both ends: a reader then sees the device go away.
    ~pseudo_terminal();
    pseudo_terminal(const pseudo_terminal&) = delete;
    pseudo_terminal& operator=(const pseudo_terminal&) = delete;

    /// The device path, for `serial://<path>`.
    const std::string& device_path() const noexcept { return path_; }
    /// Writes what fits without waiting and returns the count: when the reader lags, the rest
    /// is dropped, as a UART overrun would.
    std::size_t write_some(std::span<const std::uint8_t> bytes);
    /// Writes all of `bytes`, waiting up to `timeout` for room; throws timeout_error.
    void write_all(std::span<const std::uint8_t> bytes, std::chrono::milliseconds timeout);

private:
    int master_ = -1;
    int device_ = -1;  // held open so the line keeps its raw settings between readers
    std::string path_;
};

}  // namespace triaxcal::serial
