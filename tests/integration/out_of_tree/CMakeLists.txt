# The SDK as a plugin author outside this repository sees it: install this build to a temporary
# prefix, build examples/plugins/single-axis against it with find_package(triaxcal), and run the
# installed host with the example plugin on TRIAXCAL_PLUGIN_PATH.
find_program(TRIAXCAL_NINJA NAMES ninja ninja-build)
add_test(NAME out_of_tree_plugin
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_COMMAND} ${TRIAXCAL_NINJA})
set_tests_properties(out_of_tree_plugin PROPERTIES TIMEOUT 900 LABELS integration)
