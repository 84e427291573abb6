# The SDK's core (framework/src/core): method-author helpers.
triaxcal_add_test(test_method_support SOURCES test_method_support.cpp LIBRARIES triaxcal_sdk GTest::gmock)
