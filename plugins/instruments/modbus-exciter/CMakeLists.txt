triaxcal_add_plugin(NAME modbus-exciter KIND instrument MANIFEST plugin.yaml
  SOURCES modbus_exciter.cpp
  LIBRARIES triaxcal_modbus triaxcal_instrument_support)
# The register maps shipped with the plugin sit beside it, where register_map: NAME finds them.
get_target_property(dir modbus-exciter TRIAXCAL_PLUGIN_DIR)
add_custom_command(TARGET modbus-exciter POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/maps ${dir}/maps)
install(DIRECTORY maps DESTINATION ${TRIAXCAL_PLUGIN_SUBDIR}/modbus-exciter)
