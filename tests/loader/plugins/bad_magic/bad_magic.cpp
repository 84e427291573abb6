// A symbol named triaxcal_abi_descriptor whose magic is wrong (another program's plugin that
// happens to use the name).
#include "../echo_method.hpp"
#include "triaxcal/plugin.hpp"

extern "C" TRIAXCAL_API const triaxcal::abi_descriptor triaxcal_abi_descriptor;
extern "C" TRIAXCAL_API const triaxcal::abi_descriptor triaxcal_abi_descriptor{
    0x12345678u, triaxcal::abi_major, triaxcal::abi_minor, "bad-magic", "method", "1.0.0"};

namespace loader_test {
inline std::unique_ptr<triaxcal::method> make() { return std::make_unique<echo_method>(); }
}  // namespace loader_test
BOOST_DLL_ALIAS(loader_test::make, triaxcal_factory)
