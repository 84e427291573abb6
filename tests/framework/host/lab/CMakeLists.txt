# Assets, calibrations and history on both engines (the store fixture of ../store), and the
# asset CSV parser, drift fit, campaign file reader, interval policies and the traceability rule on
# their own; due dates on both engines.
triaxcal_add_test(lab_test SOURCES lab_test.cpp asset_csv_test.cpp drift_test.cpp campaign_file_test.cpp
                  intervals_test.cpp due_test.cpp traceability_test.cpp
                  LIBRARIES triaxcal_store_fixture)
