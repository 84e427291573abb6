triaxcal_add_plugin(NAME sim-vibrometer KIND instrument MANIFEST plugin.yaml
  SOURCES sim_vibrometer.cpp plugin.cpp LIBRARIES triaxcal_sim)
