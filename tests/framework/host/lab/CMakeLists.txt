# Assets, calibrations and history on both engines (the store fixture of ../store), and the
# asset CSV parser and drift fit on their own.
triaxcal_add_test(lab_test SOURCES lab_test.cpp asset_csv_test.cpp drift_test.cpp traceability_test.cpp
                  LIBRARIES triaxcal_store_fixture)
