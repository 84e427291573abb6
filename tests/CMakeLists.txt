# Tests mirror the source tree. Each subfolder adds its own test executables.
foreach(sub framework drivers loader integration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
# Plugin tests live beside their plugin: plugins/<kind>/<name>/test/ (added by the plugin's CMakeLists).
