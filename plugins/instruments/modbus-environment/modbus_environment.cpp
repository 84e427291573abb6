// modbus-environment: a temperature and humidity transmitter on Modbus, read by the host with
// every acquisition (certificates state the conditions; a budget's temperature row uses them).
// Either quantity may be absent from the map: the reading then leaves it unset.
#include <optional>

#include "triaxcal/drivers/instrument_support.hpp"
#include "triaxcal/drivers/modbus_instrument.hpp"
#include "triaxcal/modbus/client.hpp"
#include "triaxcal/modbus/register_map.hpp"
#include "triaxcal/plugin.hpp"

namespace triaxcal::instruments {

class modbus_environment final : public environment_sensor {
public:
    explicit modbus_environment(const instrument_context& c)
        : uri_(c.settings.string("uri")),
          label_(drivers::instrument_label(c.role.empty() ? "environment" : c.role,
                                           "modbus-environment", uri_)),
          host_(c.host) {
        drivers::labelled(label_, "configuration", [&] {
            map_ = modbus::load_register_map(
                drivers::find_data_file(c.settings.string("register_map"), "maps", "register_map")
                    .string());
            if (!map_.has("temperature") && !map_.has("humidity"))
                throw error(map_.file + ": needs a temperature or a humidity register");
            client_.emplace(uri_);
            if (host_)
                client_->set_retry_observer(drivers::log_modbus_retries(*host_, label_));
        });
    }

    std::string identity() const override { return identity_.empty() ? map_.model : identity_; }

    void open() override {
        drivers::labelled(label_, "open", [&] {
            client_->connect();
            identity_ =
                modbus::read_identity(*client_, map_) + " (" + uri_ + ", map " + map_.file + ")";
        });
    }

    void close() noexcept override { client_->close(); }

    environment_reading read() override {
        return drivers::labelled(label_, "read", [&] {
            environment_reading r;
            if (map_.has("temperature"))
                r.temperature_c = modbus::read_value(*client_, map_, map_.at("temperature"));
            if (map_.has("humidity"))
                r.humidity_percent = modbus::read_value(*client_, map_, map_.at("humidity"));
            return r;
        });
    }

private:
    std::string uri_, label_;
    host_services* host_;
    modbus::register_map map_;
    std::optional<modbus::client> client_;
    std::string identity_;
};

}  // namespace triaxcal::instruments

TRIAXCAL_INSTRUMENT_PLUGIN("modbus-environment", "1.0.0", triaxcal::instruments::modbus_environment)
