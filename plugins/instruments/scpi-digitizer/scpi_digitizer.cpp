// scpi-digitizer: a SCPI digitizer. In the daq role it configures the instrument, arms an
// acquisition of every channel and fetches the reference channel; in the dut role (an analog
// DUT) it fetches the DUT's three channels of that same acquisition over its own connection,
// so the two blocks share one sample clock. Waveforms come as definite-length blocks in volts.
#include <cmath>
#include <cstring>
#include <optional>
#include <sstream>

#include "triaxcal/drivers/instrument_support.hpp"
#include "triaxcal/drivers/scpi_instrument.hpp"
#include "triaxcal/plugin.hpp"
#include "triaxcal/scpi/client.hpp"
#include "triaxcal/scpi/command_table.hpp"
#include "triaxcal/scpi/retry.hpp"

namespace triaxcal::instruments {

namespace {
/// Volts per unit of an analog DUT's output unit.
double volts_per_unit(const std::string& unit) {
    if (unit == "V") return 1.0;
    if (unit == "mV") return 1e-3;
    if (unit == "uV" || unit == "\u00b5V") return 1e-6;
    throw error("analog output unit \"" + unit + "\" is not a voltage (V, mV or uV)");
}
/// daq::fetch and dut_reader::fetch differ only in their return type: each side forwards to a
/// name of its own, so one object can serve either role.
class daq_side : public daq {
public:
    daq_block fetch() override { return fetch_reference(); }
    virtual daq_block fetch_reference() = 0;
};
class dut_side : public dut_reader {
public:
    dut_block fetch() override { return fetch_dut(); }
    virtual dut_block fetch_dut() = 0;
};
}  // namespace

class scpi_digitizer final : public daq_side, public dut_side {
public:
    explicit scpi_digitizer(const instrument_context& c)
        : role_(c.role.empty() ? "daq" : c.role),
          uri_(c.settings.string("uri")),
          label_(drivers::instrument_label(role_, "scpi-digitizer", uri_)),
          host_(c.host),
          rate_(c.settings.number("sample_rate_hz")),
          range_(c.settings.number("range_v")),
          scale_(c.settings.number("reference_scale_per_v")),
          retries_(static_cast<int>(c.settings.number("retries"))) {
        if (!host_) throw instrument_error(label_, "needs host services (bench clock)");
        if (role_ == "dut") {
            if (!c.dut || c.dut->output != output_kind::analog)
                throw instrument_error(label_, "in the dut role it reads an analog DUT; DUT \"" +
                                                   (c.dut ? c.dut->id : std::string()) +
                                                   "\" is digital (use serial-mems)");
            unit_volts_ = drivers::labelled(label_, "configuration",
                                            [&] { return volts_per_unit(c.dut->unit); });
            for (const double ch : c.settings.vector("dut_channels"))
                channels_.push_back(static_cast<int>(ch));
        } else {
            channels_.push_back(static_cast<int>(c.settings.number("reference_channel")));
        }
        drivers::labelled(label_, "configuration", [&] {
            table_ = scpi::load_command_table(
                drivers::find_data_file(c.settings.string("model"), "models", "model").string(),
                {"sample_rate", "duration", "arm", "complete", "fetch"});
            format_ = table_.property("waveform_format", "float64-le");
            if (format_ != "float64-le" && format_ != "float32-le")
                throw error(table_.file + ": waveform_format must be float64-le or float32-le");
            client_.emplace(uri_);
        });
    }

    std::string identity() const override { return identity_; }

    void open() override {
        if (role_ == "dut") {  // the daq role configures; this one only reads its channels
            identity_ =
                with_retries("*IDN?", [&] { return idn(); }) + ", channels " + channel_list();
            return;
        }
        identity_ = with_retries("*IDN?", [&] { return idn(); }) + ", channel " + channel_list() +
                    " at " + scpi::format_number(scale_) + " reference units per V";
        for (const char* name : {"setup", "sample_rate", "range"})
            if (table_.has(name)) send(name, {{"sample_rate_hz", rate_}, {"range_v", range_}});
    }

    void close() noexcept override { client_->close(); }

    double sample_rate_hz() const override { return rate_; }

    void arm(double duration_s) override {
        if (!(duration_s > 0)) throw instrument_error(label_, "arm: duration must be positive");
        duration_ = duration_s;
        t0_ = host_->now();
        armed_ = true;
        if (role_ == "dut") return;  // the daq role's INIT acquires every channel
        send("duration", {{"duration_s", duration_s}});
        send("arm", {});
    }

