# Listing plugins and validating a procedure read manifests only: no plugin library is mapped.
# Its own executable, so no other test has loaded a plugin into the process before.
triaxcal_add_test(manifests_only_test SOURCES manifests_only_test.cpp LIBRARIES triaxcal_host)
foreach(p axis-by-axis tilted-clamp matrix-lsq sim-exciter sim-vibrometer sim-daq sim-dut
          sim-positioner operator-prompt json csv)
  if(TARGET ${p})
    add_dependencies(manifests_only_test ${p})
  endif()
endforeach()
