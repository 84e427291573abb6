// The load boundary of sim-positioner: its ABI descriptor and factory.
#include "triaxcal/plugin.hpp"

#include "sim_positioner.hpp"

TRIAXCAL_INSTRUMENT_PLUGIN("sim-positioner", "1.0.0", triaxcal::instruments::sim_positioner)
