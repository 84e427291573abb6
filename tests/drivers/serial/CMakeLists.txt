# drivers/serial: the frame format and both decoders on exact byte streams, then the Asio port
# reader end to end over a pseudo-terminal.
triaxcal_add_test(driver_serial_test
  SOURCES frame_test.cpp csv_test.cpp pty_test.cpp
  LIBRARIES triaxcal_serial)
