triaxcal_add_plugin(NAME modbus-environment KIND instrument MANIFEST plugin.yaml
  SOURCES modbus_environment.cpp
  LIBRARIES triaxcal_modbus triaxcal_instrument_support)
get_target_property(dir modbus-environment TRIAXCAL_PLUGIN_DIR)
add_custom_command(TARGET modbus-environment POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/maps ${dir}/maps)
install(DIRECTORY maps DESTINATION ${TRIAXCAL_PLUGIN_SUBDIR}/modbus-environment)
