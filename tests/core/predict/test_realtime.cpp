// SPDX-License-Identifier: GPL-3.0-or-later
// Real-time predictor against a second implementation: the networks of
// core/nn (Mlp::forward_one) with the scalers' own transforms.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>

#include "predict/model_file.hpp"
#include "predict/realtime.hpp"
#include "test_models.hpp"

namespace hydrocast::predict {
namespace {

using testing::random_cascade;
using testing::random_features;
using testing::random_model;

// Second implementation: docs/method.md's cascade written with core/nn alone.
Eigen::VectorXd ref_net(const ScaledNet& s, const Eigen::VectorXd& raw) {
  Eigen::VectorXd x(raw.size());
  for (Eigen::Index c = 0; c < raw.size(); ++c) x[c] = s.in.transform_value(c, raw[c]);
  const Eigen::VectorXd y = s.net.forward_one(x);
  Eigen::VectorXd out(y.size());
  for (Eigen::Index c = 0; c < y.size(); ++c) out[c] = s.out.inverse_value(c, y[c]);
  if (s.residual_input >= 0) out[0] += raw[s.residual_input];
  if (s.residual_all)
    for (Eigen::Index c = 0; c < out.size(); ++c) out[c] += raw[c];
  return out;
}

struct RefOut {
  double qs, x1;
  Eigen::VectorXd state;
};

RefOut ref_cascade(const Cascade& c, const Features& f, double horizon, double window) {
  Eigen::VectorXd i1(5), i2(6), i3(8);
  i1 << f.pn, f.temp, f.pn - f.pr, f.dx, window;
  const double qs = ref_net(c.stage1, i1)[0];
  i2 << f.pn, f.pr, f.pn - f.pr, f.temp, qs, horizon;
  const Eigen::VectorXd s = ref_net(c.stage2, i2);
  i3 << s[0], s[1], s[2], s[3], s[4], s[0] - f.pn, f.x, horizon;
  double x1 = ref_net(c.stage3, i3)[0];
  if (c.stage3_dx_gain != 0.0) x1 += c.stage3_dx_gain * f.dx;  // stage 3 over the kinematic extrapolation
  return {qs, x1, s};
}

RefOut ref_model(const Model& m, const Features& f) {
  const Cascade& c =
      m.has_ensemble ? m.ensemble.members[static_cast<std::size_t>(m.ensemble.rule.regime(f))] : m.cascade;
  return ref_cascade(c, f, m.horizon, m.window);
}

double rel(double a, double b) {
  const double s = std::max(std::abs(a), std::abs(b));
  return s == 0 ? 0 : std::abs(a - b) / s;
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// Largest relative difference to core/nn over n random readings; *unequal
// (if given) counts the outputs whose bits differ.
double max_rel_vs_reference(const Model& m, ExpMode mode, int n, std::uint64_t seed, bool simd = true,
                            long* unequal = nullptr) {
  const RealtimePredictor rt(m, mode, simd);
  std::mt19937_64 rng(seed);
  double worst = 0;
  long differ = 0;
  for (int i = 0; i < n; ++i) {
    const Features f = random_features(rng);
    const Prediction p = rt.predict(f);
    const RefOut r = ref_model(m, f);
    worst = std::max({worst, rel(p.x1, r.x1), rel(p.qs, r.qs)});
    differ += (bits(p.x1) != bits(r.x1)) + (bits(p.qs) != bits(r.qs));
    for (int k = 0; k < 5; ++k) {
      worst = std::max(worst, rel(p.state[static_cast<std::size_t>(k)], r.state[k]));
      differ += bits(p.state[static_cast<std::size_t>(k)]) != bits(r.state[k]);
    }
  }
  if (unequal != nullptr) *unequal = differ;
  return worst;
}

// Both kernels: AVX2 + FMA (when this CPU has it) and the portable one.
TEST(Realtime, ExactModeEqualsCoreNnOnRandomModels) {
  std::printf("AVX2 + FMA kernel available: %s\n", simd_available() ? "yes" : "no");
  for (bool simd : {true, false}) {
    double all = 0;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const nn::InitScheme init = seed % 2 ? nn::InitScheme::Xavier : nn::InitScheme::Uniform01;
      const Model m = random_model(seed, seed % 3 != 0, true, init);
      EXPECT_EQ(RealtimePredictor(m, ExpMode::Exact, simd).simd(), simd && simd_available());
      long unequal = -1;
      const double worst = max_rel_vs_reference(m, ExpMode::Exact, 2000, seed + 100, simd, &unequal);
      EXPECT_LE(worst, 1e-12) << "seed " << seed << " simd " << simd;
      EXPECT_EQ(unequal, 0) << "outputs not bit for bit core/nn's, seed " << seed << " simd " << simd;
      all = std::max(all, worst);
    }
    std::printf("exact mode (%s kernel): max relative difference to core/nn %.3g (bound 1e-12)\n",
                simd ? "SIMD" : "portable", all);
  }
}

TEST(Realtime, ExactModeOnOtherShapes) {
  std::mt19937_64 rng(77);
  Model m = random_model(20, false, false);
  // Wide, deep and sigmoid-output networks; widths not multiples of 4.
  m.cascade = random_cascade(rng, m.horizon, m.window, {33}, {3, 17, 5}, {1, 2, 3, 4});
  m.cascade.stage2.net = nn::Mlp(6, {3, 17, 5}, 5, nn::OutputActivation::Sigmoid);
  m.cascade.stage2.net.initialise(nn::InitScheme::NguyenWidrow, 5);
  for (bool simd : {true, false}) {
    long unequal = -1;
    EXPECT_LE(max_rel_vs_reference(m, ExpMode::Exact, 2000, 3, simd, &unequal), 1e-12);
    EXPECT_EQ(unequal, 0) << "simd " << simd;
    EXPECT_LE(max_rel_vs_reference(m, ExpMode::Fast, 2000, 3, simd), 1e-6);
  }
  m.cascade.stage1.net = nn::Mlp(5, {64, 64, 64, 64}, 1);
  m.cascade.stage1.net.initialise(nn::InitScheme::Xavier, 9);
  for (bool simd : {true, false}) {
    long unequal = -1;
    EXPECT_LE(max_rel_vs_reference(m, ExpMode::Exact, 500, 4, simd, &unequal), 1e-12);
    EXPECT_EQ(unequal, 0) << "simd " << simd;
    EXPECT_LE(max_rel_vs_reference(m, ExpMode::Fast, 500, 4, simd), 1e-6);
  }
  m.cascade.stage1.net = nn::Mlp(5, {65}, 1);
  EXPECT_THROW(RealtimePredictor{m}, std::invalid_argument);
}

// Every pair of hidden sizes up to kMaxSizedUnits, so every instantiated layer
// kernel (inputs 1..16, units 1..16, logistic and linear) and every
// whole-network kernel of the fast mode runs: the vector kernel against the
// portable one, bit for bit in the exact mode.
TEST(Realtime, SizedKernelsEqualThePortableKernel) {
  if (!simd_available()) GTEST_SKIP() << "no AVX2 + FMA on this CPU";
  std::mt19937_64 rng(78);
  long compared = 0;
  double fast_worst = 0;
  for (int h = 1; h <= kMaxSizedUnits; ++h) {
    for (int g = 1; g <= kMaxSizedUnits; ++g) {
      Model m = random_model(22, false, false);
      m.cascade = random_cascade(rng, m.horizon, m.window, {h}, {g, h}, {h, g});
      if ((h + g) % 3 == 0) {  // logistic outputs too
        m.cascade.stage2.net = nn::Mlp(6, {h, g}, 5, nn::OutputActivation::Sigmoid);
        m.cascade.stage2.net.initialise(nn::InitScheme::NguyenWidrow, static_cast<std::uint64_t>(h * 17 + g));
      }
      for (ExpMode mode : {ExpMode::Exact, ExpMode::Fast}) {
        const RealtimePredictor vec(m, mode, true), port(m, mode, false);
        // 2 + 3 + 3 layers, each sized.
        EXPECT_EQ(vec.sized_layer_count(), 8);
        EXPECT_EQ(port.sized_layer_count(), 0);
        // Whole-network kernels (fast mode): hidden widths of whole blocks.
        const int whole = (h % 4 == 0) + 2 * (h % 4 == 0 && g % 4 == 0);
        EXPECT_EQ(vec.whole_net_count(), mode == ExpMode::Fast ? whole : 0) << "h " << h << " g " << g;
        EXPECT_EQ(port.whole_net_count(), 0);
        // Stage 3 has two hidden layers: no fused chain (see FusedChain...).
        EXPECT_EQ(vec.fused_cascade_count(), 0);
        for (int i = 0; i < 40; ++i) {
          const Features f = random_features(rng);
          const Prediction a = vec.predict(f), b = port.predict(f);
          std::array<double, 7> va{a.x1, a.qs}, vb{b.x1, b.qs};
          for (std::size_t k = 0; k < 5; ++k) {
            va[k + 2] = a.state[k];
            vb[k + 2] = b.state[k];
          }
          for (std::size_t k = 0; k < va.size(); ++k) {
            if (mode == ExpMode::Exact) {
              ASSERT_EQ(bits(va[k]), bits(vb[k])) << "h " << h << " g " << g << " output " << k;
              ++compared;
            } else {
              fast_worst = std::max(fast_worst, rel(va[k], vb[k]));
            }
          }
        }
      }
    }
  }
  std::printf("sized kernels: %ld exact outputs equal to the portable kernel's; fast mode within %.3g\n",
              compared, fast_worst);
  EXPECT_LE(fast_worst, 1e-6);
}

TEST(Realtime, ExactExpIsCoreNnsExp) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-708.0, 709.0), small(-40.0, 40.0);
  double worst = 0;
  for (int i = 0; i < 1'000'000; ++i) {
    const double x = i % 2 ? u(rng) : small(rng);
    const double e = nn::logistic_exp(x);
    ASSERT_EQ(bits(exact_exp(x, true)), bits(e)) << x;
    ASSERT_EQ(bits(exact_exp(x, false)), bits(e)) << x;
    worst = std::max(worst, std::abs(e / std::exp(x) - 1.0));
  }
  for (double x : {0.0, -0.0, 1.0, -1.0, 0.5 * std::log(2.0), -0.5 * std::log(2.0), -708.0, 709.0, 1e-300,
                   -1000.0, 1000.0}) {
    EXPECT_EQ(bits(exact_exp(x, true)), bits(nn::logistic_exp(x))) << x;
    if (std::abs(x) <= 709) worst = std::max(worst, std::abs(nn::logistic_exp(x) / std::exp(x) - 1.0));
  }
  EXPECT_TRUE(std::isnan(exact_exp(std::numeric_limits<double>::quiet_NaN(), true)));
  // Beyond the clamp: the compile-time constants are the values at the bounds.
  volatile double lo = -708.0, hi = 709.0;
  EXPECT_EQ(bits(nn::logistic_exp(-1e9)), bits(nn::logistic_exp(lo)));
  EXPECT_EQ(bits(nn::logistic_exp(1e9)), bits(nn::logistic_exp(hi)));
  EXPECT_EQ(bits(exact_exp(-std::numeric_limits<double>::infinity(), true)), bits(nn::logistic_exp(lo)));
  std::printf("logistic_exp: max relative error to std::exp %.3g (bound %.3g)\n", worst,
              nn::kLogisticExpMaxRelError);
  EXPECT_LE(worst, nn::kLogisticExpMaxRelError);
}

