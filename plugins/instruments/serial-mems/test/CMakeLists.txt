# Loads the built serial-mems plugin through the registry, as the host does, and feeds it frames
# through a pseudo-terminal.
triaxcal_add_test(serial_mems_test SOURCES serial_mems_test.cpp
  LIBRARIES triaxcal_host triaxcal_serial)
add_dependencies(serial_mems_test serial-mems)
