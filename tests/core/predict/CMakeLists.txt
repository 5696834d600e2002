hc_gtest(test_predict LABELS core
  SOURCES
    test_model_file.cpp
    test_realtime.cpp
    test_export.cpp
  DEPS hc_predict)
# Own binary: it replaces the global operator new to count allocations.
hc_gtest(test_predict_alloc LABELS core
  SOURCES test_alloc.cpp
  DEPS hc_predict)