TEST(Realtime, ConstructedModelGivesTheHandComputedValue) {
  Model m = random_model(21, false, false);
  // Stage 3 with zero weights: sigmoid(b0) = 0.5 in every hidden unit, the
  // output is b_out + sum 0.5 * w_out; with w_out = 1 and b_out = 0.25 over
  // 8 hidden units: 0.25 + 4 = 4.25 in scaled units.
  auto& net = m.cascade.stage3.net;
  net.parameters().setZero();
  net.weights(1).setOnes();
  net.bias(1)[0] = 0.25;
  m.cascade.stage3.residual_input = 6;
  const double lo = m.cascade.stage3.out.min(0), hi = m.cascade.stage3.out.max(0);
  Features f;
  f.pn = 5e6;
  f.pr = 1e6;
  f.temp = 40;
  f.x = 0.1;
  f.dx = 0.001;
  const Prediction p = RealtimePredictor(m).predict(f);
  EXPECT_NEAR(p.x1, lo + 4.25 * (hi - lo) + 0.1, 1e-15 * std::abs(p.x1));
}

TEST(Realtime, FastModeWithinBoundOfExact) {
  double worst = 0;
  for (std::uint64_t seed = 30; seed < 36; ++seed) {
    const Model m =
        random_model(seed, true, false, seed % 2 ? nn::InitScheme::Xavier : nn::InitScheme::Uniform01);
    const RealtimePredictor exact(m, ExpMode::Exact), fast(m, ExpMode::Fast),
        portable(m, ExpMode::Fast, false);
    std::mt19937_64 rng(seed);
    for (int i = 0; i < 5000; ++i) {
      const Features f = random_features(rng);
      const Prediction a = exact.predict(f), b = fast.predict(f), c = portable.predict(f);
      worst = std::max({worst, rel(a.x1, b.x1), rel(a.qs, b.qs), rel(a.x1, c.x1), rel(a.qs, c.qs)});
      for (std::size_t k = 0; k < 5; ++k)
        worst = std::max({worst, rel(a.state[k], b.state[k]), rel(a.state[k], c.state[k])});
      EXPECT_EQ(a.regime, b.regime);
      EXPECT_EQ(a.out_of_envelope, b.out_of_envelope);
    }
  }
  std::printf("fast mode: max relative difference to exact %.3g (bound 1e-6)\n", worst);
  EXPECT_LE(worst, 1e-6);
}