    daq_block fetch_reference() override {
        const std::vector<double> volts = take(channels_.front());
        daq_block b;
        b.t = times(volts.size());
        b.ref.resize(volts.size());
        for (std::size_t k = 0; k < volts.size(); ++k) b.ref[k] = volts[k] * scale_;
        return b;
    }

    dut_block fetch_dut() override {
        dut_block b;
        b.synchronized = true;
        for (int i = 0; i < 3; ++i) {
            std::vector<double> v = take(channels_[static_cast<std::size_t>(i)], i > 0);
            for (double& x : v) x /= unit_volts_;
            b.xyz[static_cast<std::size_t>(i)] = std::move(v);
        }
        b.t = times(b.xyz[0].size());
        return b;
    }

private:
    std::string idn() {
        const scpi::identity id = client_->identify();
        return id.manufacturer + " " + id.model + ", serial " + id.serial + ", firmware " +
               id.firmware + " (" + uri_ + ", model " + table_.file + ")";
    }

    std::string channel_list() const {
        std::string s;
        for (const int c : channels_) s += (s.empty() ? "" : ",") + std::to_string(c);
        return s;
    }

    template <class Op>
    auto with_retries(const std::string& doing, Op&& op) -> decltype(op()) {
        return drivers::scpi_retried(label_, *host_, retries_, doing, std::forward<Op>(op));
    }

    /// Sends the lines of command `name`, each checked with SYST:ERR?.
    void send(const std::string& name, const std::map<std::string, double>& values) {
        drivers::send_scpi_command(*client_, table_, label_, *host_, retries_, name, values);
    }

    /// Waits for the acquisition (complete) and fetches `channel` in volts; `again`: the
    /// acquisition is known complete already.
    std::vector<double> take(int channel, bool again = false) {
        if (!armed_ && !again) throw instrument_error(label_, "fetch() without arm()");
        armed_ = false;
        if (!again) {
            for (const std::string& line : table_.expand("complete")) {
                const std::string reply = with_retries(line, [&] { return client_->query(line); });
                if (reply != "1" && reply != "+1")
                    throw instrument_error(label_, line + ": expected 1, got \"" + reply + "\"");
            }
        }
        const std::string line = table_.expand("fetch", {{"channel", channel}}).front();
        const std::vector<std::uint8_t> bytes =
            with_retries(line, [&] { return client_->query_block(line); });
        const std::size_t width = format_ == "float32-le" ? 4 : 8;
        if (bytes.size() % width != 0)
            throw instrument_error(label_, line + ": a block of " + std::to_string(bytes.size()) +
                                               " bytes is not a whole number of samples");
        std::vector<double> v(bytes.size() / width);
        for (std::size_t k = 0; k < v.size(); ++k) {
            std::uint64_t u = 0;
            for (std::size_t b = 0; b < width; ++b)
                u |= std::uint64_t(bytes[k * width + b]) << (8 * b);
            if (width == 8) {
                std::memcpy(&v[k], &u, 8);
            } else {
                const auto u32 = static_cast<std::uint32_t>(u);
                float f = 0;
                std::memcpy(&f, &u32, 4);
                v[k] = f;
            }
        }
        const auto expected = static_cast<std::size_t>(std::llround(duration_ * rate_));
        if (v.size() != expected)
            throw instrument_error(label_, line + ": " + std::to_string(v.size()) +
                                               " samples, expected " + std::to_string(expected) +
                                               " (" + scpi::format_number(duration_) + " s at " +
                                               scpi::format_number(rate_) + " Hz)");
        return v;
    }

    /// t_k = t0 + k/rate on the bench clock: the DAQ's time base, identical in both roles.
    std::vector<double> times(std::size_t n) const {
        std::vector<double> t(n);
        for (std::size_t k = 0; k < n; ++k) t[k] = t0_ + static_cast<double>(k) / rate_;
        return t;
    }

    std::string role_, uri_, label_;
    host_services* host_;
    double rate_, range_, scale_;
    int retries_;
    double unit_volts_ = 1;
    std::vector<int> channels_;
    scpi::command_table table_;
    std::string format_;
    std::optional<scpi::client> client_;
    std::string identity_;
    double duration_ = 0, t0_ = 0;
    bool armed_ = false;
};

}  // namespace triaxcal::instruments

TRIAXCAL_INSTRUMENT_PLUGIN("scpi-digitizer", "1.0.0", triaxcal::instruments::scpi_digitizer)
