# A positioner for real benches: no simulated world, so no triaxcal_sim.
triaxcal_add_plugin(NAME operator-prompt KIND instrument MANIFEST plugin.yaml
  SOURCES operator_prompt.cpp plugin.cpp)
