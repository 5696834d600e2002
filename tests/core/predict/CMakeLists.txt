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
# A controller built with other -march flags than the library: only
# march_controller.cpp gets them (docs/deployment.md "Linking the predictor").
set(HC_MARCH_TEST_FLAGS "-march=x86-64-v3" CACHE STRING
  "Flags of test_predict_march's controller source (other than the library's)")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  hc_gtest(test_predict_march LABELS core
    SOURCES test_march.cpp march_controller.cpp
    DEPS hc_predict)
  separate_arguments(_hc_march_flags UNIX_COMMAND "${HC_MARCH_TEST_FLAGS}")
  set_source_files_properties(march_controller.cpp PROPERTIES
    COMPILE_OPTIONS "${_hc_march_flags}"
    SKIP_PRECOMPILE_HEADERS ON
    COMPILE_DEFINITIONS "HC_MARCH_FLAGS=\"${HC_MARCH_TEST_FLAGS}\"")
endif()
