hc_gtest(test_accept LABELS core SOURCES test_plan.cpp test_twin_acceptance.cpp DEPS hc_accept TIMEOUT 900)
