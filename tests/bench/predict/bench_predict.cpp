// SPDX-License-Identifier: GPL-3.0-or-later
// Latency of one prediction of the whole cascade with gating (5-12-1,
// 6-9-10-5, 8-8-1 per regime member), real-time predictor against FANN's
// fann_run on the same weights, same run. First checks that the outputs are
// equal (exact mode against core/nn's Mlp and against FANN), then prints the
// figures of measure_latency (median and p99 of independent calls, chained
// median, FANN's, the ratio) and runs Google Benchmark loops of each.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "predict/fann_cascade.hpp"
#include "predict/latency.hpp"
#include "predict/realtime.hpp"
#include "predict/reference.hpp"
#include "test_models.hpp"

namespace {

using namespace hydrocast::predict;

const Model& model() {
  static const Model m = testing::random_model(2025, true, false, hydrocast::nn::InitScheme::NguyenWidrow);
  return m;
}

const std::vector<Features>& samples() {
  static const std::vector<Features> s = [] {
    std::mt19937_64 rng(7);
    std::vector<Features> v(4096);
    for (auto& f : v) f = testing::random_features(rng);
    return v;
  }();
  return s;
}

// Relative difference, against at least 0.1 mm: a displacement near 0 is a
// cancellation of terms of the order of x0, where both orders of summation
// are equally right to ~1e-17 m.
double rel(double a, double b) { return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-4}); }

int check_and_report() {
  const Model& m = model();
  const RealtimePredictor exact(m, ExpMode::Exact), fast(m, ExpMode::Fast);
  FannCascade fc(m);
  double d_ref = 0, d_fann = 0, d_fast = 0;
  for (const Features& f : samples()) {
    const double a = exact.predict(f).x1;
    d_ref = std::max(d_ref, rel(a, predict_ensemble(m.ensemble, f, m.horizon, m.window)));
    d_fann = std::max(d_fann, rel(a, fc.predict(f)));
    d_fast = std::max(d_fast, rel(a, fast.predict(f).x1));
  }
  std::printf("check: exact vs core/nn reference %.3g, exact vs fann_run %.3g, fast vs exact %.3g\n", d_ref,
              d_fann, d_fast);
  if (d_ref > 1e-12 || d_fann > 1e-12 || d_fast > 1e-6) {
    std::fprintf(stderr, "outputs differ\n");
    return 1;
  }
  LatencyFigures app;
  for (ExpMode mode : {ExpMode::Exact, ExpMode::Fast}) {
    const LatencyFigures l = measure_latency(m, samples(), mode);
    if (mode == kAppExpMode) app = l;
    std::printf(
        "latency %-5s%s (%s kernel, ns/prediction, %ld blocks of %d): median %.1f p99 %.1f chained median "
        "%.1f "
        "p99 %.1f | fann_run median %.1f p99 %.1f chained %.1f | ratio median/fann %.3f, chained %.3f\n",
        mode == ExpMode::Exact ? "exact" : "fast", mode == kAppExpMode ? " (app)" : "",
        l.simd ? "AVX2+FMA" : "portable", l.blocks, kLatencyBlock, l.median, l.p99, l.chained_median,
        l.chained_p99, l.fann_median, l.fann_p99, l.fann_chained_median, l.median / l.fann_median,
        l.chained_median / l.fann_chained_median);
  }
  // Reported, not enforced: a loaded machine inflates the absolute figures.
  std::printf(
      "target (app mode, independent calls): median %.1f ns <= 150 ns: %s; %.3f x fann_run <= 0.35: %s\n",
      app.median, app.median <= 150 ? "yes" : "no", app.median / app.fann_median,
      app.median / app.fann_median <= 0.35 ? "yes" : "no");
  std::fflush(stdout);
  return 0;
}

template <ExpMode M>
void BM_Realtime(benchmark::State& st) {
  const RealtimePredictor rt(model(), M);
  const auto& s = samples();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(rt.predict(s[i++ & 4095]).x1);
  }
}
BENCHMARK(BM_Realtime<ExpMode::Exact>)->Name("realtime_exact_independent");
BENCHMARK(BM_Realtime<ExpMode::Fast>)->Name("realtime_fast_independent");

template <ExpMode M>
void BM_RealtimeChained(benchmark::State& st) {
  const RealtimePredictor rt(model(), M);
  const auto& s = samples();
  std::size_t i = 0;
  double prev = 0;
  for (auto _ : st) {
    Features f = s[i++ & 4095];
    f.x += 1e-9 * prev;
    prev = rt.predict(f).x1;
  }
  benchmark::DoNotOptimize(prev);
}
BENCHMARK(BM_RealtimeChained<ExpMode::Exact>)->Name("realtime_exact_chained");
BENCHMARK(BM_RealtimeChained<ExpMode::Fast>)->Name("realtime_fast_chained");

void BM_Fann(benchmark::State& st) {
  FannCascade fc(model());
  const auto& s = samples();
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(fc.predict(s[i++ & 4095]));
}
BENCHMARK(BM_Fann)->Name("fann_run_independent");

void BM_FannChained(benchmark::State& st) {
  FannCascade fc(model());
  const auto& s = samples();
  std::size_t i = 0;
  double prev = 0;
  for (auto _ : st) {
    Features f = s[i++ & 4095];
    f.x += 1e-9 * prev;
    prev = fc.predict(f);
  }
  benchmark::DoNotOptimize(prev);
}
BENCHMARK(BM_FannChained)->Name("fann_run_chained");

}  // namespace

int main(int argc, char** argv) {
  if (check_and_report() != 0) return 1;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
