# bench_daq: decode rate of the DAQ line protocol (frames/s through
# LineFramer + decode_line, fed in serial-read-sized chunks), against the
# 10 kHz the protocol must carry.
hc_benchmark(bench_daq SOURCES bench_daq.cpp DEPS hc_daq)
