#pragma once
/// How to read a DUT's serial stream, from its connection URI:
///
///     serial:///dev/ttyUSB0?baud=115200&format=csv&columns=t,ax,ay,az&delimiter=comma
///     serial:///dev/ttyACM0?baud=921600&format=framed&timeout_ms=500
///
/// Every key is optional; docs/drivers.md lists them with their ranges and defaults.
#include <chrono>
#include <string>
#include <string_view>
#include <vector>

#include "triaxcal/abi.hpp"

namespace triaxcal::serial {

/// How samples are encoded on the line.
enum class stream_format {
    csv,     ///< one sample per text line, fields as `csv_layout` says
    framed,  ///< binary frames with sync bytes, sequence counter and CRC (frame.hpp)
};

/// The fields of a CSV line. `columns` names them in order: "t", "ax", "ay", "az" must each
/// appear once; any other name is a field that is read past (a temperature, a status word).
struct csv_layout {
    std::vector<std::string> columns{"t", "ax", "ay", "az"};
    char delimiter = ',';
};

enum class flow_control { none, hardware, software };

struct options {
    std::string uri;     ///< names the port in every error message
    std::string device;  ///< e.g. /dev/ttyUSB0 or a pseudo-terminal /dev/pts/N
    int baud = 115200;
    char parity = 'N';  ///< 'N', 'E' or 'O'
    int data_bits = 8;  ///< 5..8
    int stop_bits = 1;  ///< 1 or 2
    flow_control flow = flow_control::none;
    stream_format format = stream_format::csv;
    csv_layout csv;
    /// How long a read waits for the samples it needs before it fails.
    std::chrono::milliseconds timeout{1000};
};

/// Parses and checks a `serial` URI; throws drivers::uri_error naming the bad part.
TRIAXCAL_API options parse_options(std::string_view uri);

}  // namespace triaxcal::serial
