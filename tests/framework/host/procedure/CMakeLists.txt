triaxcal_add_test(procedure_loader_test
  SOURCES test_support.cpp yaml_check_test.cpp procedure_loader_test.cpp mounting_test.cpp
          bench_dut_test.cpp preflight_test.cpp shipped_files_test.cpp plan_size_test.cpp
          bench_references_test.cpp
  LIBRARIES triaxcal_host)
