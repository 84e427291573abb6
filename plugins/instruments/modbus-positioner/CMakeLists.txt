triaxcal_add_plugin(NAME modbus-positioner KIND instrument MANIFEST plugin.yaml
  SOURCES modbus_positioner.cpp
  LIBRARIES triaxcal_modbus triaxcal_instrument_support)
get_target_property(dir modbus-positioner TRIAXCAL_PLUGIN_DIR)
add_custom_command(TARGET modbus-positioner POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/maps ${dir}/maps)
install(DIRECTORY maps DESTINATION ${TRIAXCAL_PLUGIN_SUBDIR}/modbus-positioner)
