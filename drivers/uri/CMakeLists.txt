# drivers/uri: connection strings (scheme://host:port/path?key=value) shared by every protocol
# driver; each driver checks its own scheme and keys through the typed accessors.
add_library(triaxcal_uri SHARED src/uri.cpp)
add_library(triaxcal::uri ALIAS triaxcal_uri)
target_include_directories(triaxcal_uri PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(triaxcal_uri PUBLIC triaxcal_sdk)
triaxcal_install_driver(triaxcal_uri uri include/triaxcal/drivers)
