// The load boundary of operator-prompt: its ABI descriptor and factory.
#include "operator_prompt.hpp"
#include "triaxcal/plugin.hpp"

TRIAXCAL_INSTRUMENT_PLUGIN("operator-prompt", "1.0.0", triaxcal::instruments::operator_prompt)
