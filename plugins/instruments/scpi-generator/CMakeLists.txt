triaxcal_add_plugin(NAME scpi-generator KIND instrument MANIFEST plugin.yaml
  SOURCES scpi_generator.cpp
  LIBRARIES triaxcal_scpi triaxcal_instrument_support)
get_target_property(dir scpi-generator TRIAXCAL_PLUGIN_DIR)
add_custom_command(TARGET scpi-generator POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/models ${dir}/models)
install(DIRECTORY models DESTINATION ${TRIAXCAL_PLUGIN_SUBDIR}/scpi-generator)
