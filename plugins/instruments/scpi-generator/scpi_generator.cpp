// scpi-generator: a function generator driving the shaker's power amplifier with a sine. The
// table acceleration is the generator's peak voltage times scale_mps2_per_v; how the model
// spells its commands is the command table. The amplifier's soft start and stop are waited on
// the bench clock, then the generator confirms with *OPC?.
#include <cmath>
#include <optional>

#include "triaxcal/drivers/instrument_support.hpp"
#include "triaxcal/drivers/scpi_instrument.hpp"
#include "triaxcal/plugin.hpp"
#include "triaxcal/scpi/client.hpp"
#include "triaxcal/scpi/command_table.hpp"
#include "triaxcal/scpi/retry.hpp"

namespace triaxcal::instruments {

class scpi_generator final : public exciter {
public:
    explicit scpi_generator(const instrument_context& c)
        : uri_(c.settings.string("uri")),
          label_(drivers::instrument_label(c.role.empty() ? "exciter" : c.role, "scpi-generator",
                                           uri_)),
          host_(c.host),
          limits_(drivers::limits_from(c.settings)),
          scale_(c.settings.number("scale_mps2_per_v")),
          ramp_s_(c.settings.number("output_ramp_s")),
          settle_timeout_(drivers::milliseconds(c.settings.number("settle_timeout_s"))),
          retries_(static_cast<int>(c.settings.number("retries"))) {
        if (!host_) throw instrument_error(label_, "needs host services (bench clock)");
        drivers::labelled(label_, "configuration", [&] {
            table_ = scpi::load_command_table(
                drivers::find_data_file(c.settings.string("model"), "models", "model").string(),
                {"frequency", "amplitude", "output_on", "output_off"});
            unit_ = table_.property("amplitude_unit", "vpp");
            if (unit_ != "vpp" && unit_ != "vpk" && unit_ != "vrms")
                throw error(table_.file + ": amplitude_unit must be vpp, vpk or vrms");
            max_amplitude_ = std::stod(table_.property("max_amplitude", "1e9"));
            client_.emplace(uri_);
        });
    }

    std::string identity() const override { return identity_; }

    void open() override {
        identity_ = with_retries("*IDN?", [&] {
            const scpi::identity id = client_->identify();
            return id.manufacturer + " " + id.model + ", serial " + id.serial + ", firmware " +
                   id.firmware + " (" + uri_ + ", model " + table_.file + ", " +
                   scpi::format_number(scale_) + " m/s^2 per V)";
        });
        send("output_off", {});
        on_ = false;
        if (table_.has("setup")) send("setup", {});
    }

    void close() noexcept override { client_->close(); }

    void start(const excitation& e) override {
        const std::string problem = drivers::limit_problem(limits_, e);
        if (!problem.empty())
            throw instrument_error(label_, "refused " + drivers::describe(e) + ": " + problem);
        const double volts_peak = e.acceleration_mps2 / scale_;
        const double amplitude = unit_ == "vpp"    ? 2 * volts_peak
                                 : unit_ == "vrms" ? volts_peak / std::sqrt(2.0)
                                                   : volts_peak;
        if (amplitude > max_amplitude_)
            throw instrument_error(label_, "refused " + drivers::describe(e) + ": needs " +
                                               scpi::format_number(amplitude) + " " + unit_ +
                                               ", above the generator's " +
                                               scpi::format_number(max_amplitude_));
        if (on_) switch_output(false);  // the amplifier stops, then starts at the new point
        send("frequency", {{"frequency_hz", e.frequency_hz}});
        send("amplitude", {{"amplitude", amplitude}});
        switch_output(true, std::max(e.ramp_s, ramp_s_));
    }

    void ramp_down() override {
        if (on_) switch_output(false);
    }

    void emergency_stop() noexcept override {
        try {
            for (const std::string& line : table_.expand("output_off")) client_->write(line);
        } catch (...) {
            // Last resort: nothing more can be done over this link.
        }
        on_ = false;
    }

private:
    template <class Op>
    auto with_retries(const std::string& doing, Op&& op) -> decltype(op()) {
        return drivers::scpi_retried(label_, *host_, retries_, doing, std::forward<Op>(op));
    }

    void send(const std::string& name, const std::map<std::string, double>& values) {
        drivers::send_scpi_command(*client_, table_, label_, *host_, retries_, name, values);
    }

    /// Output on or off, the soft ramp waited on the bench clock, then *OPC? (wall clock bound).
    void switch_output(bool on, double ramp_s = -1) {
        send(on ? "output_on" : "output_off", {});
        on_ = on;
        host_->wait(ramp_s < 0 ? ramp_s_ : ramp_s);
        if (!table_.has("complete")) return;
        for (const std::string& line : table_.expand("complete")) {
            const std::string reply =
                with_retries(line, [&] { return client_->query(line, settle_timeout_); });
            if (reply != "1" && reply != "+1")
                throw instrument_error(label_, line + ": expected 1, got \"" + reply + "\"");
        }
    }

    std::string uri_, label_;
    host_services* host_;
    exciter_limits limits_;
    double scale_, ramp_s_;
    std::chrono::milliseconds settle_timeout_;
    int retries_;
    scpi::command_table table_;
    std::string unit_;
    double max_amplitude_ = 0;
    std::optional<scpi::client> client_;
    std::string identity_;
    bool on_ = false;
};

}  // namespace triaxcal::instruments

TRIAXCAL_INSTRUMENT_PLUGIN("scpi-generator", "1.0.0", triaxcal::instruments::scpi_generator)
