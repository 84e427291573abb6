// Built as "library-id" while its manifest says "manifest-id" (a copied plugin folder whose
// source was not updated, say).
#include "../echo_method.hpp"
#include "triaxcal/plugin.hpp"

TRIAXCAL_METHOD_PLUGIN("library-id", "1.0.0", loader_test::echo_method)
