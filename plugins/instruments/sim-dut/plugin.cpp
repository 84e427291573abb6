// The load boundary of sim-dut: its ABI descriptor and factory.
#include "triaxcal/plugin.hpp"

#include "sim_dut.hpp"

TRIAXCAL_INSTRUMENT_PLUGIN("sim-dut", "1.0.0", triaxcal::instruments::sim_dut)
