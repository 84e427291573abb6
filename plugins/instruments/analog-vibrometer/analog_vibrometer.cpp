// analog-vibrometer: the reference transducer of a bench whose vibrometer decoder has an analog
// output wired to the DAQ. It has no link to talk over: what it does is state the reference's
// quantity, unit and scale, and its make and serial for the record set. The DAQ plugin turns
// the volts into the reference unit with the same scale.
#include <sstream>

#include "triaxcal/plugin.hpp"

namespace triaxcal::instruments {

class analog_vibrometer final : public reference_sensor {
public:
    explicit analog_vibrometer(const instrument_context& c)
        : velocity_(c.settings.string("quantity") == "velocity"),
          scale_(c.settings.number("scale_per_v")),
          model_(c.settings.string("model")),
          serial_(c.settings.string("serial")) {}

    std::string identity() const override {
        std::ostringstream o;
        o << model_;
        if (!serial_.empty()) o << ", serial " << serial_;
        o << ", analog " << (velocity_ ? "velocity" : "acceleration") << " output " << scale_ << ' '
          << unit() << " per V";
        return o.str();
    }
    void open() override {}
    void close() noexcept override {}
    reference_quantity quantity() const override {
        return velocity_ ? reference_quantity::velocity : reference_quantity::acceleration;
    }
    std::string unit() const override { return velocity_ ? "m/s" : "m/s^2"; }

private:
    bool velocity_;
    double scale_;
    std::string model_, serial_;
};

}  // namespace triaxcal::instruments

TRIAXCAL_INSTRUMENT_PLUGIN("analog-vibrometer", "1.0.0", triaxcal::instruments::analog_vibrometer)
