# drivers/scpi: reply parsers, then the client against an in-process Asio SCPI server playing a
# function generator (errors queue, block transfers, silence, late answers, dropped links).
triaxcal_add_test(driver_scpi_test
  SOURCES replies_test.cpp client_test.cpp command_table_test.cpp
  LIBRARIES triaxcal_scpi)
