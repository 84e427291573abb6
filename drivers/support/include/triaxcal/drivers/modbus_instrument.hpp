#pragma once
/// What the Modbus instrument plugins share: the client's retries reported in the run log.
/// (Header-only like the rest of drivers/support; the plugin links triaxcal_modbus itself.)
#include <string>

#include "triaxcal/drivers/instrument_support.hpp"
#include "triaxcal/modbus/client.hpp"

namespace triaxcal::drivers {

/// An observer for modbus::client::set_retry_observer: "<label>: <detail>; retrying (attempt k)"
/// as a warning through `host` before each retry. `label` is copied; `host` must outlive the
/// client.
inline modbus::retry_observer log_modbus_retries(host_services& host, std::string label) {
    return [&host, label = std::move(label)](const modbus::modbus_error& e, int attempt) {
        host.log_warning(label + ": " + e.detail() + "; retrying (attempt " + std::to_string(attempt + 1) + ")");
    };
}

}  // namespace triaxcal::drivers
