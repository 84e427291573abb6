# Transport code only: no instrument knowledge. Instrument plugins combine drivers.
add_subdirectory(sim)

# The protocol drivers: small shared libraries (their error types and the libmodbus and Asio
# code live in one place per process), exported and installed like triaxcal_sim.
pkg_check_modules(MODBUS REQUIRED IMPORTED_TARGET GLOBAL libmodbus)
find_package(Boost 1.74 REQUIRED COMPONENTS system)

# triaxcal_install_driver(target export_name header_dir): versioned, exported, headers installed.
function(triaxcal_install_driver target export_name header_dir)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  install(TARGETS ${target} EXPORT triaxcal-targets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${header_dir}
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/triaxcal)
endfunction()

add_subdirectory(uri)
foreach(protocol modbus scpi serial)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${protocol}/CMakeLists.txt)
    add_subdirectory(${protocol})
  endif()
endforeach()
