#pragma once
/// Typed serial errors: instrument_errors whose instrument is the port's URI.
#include <string>

#include "triaxcal/error.hpp"

namespace triaxcal::serial {

class TRIAXCAL_API serial_error : public instrument_error {
public:
    using instrument_error::instrument_error;
    ~serial_error() override;
};

/// The samples (or the room to write) did not come within the timeout.
class TRIAXCAL_API timeout_error : public serial_error {
public:
    using serial_error::serial_error;
    ~timeout_error() override;
};

/// The port could not be opened or configured, or went away (unplugged, emulator stopped).
class TRIAXCAL_API connection_error : public serial_error {
public:
    using serial_error::serial_error;
    ~connection_error() override;
};

}  // namespace triaxcal::serial
