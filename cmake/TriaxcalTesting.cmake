# triaxcal_add_test(name SOURCES ... LIBRARIES ...): a GoogleTest executable registered with CTest.
function(triaxcal_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBRARIES} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    TRIAXCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TRIAXCAL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "TRIAXCAL_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
