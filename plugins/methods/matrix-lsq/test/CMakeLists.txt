set(methods_testing ${CMAKE_CURRENT_SOURCE_DIR}/../../testing)

triaxcal_add_test(test_matrix_lsq_core SOURCES test_matrix_lsq_core.cpp
  LIBRARIES triaxcal_matrix_lsq_core GTest::gmock)
target_include_directories(test_matrix_lsq_core PRIVATE ${methods_testing})

triaxcal_add_test(test_method_support SOURCES test_method_support.cpp
  LIBRARIES triaxcal_sdk GTest::gmock)
