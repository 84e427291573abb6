# csv report: results.csv, the estimates of results.json as rows (docs/results-format.md).
triaxcal_add_plugin(NAME csv KIND report MANIFEST plugin.yaml SOURCES csv_report.cpp)

if(TRIAXCAL_BUILD_TESTS)
  add_subdirectory(test)
endif()
