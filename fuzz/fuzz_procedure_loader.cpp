// libFuzzer target: any bytes as a YAML procedure. The loader may refuse them, but only with a
// triaxcal::error (a validation_error listing what is wrong); it must never crash, hang or let
// another exception out. Procedures that load are also run through the bench-limit preflight.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "procedure/loader.hpp"
#include "triaxcal/error.hpp"

namespace {

const std::filesystem::path source_dir = TRIAXCAL_SOURCE_DIR;

/// The manifests of the source tree's plugins (read once; no library is loaded).
const triaxcal::registry::plugin_registry& plugins() {
    static const triaxcal::registry::plugin_registry registry({source_dir / "plugins"});
    return registry;
}

const triaxcal::procedure::bench_description& sim_bench() {
    static const triaxcal::procedure::bench_description bench = triaxcal::procedure::load_bench(
        (source_dir / "examples/benches/sim.yaml").string(), plugins());
    return bench;
}

/// Named as if it were a shipped procedure, so that the seeds' relative bench and DUT paths
/// resolve and their inputs get past the file checks to the preflight.
const std::string procedure_file = (source_dir / "procedures/fuzz.yaml").string();

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    sim_bench();  // a broken tree fails here, at once, rather than as a finding
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const auto p = triaxcal::procedure::load_procedure_text(text, procedure_file, plugins());
        std::vector<triaxcal::diagnostic> diags;
        triaxcal::procedure::preflight(p, sim_bench(), diags);
    } catch (const triaxcal::error&) {
        // Refused: the expected outcome for most inputs.
    }
    return 0;
}
