// A method library behind a report manifest: calling its factory as a report factory would be
// undefined behaviour, so the host must refuse it from the descriptor alone.
#include "../echo_method.hpp"
#include "triaxcal/plugin.hpp"

TRIAXCAL_METHOD_PLUGIN("kind-mismatch", "1.0.0", loader_test::echo_method)
