triaxcal_add_plugin(NAME sim-dut KIND instrument MANIFEST plugin.yaml
  SOURCES sim_dut.cpp plugin.cpp LIBRARIES triaxcal_sim)
