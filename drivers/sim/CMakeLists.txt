# drivers/sim: the simulated bench's physical model (see README.md). A plain C++ library with no
# plugin API: the sim instrument plugins serve it, and so can a protocol emulator. Shared, so
# that every plugin of one process sees the one registry of worlds inside it.
add_library(triaxcal_sim SHARED
  src/daq_model.cpp
  src/dut_model.cpp
  src/environment_model.cpp
  src/random.cpp
  src/table.cpp
  src/world.cpp)
add_library(triaxcal::sim ALIAS triaxcal_sim)
target_include_directories(triaxcal_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(triaxcal_sim PUBLIC triaxcal_sdk)
set_target_properties(triaxcal_sim PROPERTIES EXPORT_NAME sim
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS triaxcal_sim EXPORT triaxcal-targets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/triaxcal/sim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/triaxcal)
