# drivers/support: header-only helpers the protocol-based instrument plugins share (how a fault
# names the instrument, where a plugin's data files are, a bounded poll). Header-only so that each
# plugin compiles its own copy: plugin_directory() must resolve inside the calling plugin.
add_library(triaxcal_instrument_support INTERFACE)
add_library(triaxcal::instrument_support ALIAS triaxcal_instrument_support)
target_include_directories(triaxcal_instrument_support INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(triaxcal_instrument_support INTERFACE triaxcal_sdk Boost::headers ${CMAKE_DL_LIBS})
install(TARGETS triaxcal_instrument_support EXPORT triaxcal-targets)
set_target_properties(triaxcal_instrument_support PROPERTIES EXPORT_NAME instrument_support)
install(FILES include/triaxcal/drivers/instrument_support.hpp include/triaxcal/drivers/scpi_instrument.hpp include/triaxcal/drivers/modbus_instrument.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/triaxcal/drivers)