TEST(Realtime, FastPow2Bound) {
  for (bool simd : {true, false}) {
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(-1021.0, 1022.0), small(-3.0, 3.0);
    double worst = 0;
    for (int i = 0; i < 2'000'000; ++i) {
      const double x = i % 2 ? u(rng) : small(rng);
      worst = std::max(worst, std::abs(fast_pow2(x, simd) / std::exp2(x) - 1.0));
    }
    for (double x : {0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 0.25, 1e-300, -1021.0, 1022.0, 1021.5, -1020.5}) {
      worst = std::max(worst, std::abs(fast_pow2(x, simd) / std::exp2(x) - 1.0));
    }
    EXPECT_EQ(fast_pow2(1.0, simd), 2.0);
    EXPECT_EQ(fast_pow2(-3.0, simd), 0.125);
    std::printf("fast_pow2 (%s): max relative error %.3g (bound %.3g)\n", simd ? "SIMD" : "portable", worst,
                kFastExpMaxRelError);
    EXPECT_LE(worst, kFastExpMaxRelError);
    EXPECT_EQ(fast_pow2(-5000.0, simd), fast_pow2(-1021.0, simd));  // clamped
    EXPECT_EQ(fast_pow2(5000.0, simd), fast_pow2(1022.0, simd));
    EXPECT_TRUE(std::isnan(fast_pow2(std::numeric_limits<double>::quiet_NaN(), simd)));
  }
}

