# drivers/uri: connection-string syntax and the typed accessors each driver uses.
triaxcal_add_test(driver_uri_test SOURCES uri_test.cpp LIBRARIES triaxcal_uri)
