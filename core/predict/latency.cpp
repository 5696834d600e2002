// SPDX-License-Identifier: GPL-3.0-or-later
#include "predict/latency.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "predict/fann_cascade.hpp"

namespace hydrocast::predict {
namespace {

using Clock = std::chrono::steady_clock;

template <class T>
inline void keep(const T& v) {
  asm volatile("" : : "g"(&v) : "memory");
}

struct Stats {
  double median = 0, p99 = 0;
};

Stats stats(std::vector<double>& v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
  };
  return {at(0.5), at(0.99)};
}

// fn(const Features&) -> double (x1). Returns per-call ns of every block.
template <class Fn>
std::vector<double> time_blocks(Fn&& fn, const std::vector<Features>& samples, int rounds, bool chained) {
  std::vector<double> obs;
  const std::size_t n = samples.size();
  const std::size_t blocks_per_round = std::max<std::size_t>(1, n / kLatencyBlock);
  obs.reserve(blocks_per_round * static_cast<std::size_t>(rounds));
  double prev = 0.0;
  double sink = 0.0;
  for (int r = 0; r < rounds; ++r) {
    for (std::size_t b = 0; b < blocks_per_round; ++b) {
      const auto t0 = Clock::now();
      for (int k = 0; k < kLatencyBlock; ++k) {
        const std::size_t i = (b * kLatencyBlock + static_cast<std::size_t>(k)) % n;
        if (chained) {
          Features f = samples[i];
          f.x += 1e-9 * prev;
          prev = fn(f);
        } else {
          const double y = fn(samples[i]);
          keep(y);
          sink += y;
        }
      }
      const auto t1 = Clock::now();
      obs.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / kLatencyBlock);
    }
  }
  keep(sink);
  keep(prev);
  return obs;
}

}  // namespace

LatencyFigures measure_latency(const Model& m, const std::vector<Features>& samples, ExpMode mode,
                               int rounds) {
  if (samples.empty()) throw std::invalid_argument("measure_latency: no samples");
  if (rounds <= 0) rounds = static_cast<int>(std::max<std::size_t>(1, 400000 / samples.size()));
  LatencyFigures out;
  out.mode = mode;
  const RealtimePredictor rt(m, mode);
  out.simd = rt.simd();
  auto ours = [&rt](const Features& f) { return rt.predict(f).x1; };
  // Warm up caches and branch predictors.
  (void)time_blocks(ours, samples, 1, false);
  std::vector<double> ind = time_blocks(ours, samples, rounds, false);
  std::vector<double> ch = time_blocks(ours, samples, rounds, true);
  out.blocks = static_cast<long>(ind.size());
  const Stats si = stats(ind), sc = stats(ch);
  out.median = si.median;
  out.p99 = si.p99;
  out.chained_median = sc.median;
  out.chained_p99 = sc.p99;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.fann_median = out.fann_p99 = out.fann_chained_median = out.fann_max_rel_diff = nan;
  if (fann_available()) {
    FannCascade fc(m);
    const RealtimePredictor exact(m, ExpMode::Exact);
    double worst = 0;
    for (const Features& f : samples) {
      const double a = exact.predict(f).x1, b = fc.predict(f);
      const double s = std::max(std::abs(a), std::abs(b));
      worst = std::max(worst, s == 0 ? 0.0 : std::abs(a - b) / s);
    }
    out.fann_max_rel_diff = worst;
    auto theirs = [&fc](const Features& f) { return fc.predict(f); };
    (void)time_blocks(theirs, samples, 1, false);
    std::vector<double> fi = time_blocks(theirs, samples, rounds, false);
    std::vector<double> fch = time_blocks(theirs, samples, rounds, true);
    const Stats a = stats(fi), b = stats(fch);
    out.fann_median = a.median;
    out.fann_p99 = a.p99;
    out.fann_chained_median = b.median;
  }
  return out;
}

}  // namespace hydrocast::predict
