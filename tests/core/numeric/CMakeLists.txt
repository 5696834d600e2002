hc_gtest(test_numeric LABELS core SOURCES test_numeric.cpp DEPS hc_numeric)
