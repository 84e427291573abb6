// libFuzzer target: any bytes as a Lua procedure in a fresh sandbox with a small instruction
// budget and memory cap. The script may fail, but only with a triaxcal::error (a script_error);
// it must never crash, hang past its budget, leak an exception of another type, or leave the
// Lua stack unbalanced.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lua/sandbox.hpp"
#include "triaxcal/error.hpp"

namespace {

triaxcal::lua::sandbox_options fuzz_options() {
    return triaxcal::lua::sandbox_options{
        .resource_limits = {.instruction_budget = 200'000, .memory_limit = 4u << 20},
        .library_directory = std::string(TRIAXCAL_SOURCE_DIR) + "/procedures/lib",
        .print = [](const std::string&) {},
    };
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    triaxcal::lua::sandbox box(fuzz_options());
    const int depth = box.lua().stack_depth();
    try {
        box.run(text, "fuzz.lua", {});
    } catch (const triaxcal::error&) {
        // Refused or failed: the expected outcome for most inputs.
    }
    if (box.lua().stack_depth() != depth) __builtin_trap();
    return 0;
}
