// An instrument that states the role and settings it was made with, so the test can check that
// the instrument_context crossed the boundary intact.
#include "triaxcal/plugin.hpp"

namespace {

class echo_instrument final : public triaxcal::instrument {
public:
    explicit echo_instrument(const triaxcal::instrument_context& c)
        : role_(c.role), serial_(c.settings.string("serial")), seed_(c.seed) {}
    std::string identity() const override {
        return "loader-test instrument as " + role_ + ", serial " + serial_ + ", seed " +
               std::to_string(seed_);
    }
    void open() override {}
    void close() noexcept override {}

private:
    std::string role_, serial_;
    unsigned long long seed_;
};

}  // namespace

TRIAXCAL_INSTRUMENT_PLUGIN("good-instrument", "1.0.0", echo_instrument)