// The fast mode's fused chain (RealtimePredictor::Fused) on every kernel it
// has (stages 1 and 3: one hidden layer of 4, 8, 12 or 16 units; stage 2:
// one or two) and on every width from 1 to 16 (padded to whole blocks), with
// and without stage 2's change outputs, stage 3's x0 residual and the
// kinematic gain: against core/nn, NaN from any reading the stages read, and
// no chain for the shapes it has none for.
TEST(Realtime, FusedChainWithinBoundOfCoreNn) {
  if (!simd_available()) GTEST_SKIP() << "no AVX2 + FMA on this CPU";
  std::vector<std::vector<int>> one, stage2;
  for (int a = 4; a <= kMaxSizedUnits; a += 4) {
    one.push_back({a});
    stage2.push_back({a});
    for (int b = 4; b <= kMaxSizedUnits; b += 4) stage2.push_back({a, b});
  }
  // Every width, each in every position once: (h1, h2, h3) = ({a}, {b}, {c}),
  // ({a}, {b, c}, {c}) and ({c}, {a, b}, {b}) with b = 17 - a, c = a % 16 + 1.
  std::vector<std::array<std::vector<int>, 3>> shapes;
  for (const auto& h1 : one) {
    for (const auto& h2 : stage2) {
      for (const auto& h3 : one) shapes.push_back({h1, h2, h3});
    }
  }
  for (int a = 1; a <= kMaxSizedUnits; ++a) {
    const int b = kMaxSizedUnits + 1 - a, c = a % kMaxSizedUnits + 1;
    shapes.push_back({std::vector<int>{a}, std::vector<int>{b}, std::vector<int>{c}});
    shapes.push_back({std::vector<int>{a}, std::vector<int>{b, c}, std::vector<int>{c}});
    shapes.push_back({std::vector<int>{c}, std::vector<int>{a, b}, std::vector<int>{b}});
  }
  double worst = 0;
  int models = 0;
  std::mt19937_64 rng(50);
  for (const auto& [h1, h2, h3] : shapes) {
    const int k = models++;
    const auto cascade = [&](int stage3_residual, bool change) {
      Cascade c = random_cascade(rng, 0.1, 0.05, h1, h2, h3,
                                 k % 3 ? nn::InitScheme::Xavier : nn::InitScheme::Uniform01);
      c.stage3.residual_input = stage3_residual;
      c.stage2.residual_all = change;
      return c;
    };
    Model m = random_model(static_cast<std::uint64_t>(k), k % 5 == 0, false);
    m.cascade = cascade(k % 3 == 0 ? -1 : 6, k % 2 == 1);
    m.cascade.stage3_dx_gain = k % 4 == 1 ? m.horizon / m.window : 0.0;
    if (m.has_ensemble) {
      for (std::size_t r = 0; r < 3; ++r) m.ensemble.members[r] = cascade(r == 1 ? -1 : 6, r != 0);
    }
    const RealtimePredictor fast(m, ExpMode::Fast);
    ASSERT_EQ(fast.fused_cascade_count(), m.has_ensemble ? 3 : 1) << "model " << k;
    EXPECT_EQ(RealtimePredictor(m, ExpMode::Exact).fused_cascade_count(), 0);
    EXPECT_EQ(RealtimePredictor(m, ExpMode::Fast, false).fused_cascade_count(), 0);
    worst = std::max(worst, max_rel_vs_reference(m, ExpMode::Fast, 100, static_cast<std::uint64_t>(k)));
    for (double Features::*field :
         {&Features::pn, &Features::pr, &Features::temp, &Features::x, &Features::dx}) {
      Features f = random_features(rng);
      f.*field = std::numeric_limits<double>::quiet_NaN();
      EXPECT_TRUE(std::isnan(fast.predict(f).x1)) << "model " << k;
    }
  }
  std::printf("fused chain: %d models, max relative difference to core/nn %.3g (bound 1e-6)\n", models,
              worst);
  EXPECT_LE(worst, 1e-6);
  // No chain: a width above 16, two hidden layers in stage 1 or 3, a logistic
  // output.
  Model m = random_model(7, false, false);
  std::mt19937_64 r2(7);
  m.cascade = random_cascade(r2, 0.1, 0.05, {4}, {17, 4}, {8});
  EXPECT_EQ(RealtimePredictor(m, ExpMode::Fast).fused_cascade_count(), 0);
  m.cascade = random_cascade(r2, 0.1, 0.05, {4, 4}, {4, 4}, {8});
  EXPECT_EQ(RealtimePredictor(m, ExpMode::Fast).fused_cascade_count(), 0);
  m.cascade = random_cascade(r2, 0.1, 0.05, {4}, {4, 4}, {8, 4});
  EXPECT_EQ(RealtimePredictor(m, ExpMode::Fast).fused_cascade_count(), 0);
  m.cascade = random_cascade(r2, 0.1, 0.05, {4}, {4, 4}, {8});
  EXPECT_EQ(RealtimePredictor(m, ExpMode::Fast).fused_cascade_count(), 1);
  m.cascade.stage2.net = nn::Mlp(6, {4, 4}, 5, nn::OutputActivation::Sigmoid);
  EXPECT_EQ(RealtimePredictor(m, ExpMode::Fast).fused_cascade_count(), 0);
}

