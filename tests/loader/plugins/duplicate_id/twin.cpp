// Built twice (as loader_twin_a and loader_twin_b) under one id: the host must refuse the pair.
#include "../echo_method.hpp"
#include "triaxcal/plugin.hpp"

TRIAXCAL_METHOD_PLUGIN("twin", "1.0.0", loader_test::echo_method)
