# drivers/sim: the model through its own API (table, world, DUT), and the sim instrument plugins
# driven as the host drives them (their classes compiled in; the plugin entry points are not).
triaxcal_add_test(sim_model_test
  SOURCES table_test.cpp world_test.cpp dut_model_test.cpp
  LIBRARIES triaxcal_sim)
