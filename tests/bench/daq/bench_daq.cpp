// SPDX-License-Identifier: GPL-3.0-or-later
// Decode and encode rates of the DAQ codec. The stream benchmark reports
// frames/s and `realtime_10kHz`, the multiple of a 10 kHz stream it decodes.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "daq/frame.hpp"
#include "daq/framer.hpp"

namespace {

using namespace hydrocast::daq;

DataFrame sample_frame(uint32_t i) {
  // A stroke-like sweep: pressures, flow, temperature and displacement vary per frame.
  const double ph = 0.001 * i;
  DataFrame f;
  f.epoch = 3;
  f.seq = 1000000 + i;
  f.t_us = 1000000000ull + 100ull * i;
  f.value = {static_cast<int32_t>(66000 + 5000 * std::sin(ph)),
             static_cast<int32_t>(1800 + 100 * std::cos(ph)),
             static_cast<int32_t>(4100 + 50 * std::sin(3 * ph)), static_cast<int32_t>(4000 + i % 7),
             static_cast<int32_t>((i * 37) % 250000)};
  return f;
}

std::string make_stream(uint32_t frames) {
  std::string s;
  for (uint32_t i = 0; i < frames; ++i) encode_to(sample_frame(i), s);
  return s;
}

void BM_DecodeStream(benchmark::State& state) {
  const auto chunk = static_cast<std::size_t>(state.range(0));
  const std::string stream = make_stream(10000);
  LineFramer fr;
  uint64_t frames = 0;
  uint64_t checksum = 0;
  for (auto _ : state) {
    for (std::size_t pos = 0; pos < stream.size(); pos += chunk) {
      fr.feed(stream.data() + pos, std::min(chunk, stream.size() - pos));
      frames += fr.drain([&](const Frame& f) { checksum += std::get<DataFrame>(f).seq; });
    }
  }
  benchmark::DoNotOptimize(checksum);
  if (fr.stats().frames_ok != frames || fr.stats().malformed + fr.stats().bad_checksum != 0) {
    state.SkipWithError("stream did not decode cleanly");
  }
  state.SetItemsProcessed(static_cast<int64_t>(frames));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * stream.size()));
  state.counters["realtime_10kHz"] =
      benchmark::Counter(static_cast<double>(frames) / 10000.0, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DecodeStream)->Arg(1)->Arg(64)->Arg(4096);

void BM_DecodeLine(benchmark::State& state) {
  const std::string line = encode(sample_frame(12345));
  for (auto _ : state) {
    DecodeResult r = decode_line(line);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_DecodeLine);

void BM_EncodeData(benchmark::State& state) {
  char buf[kMaxLineBytes];
  uint32_t i = 0;
  for (auto _ : state) {
    const std::size_t n = encode_data(sample_frame(i++), buf);
    benchmark::DoNotOptimize(n);
    benchmark::DoNotOptimize(buf);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_EncodeData);

}  // namespace

BENCHMARK_MAIN();
