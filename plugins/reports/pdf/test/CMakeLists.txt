# The pdf plugin as the host loads it, its certificates read back with poppler-utils (pdfinfo,
# pdftotext); one test runs a procedure (host and plugins).
triaxcal_add_test(pdf_report_test SOURCES pdf_report_test.cpp
  LIBRARIES triaxcal_host triaxcal_report_support)
target_include_directories(pdf_report_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/reports/testing)
target_compile_definitions(pdf_report_test PRIVATE TRIAXCAL_EXE="$<TARGET_FILE:triaxcal>")
add_dependencies(pdf_report_test pdf triaxcal_runtime)
