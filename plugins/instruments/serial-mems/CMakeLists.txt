triaxcal_add_plugin(NAME serial-mems KIND instrument MANIFEST plugin.yaml
  SOURCES serial_mems.cpp
  LIBRARIES triaxcal_serial triaxcal_instrument_support)
if(TRIAXCAL_BUILD_TESTS)
  add_subdirectory(test)
endif()
