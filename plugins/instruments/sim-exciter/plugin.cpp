// The load boundary of sim-exciter: its ABI descriptor and factory.
#include "triaxcal/plugin.hpp"

#include "sim_exciter.hpp"

TRIAXCAL_INSTRUMENT_PLUGIN("sim-exciter", "1.0.0", triaxcal::instruments::sim_exciter)
