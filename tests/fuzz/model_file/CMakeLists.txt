hc_fuzz_target(fuzz_model_file SOURCE fuzz_model_file.cpp CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus LABEL core DEPS hc_predict)
