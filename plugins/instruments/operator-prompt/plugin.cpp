// The load boundary of operator-prompt: its ABI descriptor and factory.
#include "triaxcal/plugin.hpp"

#include "operator_prompt.hpp"

TRIAXCAL_INSTRUMENT_PLUGIN("operator-prompt", "1.0.0", triaxcal::instruments::operator_prompt)
