# The html plugin as the host loads it (registry, manifest, ABI), its pages rendered in headless
# Chromium (Debian chromium) and read back; one test runs a procedure (host and plugins).
triaxcal_add_test(html_report_test SOURCES html_report_test.cpp
  LIBRARIES triaxcal_host triaxcal_report_support)
target_include_directories(html_report_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/plugins/reports/testing)
target_compile_definitions(html_report_test PRIVATE TRIAXCAL_EXE="$<TARGET_FILE:triaxcal>")
add_dependencies(html_report_test html triaxcal_runtime)
