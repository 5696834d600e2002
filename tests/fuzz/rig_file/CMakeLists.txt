hc_fuzz_target(fuzz_rig_file SOURCE fuzz_rig_file.cpp CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus LABEL core DEPS hc_rig)
