// modbus-positioner: a motorised rotary stage under the inclined clamp. The clamp fixes θ; the
// stage sets α, so a Method-3 run (one θ, several α) needs no operator. A mounting the stage
// cannot reach — not a clamp mounting, or another θ — is refused with the reason.
#include <cmath>
#include <optional>
#include <sstream>

#include "triaxcal/drivers/instrument_support.hpp"
#include "triaxcal/drivers/modbus_instrument.hpp"
#include "triaxcal/modbus/client.hpp"
#include "triaxcal/modbus/register_map.hpp"
#include "triaxcal/plugin.hpp"

namespace triaxcal::instruments {

namespace {
/// Angle difference folded into (-180, 180].
double angle_gap(double a, double b) {
    double d = std::fmod(a - b, 360.0);
    if (d > 180) d -= 360;
    if (d <= -180) d += 360;
    return d;
}
std::string deg(double v) {
    std::ostringstream o;
    o << v << " deg";
    return o.str();
}
}  // namespace

class modbus_positioner final : public positioner {
public:
    explicit modbus_positioner(const instrument_context& c)
        : uri_(c.settings.string("uri")),
          label_(drivers::instrument_label(c.role.empty() ? "positioner" : c.role,
                                           "modbus-positioner", uri_)),
          host_(c.host),
          theta_(c.settings.number("clamp_theta_deg")),
          theta_tolerance_(c.settings.number("theta_tolerance_deg")),
          alpha_tolerance_(c.settings.number("alpha_tolerance_deg")),
          timeout_(drivers::milliseconds(c.settings.number("move_timeout_s"))),
          poll_(drivers::milliseconds(c.settings.number("poll_interval_ms") / 1000.0)) {
        if (!host_) throw instrument_error(label_, "needs host services (the log)");
        drivers::labelled(label_, "configuration", [&] {
            map_ = modbus::load_register_map(
                drivers::find_data_file(c.settings.string("register_map"), "maps", "register_map")
                    .string(),
                {"target_alpha", "move", "status"});
            client_.emplace(uri_);
            client_->set_retry_observer(drivers::log_modbus_retries(*host_, label_));
        });
    }

    std::string identity() const override { return identity_.empty() ? map_.model : identity_; }

    void open() override {
        drivers::labelled(label_, "open", [&] {
            client_->connect();
            identity_ = modbus::read_identity(*client_, map_) + ", clamp theta " + deg(theta_) +
                        " (" + uri_ + ", map " + map_.file + ")";
        });
        if (map_.has("clamp_theta")) {
            const double reported = drivers::labelled(label_, "open", [&] {
                return modbus::read_value(*client_, map_, map_.at("clamp_theta"));
            });
            if (std::abs(reported - theta_) > theta_tolerance_ + 1e-6)
                throw instrument_error(
                    label_, "open: the stage reports a clamp at theta = " + deg(reported) +
                                ", the bench file says " + deg(theta_) + " (clamp_theta_deg)");
        }
    }

    void close() noexcept override { client_->close(); }

    void mount(const mounting& nominal, const std::string&) override {
        const std::string doing = "mount \"" + nominal.label + "\"";
        if (nominal.fixture != fixture_kind::clamp)
            throw instrument_error(label_, doing +
                                               ": the rotary stage turns the inclined clamp "
                                               "and reaches only clamp mountings");
        if (std::abs(nominal.theta_deg - theta_) > theta_tolerance_)
            throw instrument_error(
                label_, doing + ": cannot reach theta = " + deg(nominal.theta_deg) +
                            ": the clamp on the stage is fixed at theta = " + deg(theta_) +
                            " (clamp_theta_deg)");
        double alpha = std::fmod(nominal.alpha_deg, 360.0);
        if (alpha < 0) alpha += 360;
        drivers::labelled(label_, doing, [&] {
            modbus::write_value(*client_, map_, map_.at("target_alpha"), alpha);
            modbus::write_value(*client_, map_, map_.at("move"), map_.value("move", "go"));
        });
        const double in_position = map_.value("status", "in_position");
        double status = -1;
        const bool done = drivers::poll_until(timeout_, poll_, [&] {
            status = drivers::labelled(label_, doing, [&] {
                return modbus::read_value(*client_, map_, map_.at("status"));
            });
            return status == in_position;
        });
        if (!done)
            throw instrument_error(label_, doing + ": not in position within " +
                                               std::to_string(timeout_.count()) + " ms (status " +
                                               std::to_string(static_cast<int>(status)) + ")");
        if (map_.has("actual_alpha")) {
            const double actual = drivers::labelled(label_, doing, [&] {
                return modbus::read_value(*client_, map_, map_.at("actual_alpha"));
            });
            if (std::abs(angle_gap(actual, alpha)) > alpha_tolerance_)
                throw instrument_error(label_, doing + ": in position at alpha = " + deg(actual) +
                                                   ", target " + deg(alpha));
            host_->log_info(label_ + ": clamp at alpha = " + deg(actual));
        }
    }

private:
    std::string uri_, label_;
    host_services* host_;
    double theta_, theta_tolerance_, alpha_tolerance_;
    std::chrono::milliseconds timeout_, poll_;
    modbus::register_map map_;
    std::optional<modbus::client> client_;
    std::string identity_;
};

}  // namespace triaxcal::instruments

TRIAXCAL_INSTRUMENT_PLUGIN("modbus-positioner", "1.0.0", triaxcal::instruments::modbus_positioner)
