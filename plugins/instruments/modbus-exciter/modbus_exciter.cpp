// modbus-exciter: a shaker controller or power amplifier on Modbus. What its registers mean is
// here (enable, set point, status, interlock, fault code); where they are and how they scale is
// the register map file, so another controller is a new map, not new code.
#include <optional>

#include "triaxcal/drivers/instrument_support.hpp"
#include "triaxcal/drivers/modbus_instrument.hpp"
#include "triaxcal/modbus/client.hpp"
#include "triaxcal/modbus/register_map.hpp"
#include "triaxcal/plugin.hpp"

namespace triaxcal::instruments {

using drivers::describe;

class modbus_exciter final : public exciter {
public:
    explicit modbus_exciter(const instrument_context& c)
        : role_(c.role.empty() ? "exciter" : c.role),
          uri_(c.settings.string("uri")),
          label_(drivers::instrument_label(role_, "modbus-exciter", uri_)),
          host_(c.host),
          limits_(drivers::limits_from(c.settings)),
          ramp_timeout_(drivers::milliseconds(c.settings.number("ramp_timeout_s"))),
          poll_(drivers::milliseconds(c.settings.number("poll_interval_ms") / 1000.0)) {
        if (!host_) throw instrument_error(label_, "needs host services (bench clock)");
        drivers::labelled(label_, "configuration", [&] {
            map_ = modbus::load_register_map(
                drivers::find_data_file(c.settings.string("register_map"), "maps", "register_map")
                    .string(),
                {"enable", "frequency", "amplitude", "status"});
            client_.emplace(uri_);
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
        check_fault(read_state(),
                    "open: the controller reports a latched fault; clear it at the "
                    "controller before the run");
    }

    void close() noexcept override { client_->close(); }

    void start(const excitation& e) override {
        check_limits(e);
        const std::string doing = "start " + describe(e);
        check_fault(read_state(), doing);
        drivers::labelled(label_, doing, [&] {
            modbus::write_value(*client_, map_, map_.at("frequency"), e.frequency_hz);
            // Never more than the host checked against the limits (preflight clips to them
            // exactly).
            modbus::write_value(*client_, map_, map_.at("amplitude"), e.acceleration_mps2,
                                modbus::rounding::toward_zero);
            if (map_.has("ramp")) modbus::write_value(*client_, map_, map_.at("ramp"), e.ramp_s);
            modbus::write_value(*client_, map_, map_.at("enable"), map_.value("enable", "on"));
        });
        ramp_s_ = e.ramp_s;
        host_->wait(e.ramp_s);
        wait_for({map_.value("status", "at_level")}, doing, "at level");
    }

    void ramp_down() override {
        drivers::labelled(label_, "ramp down", [&] {
            modbus::write_value(*client_, map_, map_.at("enable"), map_.value("enable", "off"));
        });
        host_->wait(ramp_s_);
        // A latched fault means the controller has removed the drive: the table is at rest.
        const controller_state s = wait_for({map_.value("status", "at_rest"), fault_status()},
                                            "ramp down", "at rest", false);
        if (s.status == fault_status())
            host_->log_warning(label_ + ": at rest with a latched " + map_.fault_text(s.fault));
    }

    void emergency_stop() noexcept override {
        try {
            if (map_.has("estop")) {
                modbus::write_value(*client_, map_, map_.at("estop"), map_.value("estop", "stop"));
            } else {
                modbus::write_value(*client_, map_, map_.at("enable"), map_.value("enable", "off"));
            }
        } catch (...) {
            // Last resort: nothing more can be done over this link.
        }
    }

private:
    struct controller_state {
        double status = 0;
        int interlock = 0;
        int fault = 0;
    };

    double fault_status() const {
        const auto g = map_.values.find("status");
        if (g != map_.values.end() && g->second.count("fault")) return g->second.at("fault");
        return -1;
    }

    controller_state read_state() {
        return drivers::labelled(label_, "read status", [&] {
            controller_state s;
            s.status = modbus::read_value(*client_, map_, map_.at("status"));
            if (map_.has("interlock"))
                s.interlock =
                    static_cast<int>(modbus::read_value(*client_, map_, map_.at("interlock")));
            if (map_.has("fault_code"))
                s.fault =
                    static_cast<int>(modbus::read_value(*client_, map_, map_.at("fault_code")));
            return s;
        });
    }

    bool interlock_open(const controller_state& s) const {
        if (!map_.has("interlock")) return false;
        const auto g = map_.values.find("interlock");
        const double closed =
            g != map_.values.end() && g->second.count("closed") ? g->second.at("closed") : 0;
        return s.interlock != closed;
    }

    /// Throws instrument_error naming the fault when the controller reports one.
    void check_fault(const controller_state& s, const std::string& doing) const {
        const bool faulted = s.status == fault_status() || s.fault != 0;
        if (!faulted && !interlock_open(s)) return;
        std::string what = interlock_open(s) ? "interlock open" : "controller fault";
        if (s.fault != 0 || faulted) what += ": " + map_.fault_text(s.fault);
        throw instrument_error(label_, doing + ": " + what);
    }

    /// Polls the status until it is one of `wanted` (bounded by ramp_timeout_s of wall clock);
    /// a fault on the way throws unless `fault_ok`.
    controller_state wait_for(std::initializer_list<double> wanted, const std::string& doing,
                              const char* goal, bool fault_ok = false) {
        controller_state s;
        const bool reached = drivers::poll_until(ramp_timeout_, poll_, [&] {
            s = read_state();
            for (const double w : wanted)
                if (s.status == w) return true;
            if (!fault_ok) check_fault(s, doing);
            return false;
        });
        if (!reached)
            throw instrument_error(label_, doing + ": not " + goal + " within " +
                                               std::to_string(ramp_timeout_.count()) +
                                               " ms after the ramp (status " +
                                               std::to_string(static_cast<int>(s.status)) + ")");
        return s;
    }

    /// The bench limits as this exciter's own interlock, before anything is sent.
    void check_limits(const excitation& e) const {
        const std::string problem = drivers::limit_problem(limits_, e);
        if (!problem.empty())
            throw instrument_error(label_, "refused " + describe(e) + ": " + problem);
    }

    std::string role_, uri_, label_;
    host_services* host_;
    exciter_limits limits_;
    std::chrono::milliseconds ramp_timeout_, poll_;
    modbus::register_map map_;
    std::optional<modbus::client> client_;
    std::string identity_;
    double ramp_s_ = 1;
};

}  // namespace triaxcal::instruments

TRIAXCAL_INSTRUMENT_PLUGIN("modbus-exciter", "1.0.0", triaxcal::instruments::modbus_exciter)
