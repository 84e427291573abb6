# triaxcal_add_plugin(NAME <target> KIND method|instrument|report MANIFEST plugin.yaml
#                     SOURCES a.cpp ... [LIBRARIES lib ...])
#
# Builds a plugin library with hidden visibility, links it to the SDK, and places it with its
# manifest in <build>/lib/triaxcal/plugins/<NAME>/ (the same layout as the install tree, where
# the host looks). Works in-tree and out of tree (after find_package(triaxcal)).
function(triaxcal_add_plugin)
  cmake_parse_arguments(P "NO_INSTALL" "NAME;KIND;MANIFEST" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT P_NAME OR NOT P_KIND OR NOT P_MANIFEST OR NOT P_SOURCES)
    message(FATAL_ERROR "triaxcal_add_plugin: NAME, KIND, MANIFEST and SOURCES are required")
  endif()
  if(NOT P_KIND MATCHES "^(method|instrument|report)$")
    message(FATAL_ERROR "triaxcal_add_plugin(${P_NAME}): KIND must be method, instrument or report")
  endif()
  if(NOT DEFINED TRIAXCAL_PLUGIN_SUBDIR)
    set(TRIAXCAL_PLUGIN_SUBDIR lib/triaxcal/plugins)
  endif()
  if(NOT DEFINED TRIAXCAL_PLUGIN_OUTPUT_ROOT)
    set(TRIAXCAL_PLUGIN_OUTPUT_ROOT ${CMAKE_BINARY_DIR}/${TRIAXCAL_PLUGIN_SUBDIR})
  endif()
  set(out ${TRIAXCAL_PLUGIN_OUTPUT_ROOT}/${P_NAME})
  add_library(${P_NAME} MODULE ${P_SOURCES})
  if(TARGET triaxcal::sdk)
    target_link_libraries(${P_NAME} PRIVATE triaxcal::sdk ${P_LIBRARIES})
  else()
    target_link_libraries(${P_NAME} PRIVATE triaxcal_sdk ${P_LIBRARIES})
  endif()
  string(REPLACE "-" "_" libname "triaxcal_${P_NAME}")
  set_target_properties(${P_NAME} PROPERTIES
    OUTPUT_NAME ${libname}
    LIBRARY_OUTPUT_DIRECTORY ${out}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    BUILD_RPATH "$ORIGIN/../../..;${CMAKE_BINARY_DIR}/lib"
    INSTALL_RPATH "$ORIGIN/../../..")
  get_filename_component(manifest_abs ${P_MANIFEST} ABSOLUTE)
  add_custom_command(TARGET ${P_NAME} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${manifest_abs} ${out}/plugin.yaml
    COMMENT "triaxcal plugin ${P_NAME}: manifest")
  set_property(TARGET ${P_NAME} PROPERTY TRIAXCAL_PLUGIN_DIR ${out})
  if(NOT P_NO_INSTALL)
    set_property(GLOBAL APPEND PROPERTY TRIAXCAL_INSTALLED_PLUGINS ${P_NAME})
    install(TARGETS ${P_NAME} LIBRARY DESTINATION ${TRIAXCAL_PLUGIN_SUBDIR}/${P_NAME})
    install(FILES ${manifest_abs} DESTINATION ${TRIAXCAL_PLUGIN_SUBDIR}/${P_NAME} RENAME plugin.yaml)
  endif()
endfunction()
