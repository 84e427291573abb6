// A factory alias without the ABI descriptor: not recognisable as a triaxcal plugin.
#include "../echo_method.hpp"
#include "triaxcal/plugin.hpp"

namespace loader_test {
inline std::unique_ptr<triaxcal::method> make() { return std::make_unique<echo_method>(); }
}  // namespace loader_test
BOOST_DLL_ALIAS(loader_test::make, triaxcal_factory)
