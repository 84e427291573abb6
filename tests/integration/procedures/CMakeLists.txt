# Whole procedures on the simulated bench, through the host, the plugins and the record set.
triaxcal_add_test(procedures_test SOURCES run_helpers.cpp shipped_procedures_test.cpp
                  validation_test.cpp LIBRARIES triaxcal_host nlohmann_json::nlohmann_json)
# The plugins must be built before these tests run.
add_dependencies(procedures_test triaxcal)
foreach(p axis-by-axis tilted-clamp matrix-lsq sim-exciter sim-vibrometer sim-daq sim-dut
          sim-positioner operator-prompt json csv)
  if(TARGET ${p})
    add_dependencies(procedures_test ${p})
  endif()
endforeach()
