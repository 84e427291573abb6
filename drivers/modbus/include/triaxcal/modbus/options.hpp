#pragma once
/// How to reach a Modbus device, from its connection URI:
///
///     modbus+tcp://HOST[:PORT]?unit=1&timeout_ms=1000&retries=2&backoff_ms=50&word_order=big
///     modbus+rtu:///dev/ttyUSB0?baud=19200&parity=N&data_bits=8&stop_bits=1&unit=3
///
/// Every key is optional; docs/drivers.md lists them with their ranges and defaults.
#include <chrono>
#include <string>
#include <string_view>
#include <variant>

#include "triaxcal/abi.hpp"

namespace triaxcal::modbus {

/// Order of the two 16-bit registers holding a 32-bit value. `big`: the high word at the lower
/// address (the Modbus convention, "ABCD"); `little`: the low word first ("CDAB"). Bytes within
/// a register are always big-endian, as the protocol defines.
enum class word_order { big, little };

/// Modbus TCP: host name or address, port (502 by default).
struct tcp_endpoint {
    std::string host;
    int port = 502;
};

/// Modbus RTU on a serial line.
struct rtu_endpoint {
    std::string device;  ///< e.g. /dev/ttyUSB0
    int baud = 19200;
    char parity = 'N';  ///< 'N', 'E' or 'O'
    int data_bits = 8;  ///< 7 or 8
    int stop_bits = 1;  ///< 1 or 2
};

/// Everything a client needs; parse_options fills it from a URI, a program may also build it.
struct options {
    std::string uri;  ///< names the device in every error message
    std::variant<tcp_endpoint, rtu_endpoint> endpoint;
    int unit = 1;  ///< slave / unit identifier (1..247 on RTU, 0..255 on TCP)
    /// How long one attempt waits for the reply to begin, and at most between its bytes; also
    /// bounds a TCP connect.
    std::chrono::milliseconds response_timeout{1000};
    int retries = 2;  ///< further attempts after a failed first one (0 = no retry)
    /// Pause before the first retry; doubled before each further one, capped at backoff_max.
    std::chrono::milliseconds backoff{50};
    std::chrono::milliseconds backoff_max{2000};
    word_order words = word_order::big;  ///< for the 32-bit helpers
};

/// Parses and checks a `modbus+tcp` or `modbus+rtu` URI; throws drivers::uri_error naming the
/// bad part (unknown keys included, so a typo is not silently ignored).
TRIAXCAL_API options parse_options(std::string_view uri);

}  // namespace triaxcal::modbus
