# json report: results.json, format triaxcal-results/1 (docs/results-format.md).
triaxcal_add_plugin(NAME json KIND report MANIFEST plugin.yaml
  SOURCES json_report.cpp
  LIBRARIES nlohmann_json::nlohmann_json)

if(TRIAXCAL_BUILD_TESTS)
  add_subdirectory(test)
endif()
