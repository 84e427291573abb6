// libFuzzer target: the bench loader (procedure/bench_loader.cpp, with its reference roles'
// `asset` and `certificate`) must refuse any bytes with a validation_error, never crash or throw
// anything else; a bench it accepts has its four required roles, and every certificate it read
// has a number, an issuer and a date of ten characters.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "procedure/loader.hpp"
#include "triaxcal/error.hpp"

namespace {

const std::filesystem::path source_dir = TRIAXCAL_SOURCE_DIR;

triaxcal::registry::plugin_registry& plugins() {
    static triaxcal::registry::plugin_registry r(
        triaxcal::registry::plugin_registry::default_search_path());
    return r;
}

/// The loader reads a file (relative budget: and lab: keys are relative to it): each input is
/// written beside the shipped benches' budget and lab file, in a directory of this process.
const std::string& bench_file() {
    static const std::string f = [] {
        const auto dir = std::filesystem::temp_directory_path() /
                         ("triaxcal-fuzz-bench-" + std::to_string(getpid())) / "benches";
        std::filesystem::create_directories(dir);
        std::filesystem::create_directories(dir.parent_path() / "budgets");
        std::filesystem::copy_file(source_dir / "examples/budgets/sim-bench.yaml",
                                   dir.parent_path() / "budgets/sim-bench.yaml",
                                   std::filesystem::copy_options::overwrite_existing);
        std::filesystem::copy_file(source_dir / "examples/lab.yaml", dir.parent_path() / "lab.yaml",
                                   std::filesystem::copy_options::overwrite_existing);
        return (dir / "fuzz.yaml").string();
    }();
    return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    {
        std::ofstream out(bench_file(), std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try {
        const auto b = triaxcal::procedure::load_bench(bench_file(), plugins());
        for (const char* role : {"exciter", "reference", "daq", "dut"})
            if (!b.roles.count(role)) std::abort();
        for (const auto& [role, r] : b.roles)
            if (r.certificate && (r.certificate->number.empty() || r.certificate->issued_by.empty() ||
                                  r.certificate->date.size() != 10 ||
                                  !triaxcal::procedure::is_reference_role(role)))
                std::abort();
    } catch (const triaxcal::validation_error&) {
    }
    return 0;
}
