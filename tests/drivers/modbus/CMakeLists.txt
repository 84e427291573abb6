# drivers/modbus: pure helpers and URI options, then the client against the in-process
# libmodbus TCP server (loopback, port picked by the system) with injected faults.
triaxcal_add_test(driver_modbus_test
  SOURCES words_options_test.cpp client_test.cpp register_map_test.cpp
  LIBRARIES triaxcal_modbus)

# Peer test: the driver against a Modbus TCP server from the npm package modbus-serial, so the
# client is not only tested against libmodbus. The pinned packages (peer/package-lock.json) are
# installed into the build tree by a fixture, once; it fails when npm or the registry cannot be
# reached rather than skipping.
find_program(TRIAXCAL_NODE node)
find_program(TRIAXCAL_NPM npm)
set(peer_dir ${CMAKE_CURRENT_BINARY_DIR}/peer)
foreach(file package.json package-lock.json server.js)
  configure_file(peer/${file} ${peer_dir}/${file} COPYONLY)
endforeach()
add_executable(driver_modbus_peer_client peer/peer_client.cpp)
target_link_libraries(driver_modbus_peer_client PRIVATE triaxcal_modbus)
add_test(NAME driver_modbus_peer_npm_install
  COMMAND ${CMAKE_COMMAND} -DNPM=${TRIAXCAL_NPM} -DDIR=${peer_dir} -P ${CMAKE_CURRENT_SOURCE_DIR}/peer/npm_install.cmake)
set_tests_properties(driver_modbus_peer_npm_install PROPERTIES FIXTURES_SETUP modbus_peer_npm TIMEOUT 320)
add_test(NAME driver_modbus_peer COMMAND driver_modbus_peer_client ${TRIAXCAL_NODE} ${peer_dir}/server.js)
set_tests_properties(driver_modbus_peer PROPERTIES FIXTURES_REQUIRED modbus_peer_npm TIMEOUT 60)
