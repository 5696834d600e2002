// SPDX-License-Identifier: GPL-3.0-or-later
// The sensors: resolution, linearity bound, lag identified from traces.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rig/campaign_runner.hpp"
#include "rig/sensors.hpp"

using namespace hydrocast;
using namespace hydrocast::rig;

TEST(Sensors, DisplacementQuantisedToResolutionAndLinearityBounded) {
  const RigConfig cfg = default_rig();
  SensorBank s(cfg, 3);
  TrueSignals t;
  t.temp = 40;
  double worst = 0;
  for (int i = 0; i <= 300; ++i) {
    t.x = i * 1e-3;
    s.settle(t);
    const Reading r = s.sample(1e-3, t);
    const double mm = r.x * 1e3;
    EXPECT_NEAR(mm * 100.0, std::round(mm * 100.0), 1e-6) << "not on the 0.01 mm grid";
    worst = std::max(worst, std::abs(s.linearity_error(t.x)));
    EXPECT_LE(std::abs(r.x - t.x), 0.15e-3 + 0.01e-3 + 5 * 0.003e-3);
  }
  EXPECT_LE(worst, 0.15e-3 + 1e-12);  // +-0.05 % of 300 mm
  EXPECT_GT(worst, 0.02e-3);
}

TEST(Sensors, FlowLagIdentifiedFromTracesIs20ms) {
  // a stroke sampled at 1 kHz; fit q_meas = g * lag(q_true, tau) by least squares over tau
  const RigConfig cfg = default_rig();
  Protocol p = paper_protocol();
  p.sample_rate = 1000.0;
  SimulatedRig rig(cfg, 9, 40.0, 4e6);
  Condition c;
  c.load_pa = 4e6;
  c.flow_m3s = 5e-3 / 60;
  c.temp_c = 40;
  // record from the command on: the start transient carries the lag
  RigInputs u = rig.inputs();
  u.throttle9_area = throttle_area_for(cfg, c.load_pa, c.flow_m3s);
  u.valve7 = 1;
  rig.command(u);
  std::vector<double> qt, qm;
  for (int i = 0; i < 1500; ++i) {
    const Sample s = rig.next_sample(1e-3);
    qt.push_back(s.truth.qs);
    qm.push_back(s.measured.qs);
  }
  double best_tau = 0, best_err = 1e300;
  for (double tau = 5e-3; tau <= 40e-3; tau += 0.25e-3) {
    std::vector<double> y(qt.size());
    y[0] = qt[0];
    const double a = std::exp(-1e-3 / tau);
    for (size_t k = 1; k < qt.size(); ++k) y[k] = a * y[k - 1] + (1 - a) * qt[k];
    double sxy = 0, syy = 0;
    for (size_t k = 0; k < y.size(); ++k) {
      sxy += y[k] * qm[k];
      syy += y[k] * y[k];
    }
    const double g = sxy / syy;
    double e = 0;
    for (size_t k = 0; k < y.size(); ++k) e += std::pow(qm[k] - g * y[k], 2);
    if (e < best_err) {
      best_err = e;
      best_tau = tau;
    }
  }
  EXPECT_NEAR(best_tau, 20e-3, 2e-3);
  std::printf("flow sensor lag identified: %.2f ms\n", best_tau * 1e3);
}

TEST(Sensors, SameSeedSameNoiseDifferentSeedDifferent) {
  const RigConfig cfg = default_rig();
  SensorBank a(cfg, 1), b(cfg, 1), c(cfg, 2);
  TrueSignals t{5e6, 0.2e6, 1e-4, 40, 0.1, 0.05};
  a.settle(t);
  b.settle(t);
  c.settle(t);
  bool differ = false;
  for (int i = 0; i < 100; ++i) {
    const Reading ra = a.sample(1e-2, t), rb = b.sample(1e-2, t), rc = c.sample(1e-2, t);
    EXPECT_TRUE(ra == rb);
    if (!(ra == rc)) differ = true;
  }
  EXPECT_TRUE(differ);
}
