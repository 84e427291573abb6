# The lab store through the command line: a run recording its calibration, db record, history,
# asset import, two benches (processes) recording into one store at once, on SQLite and on a
# PostgreSQL cluster the test starts itself (tests/framework/host/store/store_fixture).
set(it_helpers ${CMAKE_CURRENT_SOURCE_DIR}/../procedures/run_helpers.cpp)
triaxcal_add_test(lab_store_test SOURCES ${it_helpers} lab_store_test.cpp traceability_guard_test.cpp
                  LIBRARIES triaxcal_host triaxcal_store_fixture nlohmann_json::nlohmann_json)
target_include_directories(lab_store_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../procedures)
add_dependencies(lab_store_test triaxcal_runtime triaxcal)
target_compile_definitions(lab_store_test PRIVATE TRIAXCAL_DCC_SCHEMA_DIR="${TRIAXCAL_DCC_SCHEMA_DIR}")
