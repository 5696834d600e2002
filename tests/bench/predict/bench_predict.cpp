// SPDX-License-Identifier: GPL-3.0-or-later
// Latency of one prediction of the whole cascade with gating, real-time
// predictor against FANN's fann_run on the same weights, same run, on two
// shapes per regime member: the paper's (5-12-1, 6-9-10-5, 8-8-1) and the
// default campaign's trained model (5-8-1, 6-4-4-5, 8-4-1), and on a model
// file when HC_BENCH_MODEL names one (the trained model itself). First checks
// that the outputs are equal (exact mode against core/nn's Mlp bit for bit
// and against FANN), then prints the figures of measure_latency (median and
// p99 of independent calls, chained median, FANN's, the ratios against the
// goals) and runs Google Benchmark loops of each.
#include <benchmark/benchmark.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "predict/fann_cascade.hpp"
#include "predict/latency.hpp"
#include "predict/model_file.hpp"
#include "predict/realtime.hpp"
#include "predict/reference.hpp"
#include "test_models.hpp"

namespace {

using namespace hydrocast::predict;

struct BenchModel {
  std::string name;
  Model m;
};

// A random model (Nguyen-Widrow weights) with the given hidden layers in the
// cascade and in every ensemble member.
Model shaped(std::uint64_t seed, const std::vector<int>& h1, const std::vector<int>& h2,
             const std::vector<int>& h3) {
  using hydrocast::nn::InitScheme;
  Model m = testing::random_model(seed, true, false, InitScheme::NguyenWidrow);
  std::mt19937_64 rng(seed + 1);
  m.cascade = testing::random_cascade(rng, m.horizon, m.window, h1, h2, h3, InitScheme::NguyenWidrow);
  m.cascade.stage3.residual_input = 6;
  for (auto& c : m.ensemble.members)
    c = testing::random_cascade(rng, m.horizon, m.window, h1, h2, h3, InitScheme::NguyenWidrow);
  m.ensemble.members[1].stage3.residual_input = 6;
  m.ensemble.members[2].stage2.residual_all = true;
  return m;
}

const std::vector<BenchModel>& models() {
  static const std::vector<BenchModel> v = [] {
    std::vector<BenchModel> out;
    out.push_back(
        {"paper", testing::random_model(2025, true, false, hydrocast::nn::InitScheme::NguyenWidrow)});
    out.push_back({"default", shaped(2026, {8}, {4, 4}, {4})});
    if (const char* path = std::getenv("HC_BENCH_MODEL"); path != nullptr && *path != '\0') {
      Model m = load_model(path);
      if (!m.has_ensemble) m.ensemble.members = {m.cascade, m.cascade, m.cascade};
      m.has_ensemble = true;
      out.push_back({"file", std::move(m)});
    }
    return out;
  }();
  return v;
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

std::string shape(const Model& m) {
  std::string out;
  for (const ScaledNet* s :
       {&m.ensemble.members[0].stage1, &m.ensemble.members[0].stage2, &m.ensemble.members[0].stage3}) {
    if (!out.empty()) out += " / ";
    out += std::to_string(s->net.inputs());
    for (int h : s->net.hidden()) out += "-" + std::to_string(h);
    out += "-" + std::to_string(s->net.outputs());
  }
  return out;
}

// Weight layers of the three ensemble members.
int layer_count(const Model& m) {
  int n = 0;
  for (const Cascade& c : m.ensemble.members)
    n += c.stage1.net.layer_count() + c.stage2.net.layer_count() + c.stage3.net.layer_count();
  return n;
}

int check_and_report(const BenchModel& bm) {
  const Model& m = bm.m;
  const RealtimePredictor exact(m, ExpMode::Exact), fast(m, ExpMode::Fast);
  FannCascade fc(m);
  double d_fann = 0, d_fast = 0;
  long unequal = 0;
  for (const Features& f : samples()) {
    const double a = exact.predict(f).x1;
    unequal += std::bit_cast<std::uint64_t>(a) !=
               std::bit_cast<std::uint64_t>(predict_ensemble(m.ensemble, f, m.horizon, m.window));
    d_fann = std::max(d_fann, rel(a, fc.predict(f)));
    d_fast = std::max(d_fast, rel(a, fast.predict(f).x1));
  }
  std::printf("%s model (%s per member, %d of %d layers in sized kernels)\n", bm.name.c_str(),
              shape(m).c_str(), exact.sized_layer_count(), layer_count(m));
  std::printf(
      "check: exact vs core/nn reference %ld of %zu outputs differ in any bit, exact vs fann_run %.3g, fast "
      "vs exact %.3g\n",
      unequal, samples().size(), d_fann, d_fast);
  if (unequal != 0 || d_fann > 1e-12 || d_fast > 1e-6) {
    std::fprintf(stderr, "outputs differ\n");
    return 1;
  }
  double ratio[2] = {0, 0};
  for (ExpMode mode : {ExpMode::Exact, ExpMode::Fast}) {
    const LatencyFigures l = measure_latency(m, samples(), mode);
    ratio[mode == ExpMode::Exact ? 0 : 1] = l.median / l.fann_median;
    std::printf(
        "latency %-5s%s (%s kernel, ns/prediction, %ld blocks of %d): median %.1f p99 %.1f chained median "
        "%.1f p99 %.1f | fann_run median %.1f p99 %.1f chained %.1f | ratio median/fann %.3f, chained %.3f | "
        "p99/median %.2f, chained %.2f\n",
        mode == ExpMode::Exact ? "exact" : "fast", mode == kAppExpMode ? " (app)" : "",
        l.simd ? "AVX2+FMA" : "portable", l.blocks, kLatencyBlock, l.median, l.p99, l.chained_median,
        l.chained_p99, l.fann_median, l.fann_p99, l.fann_chained_median, l.median / l.fann_median,
        l.chained_median / l.fann_chained_median, l.p99 / l.median, l.chained_p99 / l.chained_median);
  }
  // Reported, not enforced: a loaded machine inflates the figures.
  std::printf(
      "goals (independent calls, same run): exact %.3f x fann_run <= 0.55: %s; fast %.3f x fann_run <= 0.3: "
      "%s\n\n",
      ratio[0], ratio[0] <= 0.55 ? "yes" : "no", ratio[1], ratio[1] <= 0.3 ? "yes" : "no");
  std::fflush(stdout);
  return 0;
}

template <ExpMode M>
void BM_Realtime(benchmark::State& st, const Model* m) {
  const RealtimePredictor rt(*m, M);
  const auto& s = samples();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(rt.predict(s[i++ & 4095]).x1);
  }
}

template <ExpMode M>
void BM_RealtimeChained(benchmark::State& st, const Model* m) {
  const RealtimePredictor rt(*m, M);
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

void BM_Fann(benchmark::State& st, const Model* m) {
  FannCascade fc(*m);
  const auto& s = samples();
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(fc.predict(s[i++ & 4095]));
}

void BM_FannChained(benchmark::State& st, const Model* m) {
  FannCascade fc(*m);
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

}  // namespace

int main(int argc, char** argv) {
  for (const BenchModel& bm : models()) {
    if (check_and_report(bm) != 0) return 1;
  }
  for (const BenchModel& bm : models()) {
    const Model* m = &bm.m;
    const std::string p = bm.name + "/";
    benchmark::RegisterBenchmark((p + "realtime_exact_independent").c_str(), BM_Realtime<ExpMode::Exact>, m);
    benchmark::RegisterBenchmark((p + "realtime_fast_independent").c_str(), BM_Realtime<ExpMode::Fast>, m);
    benchmark::RegisterBenchmark((p + "fann_run_independent").c_str(), BM_Fann, m);
    benchmark::RegisterBenchmark((p + "realtime_exact_chained").c_str(), BM_RealtimeChained<ExpMode::Exact>,
                                 m);
    benchmark::RegisterBenchmark((p + "realtime_fast_chained").c_str(), BM_RealtimeChained<ExpMode::Fast>, m);
    benchmark::RegisterBenchmark((p + "fann_run_chained").c_str(), BM_FannChained, m);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
