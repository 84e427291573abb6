triaxcal_add_plugin(NAME analog-vibrometer KIND instrument MANIFEST plugin.yaml
  SOURCES analog_vibrometer.cpp)
