// SPDX-License-Identifier: GPL-3.0-or-later
// Models with random weights and scalers fitted on random data, for the tests
// of core/predict. Inputs are drawn in plausible SI ranges so that the
// scalers' bounds look like a rig's.
#pragma once

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "nn/min_max_scaler.hpp"
#include "nn/mlp.hpp"
#include "predict/model.hpp"

namespace hydrocast::predict::testing {

struct Range {
  double lo, hi;
};

// Raw input ranges per feature name (SI).
inline Range range_of(const std::string& name) {
  if (name == "pn" || name == "pn1") return {0.5e6, 20e6};
  if (name == "pr" || name == "pr1") return {0.1e6, 5e6};
  if (name == "dp" || name == "dp1") return {-2e6, 18e6};
  if (name == "T" || name == "T1") return {20, 60};
  if (name == "qs" || name == "Qs" || name == "Qs1") return {0, 4e-4};
  if (name == "x" || name == "x0" || name == "x1") return {0, 0.25};
  if (name == "dx") return {-0.02, 0.02};
  if (name == "dpn") return {-5e6, 5e6};
  return {0, 1};
}

inline ScaledNet random_net(const std::vector<std::string>& in_names,
                            const std::vector<std::string>& out_names, std::vector<int> hidden,
                            std::mt19937_64& rng, const std::vector<std::pair<int, double>>& fixed = {},
                            nn::InitScheme init = nn::InitScheme::Xavier) {
  const int ni = static_cast<int>(in_names.size()), no = static_cast<int>(out_names.size());
  ScaledNet s;
  s.net = nn::Mlp(ni, std::move(hidden), no);
  s.net.initialise(init, rng());
  s.in = nn::MinMaxScaler(ni, in_names);
  s.out = nn::MinMaxScaler(no, out_names);
  const int n = 50;
  Eigen::MatrixXd xi(ni, n), xo(no, n);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int r = 0; r < ni; ++r) {
    const Range g = range_of(in_names[static_cast<std::size_t>(r)]);
    for (int c = 0; c < n; ++c) xi(r, c) = g.lo + (g.hi - g.lo) * u(rng);
  }
  for (const auto& [c, v] : fixed) {
    s.in.set_fixed(c, v);
    xi.row(c).setConstant(v);
  }
  for (int r = 0; r < no; ++r) {
    const Range g = range_of(out_names[static_cast<std::size_t>(r)]);
    for (int c = 0; c < n; ++c) xo(r, c) = g.lo + (g.hi - g.lo) * u(rng);
  }
  s.in.fit(xi);
  s.out.fit(xo);
  return s;
}

inline Cascade random_cascade(std::mt19937_64& rng, double horizon, double window, std::vector<int> h1 = {12},
                              std::vector<int> h2 = {9, 10}, std::vector<int> h3 = {8},
                              nn::InitScheme init = nn::InitScheme::Xavier) {
  Cascade c;
  c.stage1 = random_net({"pn", "T", "dp", "dx", "dt"}, {"Qs"}, std::move(h1), rng, {{4, window}}, init);
  c.stage2 = random_net({"pn", "pr", "dp", "T", "Qs", "t1"}, {"pn1", "pr1", "dp1", "T1", "Qs1"},
                        std::move(h2), rng, {{5, horizon}}, init);
  c.stage3 = random_net({"pn1", "pr1", "dp1", "T1", "Qs1", "dpn", "x0", "t1"}, {"x1"}, std::move(h3), rng,
                        {{7, horizon}}, init);
  return c;
}

inline Model random_model(std::uint64_t seed, bool ensemble = true, bool single = true,
                          nn::InitScheme init = nn::InitScheme::Xavier) {
  std::mt19937_64 rng(seed);
  Model m;
  m.horizon = 0.1;
  m.window = 0.05;
  m.stride = 0.01;
  m.sample_period = 0.01;
  m.rig = {"rig-A", 0.063, 0.036, 0.25};
  m.cascade = random_cascade(rng, m.horizon, m.window, {12}, {9, 10}, {8}, init);
  m.cascade.stage3.residual_input = 6;  // predicts x1 - x0
  // seeds 2, 6, 10, ...: stage 3 over the kinematic extrapolation (train --residual kinematic)
  m.cascade.stage3_dx_gain = seed % 4 == 2 ? m.horizon / m.window : 0.0;
  m.cascade.stage2.residual_all = seed % 2 == 1;  // odd seeds: stage 2 predicts the changes over its inputs
  m.has_ensemble = ensemble;
  if (ensemble) {
    m.ensemble.rule.variable = "pn";
    m.ensemble.rule.thresholds = {6e6, 13e6};
    for (auto& c : m.ensemble.members) c = random_cascade(rng, m.horizon, m.window, {12}, {9, 10}, {8}, init);
    m.ensemble.members[1].stage3.residual_input = 6;
    m.ensemble.members[1].stage3_dx_gain = seed % 2 == 0 ? m.horizon / m.window : 0.0;
    m.ensemble.members[2].stage2.residual_all = true;
  }
  m.has_single_bp = single;
  if (single) {
    m.single_bp = random_net({"pn", "pr", "dp", "T", "qs", "dx", "x0", "t1"}, {"x1"}, {10}, rng,
                             {{7, m.horizon}}, init);
  }
  m.baselines = {5, 1.5e-12, 2.5e-13, 1.2e9};
  m.envelope.names = {"pn", "pr", "qs", "T", "x", "dx"};
  for (const auto& n : m.envelope.names) {
    const Range g = range_of(n);
    m.envelope.lo.push_back(g.lo);
    m.envelope.hi.push_back(g.hi);
  }
  m.trainer = "lm";
  m.best = ensemble ? "ensemble" : "cascade";
  m.summary_json = R"({"metrics":{"mae_um":0.9},"train":{"strokes":10}})";
  return m;
}

// Random raw features inside (inside = true) or around the envelope.
inline Features random_features(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto draw = [&](const char* n) {
    const Range g = range_of(n);
    return g.lo + (g.hi - g.lo) * u(rng);
  };
  Features f;
  f.pn = draw("pn");
  f.pr = draw("pr");
  f.qs = draw("qs");
  f.temp = draw("T");
  f.x = draw("x");
  f.dx = draw("dx");
  return f;
}

}  // namespace hydrocast::predict::testing
