#include "triaxcal/serial/errors.hpp"

namespace triaxcal::serial {

serial_error::~serial_error() = default;
timeout_error::~timeout_error() = default;
connection_error::~connection_error() = default;

}  // namespace triaxcal::serial