TEST(Realtime, GatingPicksTheRuleMember) {
  const Model m = random_model(40, true, false);
  const RealtimePredictor rt(m);
  std::mt19937_64 rng(1);
  int seen[3] = {0, 0, 0};
  for (int i = 0; i < 3000; ++i) {
    const Features f = random_features(rng);
    const Prediction p = rt.predict(f);
    const int r = m.ensemble.rule.regime(f);
    ASSERT_EQ(p.regime, r);
    ++seen[r];
    const RefOut own = ref_cascade(m.ensemble.members[static_cast<std::size_t>(r)], f, m.horizon, m.window);
    ASSERT_LE(rel(p.x1, own.x1), 1e-12) << p.x1 << " " << own.x1;
  }
  for (int r = 0; r < 3; ++r) EXPECT_GT(seen[r], 100);
  // Thresholds are half-open: exactly thresholds[0] is mid.
  Features f = random_features(rng);
  f.pn = m.ensemble.rule.thresholds[0];
  EXPECT_EQ(rt.predict(f).regime, 1);
  // Without an ensemble the single cascade is used.
  Model single = m;
  single.has_ensemble = false;
  EXPECT_EQ(RealtimePredictor(single).predict(f).regime, -1);
  EXPECT_LE(rel(RealtimePredictor(single).predict(f).x1, ref_cascade(m.cascade, f, m.horizon, m.window).x1),
            1e-12);
}

