# Loads the built csv plugin through the registry, as the host does.
triaxcal_add_test(csv_report_test SOURCES csv_report_test.cpp LIBRARIES triaxcal_host)
add_dependencies(csv_report_test csv)
