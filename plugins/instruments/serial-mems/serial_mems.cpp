// serial-mems: a digital MEMS sensor streaming samples on its own clock over a serial link (the
// unsynchronised case: its block carries the sensor's time stamps). At arm() the backlog is
// dropped; fetch() takes the duration's worth of samples as they arrive. Frames lost on the way
// (sequence gaps: CRC refusals, overruns) and a tail that never came count as dropped: reported
// as a warning, and the acquisition fails above max_dropped_percent.
#include <cmath>
#include <optional>
#include <sstream>

#include "triaxcal/drivers/instrument_support.hpp"
#include "triaxcal/plugin.hpp"
#include "triaxcal/serial/port.hpp"

namespace triaxcal::instruments {

class serial_mems final : public dut_reader {
public:
    explicit serial_mems(const instrument_context& c)
        : uri_(c.settings.string("uri")),
          label_(drivers::instrument_label(c.role.empty() ? "dut" : c.role, "serial-mems", uri_)),
          host_(c.host),
          max_dropped_percent_(c.settings.number("max_dropped_percent")) {
        if (!host_) throw instrument_error(label_, "needs host services (bench clock, log)");
        if (c.dut) dut_ = *c.dut;
        rate_ = c.settings.number("sample_rate_hz");
        if (rate_ <= 0 && dut_) rate_ = dut_->sample_rate_hz;
        if (!(rate_ > 0))
            throw instrument_error(label_,
                                   "no sample rate: set sample_rate_hz or the DUT file's "
                                   "sample_rate_hz");
        drivers::labelled(label_, "configuration", [&] { stream_.emplace(uri_); });
    }

    std::string identity() const override {
        std::ostringstream o;
        o << "digital MEMS stream";
        if (dut_) o << " of " << dut_->id << " (" << dut_->model << ")";
        o << ", own clock at " << rate_ << " Hz, "
          << (stream_->settings().format == serial::stream_format::framed ? "framed with CRC-16"
                                                                          : "CSV lines")
          << " on " << uri_;
        return o.str();
    }

    void open() override {
        if (dut_ && dut_->output != output_kind::digital)
            throw instrument_error(label_, "DUT \"" + dut_->id +
                                               "\" has an analog output: read it through the "
                                               "digitizer (scpi-digitizer in the dut role)");
        drivers::labelled(label_, "open", [&] { stream_->open(); });
    }

    void close() noexcept override {
        if (stream_->is_open()) {
            const serial::stream_statistics s = stream_->statistics();
            host_->log_info(label_ + ": " + std::to_string(s.frames) + " frames, " +
                            std::to_string(s.lost_frames) + " lost, " +
                            std::to_string(s.crc_errors) + " CRC errors over the run");
        }
        stream_->close();
    }

    void arm(double duration_s) override {
        if (!(duration_s > 0)) throw instrument_error(label_, "arm: duration must be positive");
        if (!stream_->is_open()) throw instrument_error(label_, "arm() before open()");
        stream_->discard();
        lost_at_arm_ = stream_->statistics().lost_frames;
        expected_ = static_cast<std::size_t>(std::llround(duration_s * rate_));
        armed_ = true;
    }

    dut_block fetch() override {
        if (!armed_) throw instrument_error(label_, "fetch() without arm()");
        armed_ = false;
        const auto stall = stream_->settings().timeout;
        std::vector<serial::stream_sample> samples;
        samples.reserve(expected_);
        // Until every frame of the duration has come or been seen lost; a pause longer than the
        // port's timeout ends the wait (the tail is then counted as dropped).
        while (samples.size() + lost() < expected_) {
            const auto got =
                drivers::labelled(label_, "fetch", [&] { return stream_->poll(stall); });
            if (got.empty()) break;
            samples.insert(samples.end(), got.begin(), got.end());
        }
        if (samples.empty())
            throw instrument_error(label_, "fetch: no samples within " +
                                               std::to_string(stall.count()) + " ms of " +
                                               std::to_string(expected_) + " expected");
        if (samples.size() > expected_) samples.resize(expected_);
        const std::size_t dropped = expected_ - samples.size();
        if (dropped > 0) {
            const double percent =
                100.0 * static_cast<double>(dropped) / static_cast<double>(expected_);
            std::ostringstream o;
            o << dropped << " of " << expected_ << " frames dropped (" << percent << " %; "
              << lost() << " seen lost in the stream, " << stream_->statistics().crc_errors
              << " CRC errors so far)";
            if (percent > max_dropped_percent_)
                throw instrument_error(label_, "fetch: " + o.str() +
                                                   ", above max_dropped_percent = " +
                                                   std::to_string(max_dropped_percent_));
            host_->log_warning(label_ + ": " + o.str());
        }
        dut_block b;
        b.synchronized = false;
        b.t.reserve(samples.size());
        for (auto& axis : b.xyz) axis.reserve(samples.size());
        for (const auto& s : samples) {
            b.t.push_back(s.t);
            for (int i = 0; i < 3; ++i)
                b.xyz[static_cast<std::size_t>(i)].push_back(s.xyz[static_cast<std::size_t>(i)]);
        }
        return b;
    }

private:
    std::size_t lost() const {
        return static_cast<std::size_t>(stream_->statistics().lost_frames - lost_at_arm_);
    }

    std::string uri_, label_;
    host_services* host_;
    double max_dropped_percent_;
    std::optional<dut_description> dut_;
    double rate_ = 0;
    std::optional<serial::sample_stream> stream_;
    std::uint64_t lost_at_arm_ = 0;
    std::size_t expected_ = 0;
    bool armed_ = false;
};

}  // namespace triaxcal::instruments

TRIAXCAL_INSTRUMENT_PLUGIN("serial-mems", "1.0.0", triaxcal::instruments::serial_mems)
