# bench_nn: one full-batch backprop epoch of core/nn against FANN's
# fann_train_epoch (FANN_TRAIN_BATCH) on the same networks and data, after
# checking that both compute the same outputs and the same update.
hc_benchmark(bench_nn FANN SOURCES bench_nn.cpp DEPS hc_nn)
