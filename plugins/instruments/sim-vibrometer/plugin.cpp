// The load boundary of sim-vibrometer: its ABI descriptor and factory.
#include "triaxcal/plugin.hpp"

#include "sim_vibrometer.hpp"

TRIAXCAL_INSTRUMENT_PLUGIN("sim-vibrometer", "1.0.0", triaxcal::instruments::sim_vibrometer)
