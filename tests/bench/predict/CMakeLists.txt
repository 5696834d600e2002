# bench_predict: latency of the whole cascade with gating, real-time predictor
# (exact and fast modes) against FANN's fann_run on the same networks.
hc_benchmark(bench_predict FANN SOURCES bench_predict.cpp DEPS hc_predict
  INCLUDES ${PROJECT_SOURCE_DIR}/tests/core/predict)
