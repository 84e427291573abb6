# drivers/modbus: pure helpers and URI options, then the client against the in-process
# libmodbus TCP server (loopback, port picked by the system) with injected faults.
triaxcal_add_test(driver_modbus_test
  SOURCES words_options_test.cpp client_test.cpp
  LIBRARIES triaxcal_modbus)
