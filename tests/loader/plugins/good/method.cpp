#include "../echo_method.hpp"
#include "triaxcal/plugin.hpp"

TRIAXCAL_METHOD_PLUGIN("good-method", "2.3.4", loader_test::echo_method)
