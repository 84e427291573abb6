# drivers/serial: DUT streams over a serial port (Boost.Asio serial_port, deadlines on every
# read and write), the CSV and framed decoders as pure byte-stream parsers, the frame encoder
# and a pseudo-terminal for emulators and tests.
add_library(triaxcal_serial SHARED
  src/decoders.cpp
  src/errors.cpp
  src/frame.cpp
  src/options.cpp
  src/port.cpp
  src/pseudo_terminal.cpp)
add_library(triaxcal::serial ALIAS triaxcal_serial)
target_include_directories(triaxcal_serial PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(triaxcal_serial PUBLIC triaxcal_sdk triaxcal_uri PRIVATE Boost::headers Threads::Threads)
triaxcal_install_driver(triaxcal_serial serial include/triaxcal/serial)