TEST(Realtime, EnvelopeFlagsWithTheAmount) {
  Model m = random_model(41, false, false);
  m.envelope.names = {"T", "pn", "dx"};  // any order and subset
  m.envelope.lo = {20, 1e6, -0.01};
  m.envelope.hi = {60, 2e7, 0.01};
  const RealtimePredictor rt(m);
  Features f;
  f.pn = 5e6;
  f.temp = 40;
  f.dx = 0;
  Prediction p = rt.predict(f);
  EXPECT_TRUE(p.in_envelope());
  f.temp = 65;
  f.pn = 0.5e6;
  f.pr = 1e9;  // pr has no range in this model: never flagged
  p = rt.predict(f);
  EXPECT_EQ(p.out_of_envelope, (1u << 3) | (1u << 0));
  EXPECT_DOUBLE_EQ(p.excess[3], 5.0);
  EXPECT_DOUBLE_EQ(p.excess[0], -0.5e6);
  EXPECT_EQ(p.excess[1], 0.0);
  f.temp = 40;
  f.pn = 5e6;
  f.dx = std::numeric_limits<double>::quiet_NaN();
  p = rt.predict(f);
  EXPECT_EQ(p.out_of_envelope, 1u << 5);
  EXPECT_TRUE(std::isnan(p.excess[5]));
  // A non-finite reading reaches the outputs as NaN in every mode and kernel.
  for (ExpMode mode : {ExpMode::Exact, ExpMode::Fast}) {
    for (bool simd : {true, false}) EXPECT_TRUE(std::isnan(RealtimePredictor(m, mode, simd).predict(f).x1));
  }
  // Both kernels' checks agree on readings inside, outside, non-finite and
  // on inputs the envelope does not name.
  const RealtimePredictor vec(m, ExpMode::Exact, true), port(m, ExpMode::Exact, false);
  std::mt19937_64 rng(8);
  const double odd[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity(),
                        1e300,
                        -1e300,
                        0.0};
  int flagged = 0;
  for (int i = 0; i < 5000; ++i) {
    Features g = random_features(rng);
    g.temp = 10 + 60 * (static_cast<double>(rng() % 1000) / 1000.0);
    double* fields[] = {&g.pn, &g.pr, &g.qs, &g.temp, &g.x, &g.dx};
    if (i % 3 == 0) *fields[rng() % 6] = odd[rng() % 6];
    Prediction a, b;
    vec.check_envelope(g, a);
    port.check_envelope(g, b);
    ASSERT_EQ(a.out_of_envelope, b.out_of_envelope) << i;
    for (std::size_t k = 0; k < kEnvelopeInputs; ++k) ASSERT_EQ(bits(a.excess[k]), bits(b.excess[k])) << i;
    flagged += a.out_of_envelope != 0;
  }
  EXPECT_GT(flagged, 1000);
  EXPECT_LT(flagged, 4900);
  m.envelope.names[0] = "load";
  EXPECT_THROW(RealtimePredictor{m}, std::invalid_argument);
}

TEST(Realtime, SavedAndLoadedModelPredictsBitForBit) {
  const Model m = random_model(42, true, true);
  const Model back = model_from_json_text(model_to_json_text(m), {});
  for (ExpMode mode : {ExpMode::Exact, ExpMode::Fast}) {
    const RealtimePredictor a(m, mode), b(back, mode);
    std::mt19937_64 rng(3);
    for (int i = 0; i < 2000; ++i) {
      const Features f = random_features(rng);
      const Prediction pa = a.predict(f), pb = b.predict(f);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(pa.x1), std::bit_cast<std::uint64_t>(pb.x1));
      ASSERT_EQ(std::bit_cast<std::uint64_t>(pa.qs), std::bit_cast<std::uint64_t>(pb.qs));
    }
  }
}

TEST(Realtime, FeatureStreamWindow) {
  FeatureStream s(0.05, 0.01);
  EXPECT_EQ(s.lag(), 5);
  Features f;
  int emitted = 0;
  for (int i = 0; i < 20; ++i) {
    const double x = 0.001 * i * i;
    if (s.push(1, 2, 3, 4, x, f)) {
      ++emitted;
      const double x_old = 0.001 * (i - 5) * (i - 5);
      EXPECT_DOUBLE_EQ(f.dx, x - x_old) << i;
      EXPECT_EQ(f.x, x);
      EXPECT_EQ(f.temp, 4);
    } else {
      EXPECT_LT(i, 5);
    }
  }
  EXPECT_EQ(emitted, 15);
  EXPECT_THROW(FeatureStream(0.05, 0.03), std::invalid_argument);
}

}  // namespace
}  // namespace hydrocast::predict
