// An instrument whose constructor fails, as a real one does when its device is absent. The
// exception crosses the boundary and must come back as a plugin_error keeping the message.
#include <stdexcept>

#include "triaxcal/plugin.hpp"

namespace {

class absent_device final : public triaxcal::instrument {
public:
    explicit absent_device(const triaxcal::instrument_context& c) {
        throw std::runtime_error("no device answers on " + c.settings.string_or("port", "/dev/null"));
    }
    std::string identity() const override { return "absent"; }
    void open() override {}
    void close() noexcept override {}
};

}  // namespace

TRIAXCAL_INSTRUMENT_PLUGIN("throwing-factory", "1.0.0", absent_device)
