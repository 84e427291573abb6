set(methods_testing ${CMAKE_CURRENT_SOURCE_DIR}/../../testing)

triaxcal_add_test(test_axis_by_axis_core SOURCES test_axis_by_axis_core.cpp
  LIBRARIES triaxcal_axis_by_axis_core GTest::gmock)
target_include_directories(test_axis_by_axis_core PRIVATE ${methods_testing})
