hc_fuzz_target(fuzz_csv_import SOURCE fuzz_csv_import.cpp CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus LABEL core DEPS hc_data)
