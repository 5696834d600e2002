hc_fuzz_target(fuzz_modbus_rtu SOURCE fuzz_modbus_rtu.cpp CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus LABEL core DEPS hc_daq)
