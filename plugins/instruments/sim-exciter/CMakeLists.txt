triaxcal_add_plugin(NAME sim-exciter KIND instrument MANIFEST plugin.yaml
  SOURCES sim_exciter.cpp plugin.cpp LIBRARIES triaxcal_sim)
