triaxcal_add_plugin(NAME sim-positioner KIND instrument MANIFEST plugin.yaml
  SOURCES sim_positioner.cpp plugin.cpp LIBRARIES triaxcal_sim)
