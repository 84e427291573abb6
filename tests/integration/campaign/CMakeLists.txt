# Campaigns through the command line on both engines: a whole campaign of three DUTs with its
# summary checked against each DUT's results.json and a failing DUT's reason; a campaign killed
# with SIGKILL mid-DUT and resumed (no duplicate calibration, the killed DUT's records kept); a
# second run or resume of a campaign that is running refused.
set(it_helpers ${CMAKE_CURRENT_SOURCE_DIR}/../procedures/run_helpers.cpp)
triaxcal_add_test(campaign_test SOURCES ${it_helpers} campaign_test.cpp
                  LIBRARIES triaxcal_host triaxcal_store_fixture nlohmann_json::nlohmann_json)
target_include_directories(campaign_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../procedures)
add_dependencies(campaign_test triaxcal_runtime triaxcal)
