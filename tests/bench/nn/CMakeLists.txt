# bench_nn: one full-batch backprop epoch of core/nn against FANN's
# fann_train_epoch (FANN_TRAIN_BATCH) on the same networks and data, after
# checking that both compute the same outputs and the same update.
if(HC_BENCH)
  find_package(benchmark REQUIRED)
  find_library(FANN_DOUBLE_LIB doublefann)
  find_path(FANN_INCLUDE_DIR doublefann.h)
  if(NOT FANN_DOUBLE_LIB OR NOT FANN_INCLUDE_DIR)
    message(WARNING "libdoublefann (libfann-dev) not found: bench_nn is not built")
    return()
  endif()
  add_executable(bench_nn bench_nn.cpp)
  target_include_directories(bench_nn SYSTEM PRIVATE ${FANN_INCLUDE_DIR})
  target_link_libraries(bench_nn PRIVATE hc_nn ${FANN_DOUBLE_LIB} benchmark::benchmark m)
  hc_target_defaults(bench_nn)
  add_test(NAME bench_nn COMMAND bench_nn --benchmark_min_time=0.2)
  set_tests_properties(bench_nn PROPERTIES LABELS bench TIMEOUT 600)
endif()
