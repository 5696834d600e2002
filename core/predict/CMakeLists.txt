# core/predict: the model file, the real-time predictor, exports, runtime tables.
hc_core_library(hc_predict
  SOURCES
    model.cpp
    model_file.cpp
    reference.cpp
    realtime.cpp
    latency.cpp
    fann_cascade.cpp
    export.cpp
    runtime_table.cpp
  DEPS hc_nn nlohmann_json::nlohmann_json)
# FANN (libfann-dev, double build) for the latency comparison of latency.cpp;
# without it fann_cascade.cpp compiles to a stub and the FANN figures are NaN.
find_library(FANN_DOUBLE_LIB doublefann)
find_path(FANN_INCLUDE_DIR doublefann.h)
if(FANN_DOUBLE_LIB AND FANN_INCLUDE_DIR)
  target_compile_definitions(hc_predict PRIVATE HC_HAVE_FANN)
  target_include_directories(hc_predict SYSTEM PRIVATE ${FANN_INCLUDE_DIR})
  target_link_libraries(hc_predict PUBLIC ${FANN_DOUBLE_LIB} m)
endif()
