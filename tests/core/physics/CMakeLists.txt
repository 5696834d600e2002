hc_gtest(test_physics LABELS core SOURCES test_oil.cpp test_flow_balance.cpp DEPS hc_physics)
