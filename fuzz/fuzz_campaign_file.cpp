// libFuzzer target: any bytes as a campaign file (triaxcal-campaign/1, docs/campaigns.md). The
// reader may refuse them, but only with a triaxcal::error (a validation_error listing what is
// wrong); it must never crash, hang or let another exception out.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "lab/campaign_file.hpp"
#include "triaxcal/error.hpp"

namespace {

const std::filesystem::path source_dir = TRIAXCAL_SOURCE_DIR;

/// The manifests of the source tree's plugins (read once; no library is loaded).
const triaxcal::registry::plugin_registry& plugins() {
    static const triaxcal::registry::plugin_registry registry({source_dir / "plugins"});
    return registry;
}

/// Named as if it were a shipped campaign, so that the seeds' relative paths resolve.
const std::string campaign_file = (source_dir / "examples/campaigns/fuzz.yaml").string();

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        (void)triaxcal::lab::parse_campaign(text, campaign_file, plugins());
    } catch (const triaxcal::error&) {
        // Refused: the expected outcome for most inputs.
    }
    return 0;
}
