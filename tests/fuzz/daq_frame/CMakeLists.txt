hc_fuzz_target(fuzz_daq_frame SOURCE fuzz_daq_frame.cpp CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus LABEL core DEPS hc_daq)
