triaxcal_add_plugin(NAME sim-daq KIND instrument MANIFEST plugin.yaml
  SOURCES sim_daq.cpp plugin.cpp LIBRARIES triaxcal_sim)
