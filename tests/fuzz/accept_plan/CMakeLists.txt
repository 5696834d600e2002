hc_fuzz_target(fuzz_accept_plan SOURCE fuzz_accept_plan.cpp CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus LABEL core DEPS hc_accept)
