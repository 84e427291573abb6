# What the report plugins share (not a plugin, not part of framework/): the lab file loader
# (triaxcal-lab/1), GUM 7.2.6 rounding, the plots drawn with Cairo and Pango, and the records of
# a run's directory read back for plotting. A static library (position-independent, hidden
# visibility) linked into the dcc, html and pdf plugins, so that each plugin carries its own copy
# and the tests exercise the same code the plugins run.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg cairo-pdf cairo-png)
pkg_check_modules(PANGOCAIRO REQUIRED IMPORTED_TARGET pangocairo)

add_library(triaxcal_report_support STATIC
  lab_info.cpp gum_rounding.cpp report_text.cpp plot.cpp result_plots.cpp records.cpp
  traceability_statement.cpp)
target_include_directories(triaxcal_report_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(triaxcal_report_support
  PUBLIC triaxcal_sdk PkgConfig::CAIRO PkgConfig::PANGOCAIRO
  PRIVATE triaxcal_yaml_check yaml-cpp nlohmann_json::nlohmann_json)
set_target_properties(triaxcal_report_support PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

if(TRIAXCAL_BUILD_TESTS)
  add_subdirectory(test)
endif()
