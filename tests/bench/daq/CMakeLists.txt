# bench_daq: decode rate of the DAQ line protocol (frames/s through
# LineFramer + decode_line, fed in serial-read-sized chunks), against the
# 10 kHz the protocol must carry.
if(HC_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_daq bench_daq.cpp)
  target_link_libraries(bench_daq PRIVATE hc_daq benchmark::benchmark)
  hc_target_defaults(bench_daq)
  add_test(NAME bench_daq COMMAND bench_daq --benchmark_min_time=0.2)
  set_tests_properties(bench_daq PROPERTIES LABELS bench TIMEOUT 600)
endif()
