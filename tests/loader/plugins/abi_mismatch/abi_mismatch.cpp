// The descriptor written by hand instead of TRIAXCAL_METHOD_PLUGIN, as a library built against a
// future SDK (ABI 99.0) would carry it. The host must refuse it before calling the factory.
#include "../echo_method.hpp"
#include "triaxcal/plugin.hpp"

extern "C" TRIAXCAL_API const triaxcal::abi_descriptor triaxcal_abi_descriptor;
extern "C" TRIAXCAL_API const triaxcal::abi_descriptor triaxcal_abi_descriptor{
    triaxcal::abi_magic, 99, 0, "abi-mismatch", "method", "1.0.0"};

namespace loader_test {
inline std::unique_ptr<triaxcal::method> make() { return std::make_unique<echo_method>(); }
}  // namespace loader_test
BOOST_DLL_ALIAS(loader_test::make, triaxcal_factory)
