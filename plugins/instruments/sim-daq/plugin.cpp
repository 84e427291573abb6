// The load boundary of sim-daq: its ABI descriptor and factory.
#include "triaxcal/plugin.hpp"

#include "sim_daq.hpp"

TRIAXCAL_INSTRUMENT_PLUGIN("sim-daq", "1.0.0", triaxcal::instruments::sim_daq)
