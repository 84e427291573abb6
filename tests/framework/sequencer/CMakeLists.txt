triaxcal_add_test(sequencer_test SOURCES plan_test.cpp limits_test.cpp console_test.cpp
                  plan_session_test.cpp LIBRARIES triaxcal_host)
