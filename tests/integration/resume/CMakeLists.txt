# triaxcal run --resume: an interrupted run finished from its record set.
set(it_helpers ${CMAKE_CURRENT_SOURCE_DIR}/../procedures/run_helpers.cpp)
triaxcal_add_test(resume_test SOURCES ${it_helpers} resume_test.cpp
                  LIBRARIES triaxcal_host nlohmann_json::nlohmann_json)
target_include_directories(resume_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../procedures)
add_dependencies(resume_test triaxcal_runtime)
