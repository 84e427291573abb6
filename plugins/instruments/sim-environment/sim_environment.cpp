// sim-environment: the simulated lab's temperature and humidity transmitter, read by the host
// with every acquisition (drivers/sim environment_model, on the bench clock).
#include <sstream>

#include "triaxcal/error.hpp"
#include "triaxcal/instrument.hpp"
#include "triaxcal/plugin.hpp"
#include "triaxcal/sim/environment_model.hpp"

namespace triaxcal::instruments {

class sim_environment final : public environment_sensor {
public:
    explicit sim_environment(const instrument_context& c)
        : host_(c.host),
          settings_{c.settings.number("temperature_c"), c.settings.number("drift_c_per_hour"),
                    c.settings.number("temperature_noise_c"), c.settings.number("humidity_percent"),
                    c.settings.number("humidity_noise_percent")},
          model_(settings_, sim::random_stream(c.seed, c.role.empty() ? "environment" : c.role)) {
        if (!host_) throw instrument_error("environment", "sim-environment needs the bench clock");
    }
    std::string identity() const override {
        std::ostringstream o;
        o << "triaxcal simulated environment transmitter sim-environment 1.0.0 (" << settings_.temperature_c
          << " degC, drift " << settings_.drift_c_per_hour << " degC/h, " << settings_.humidity_percent
          << " %RH)";
        return o.str();
    }
    void open() override {}
    void close() noexcept override {}
    environment_reading read() override {
        const sim::environment_sample s = model_.read(host_->now());
        return {s.temperature_c, s.humidity_percent};
    }

private:
    host_services* host_;
    sim::environment_settings settings_;
    sim::environment_model model_;
};

}  // namespace triaxcal::instruments

TRIAXCAL_INSTRUMENT_PLUGIN("sim-environment", "1.0.0", triaxcal::instruments::sim_environment)
