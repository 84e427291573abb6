# drivers/sim: the model through its own API (table, world, DUT), and the sim instrument plugins
# driven as the host drives them (their classes compiled in; the plugin entry points are not).
triaxcal_add_test(sim_model_test
  SOURCES table_test.cpp world_test.cpp dut_model_test.cpp
  LIBRARIES triaxcal_sim)

set(sim_plugin_dir ${PROJECT_SOURCE_DIR}/plugins/instruments)
triaxcal_add_test(sim_bench_test
  SOURCES bench_test.cpp
    ${sim_plugin_dir}/sim-exciter/sim_exciter.cpp
    ${sim_plugin_dir}/sim-vibrometer/sim_vibrometer.cpp
    ${sim_plugin_dir}/sim-daq/sim_daq.cpp
    ${sim_plugin_dir}/sim-dut/sim_dut.cpp
    ${sim_plugin_dir}/sim-positioner/sim_positioner.cpp
    ${sim_plugin_dir}/operator-prompt/operator_prompt.cpp
  LIBRARIES triaxcal_sim)
target_include_directories(sim_bench_test PRIVATE
  ${sim_plugin_dir}/sim-exciter ${sim_plugin_dir}/sim-vibrometer ${sim_plugin_dir}/sim-daq
  ${sim_plugin_dir}/sim-dut ${sim_plugin_dir}/sim-positioner ${sim_plugin_dir}/operator-prompt)

# Through the host's registry and bench loader, on the built plugin libraries.
triaxcal_add_test(sim_plugin_load_test
  SOURCES plugin_load_test.cpp
  LIBRARIES triaxcal_sim triaxcal_host)
add_dependencies(sim_plugin_load_test
  sim-exciter sim-vibrometer sim-daq sim-dut sim-positioner operator-prompt)
