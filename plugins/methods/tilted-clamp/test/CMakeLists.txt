set(methods_testing ${CMAKE_CURRENT_SOURCE_DIR}/../../testing)

triaxcal_add_test(test_tilted_clamp_core SOURCES test_tilted_clamp_core.cpp
  LIBRARIES triaxcal_tilted_clamp_core GTest::gmock)
target_include_directories(test_tilted_clamp_core PRIVATE ${methods_testing})
