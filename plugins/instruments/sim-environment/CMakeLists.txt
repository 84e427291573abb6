triaxcal_add_plugin(NAME sim-environment KIND instrument MANIFEST plugin.yaml
  SOURCES sim_environment.cpp LIBRARIES triaxcal_sim)
