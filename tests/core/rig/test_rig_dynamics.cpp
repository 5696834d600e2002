// SPDX-License-Identifier: GPL-3.0-or-later
// The rig twin against hand calculations from the rig file's numbers and the
// set points: steady speed, the force balance, pressure build-up in a blocked
// chamber, the volume balance of a stroke, solver convergence, reproducibility
// and the valve spool's response.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "rig/campaign_runner.hpp"
#include "rig/simulated_rig.hpp"
#include "rig_test_util.hpp"

using namespace hydrocast;
using namespace hydrocast::rig;

namespace {

using hctest::kLmin;

struct Snapshot {
  double t;
  State x;
  TrueSignals truth;
};

/// Brings the rig to a stroke's start as the runner does (retract against the
/// load, centre, set the flow), then extends and records true states every dt.
std::vector<Snapshot> extend_stroke(const RigConfig& cfg, double load, double flow, double temp, double dt,
                                    double abs_tol = 0, double rel_tol = 0) {
  SimulatedRig rig(cfg, 7, temp, load);
  if (abs_tol > 0) rig.simulator().set_tolerances(abs_tol, rel_tol);
  RigInputs u = rig.inputs();
  u.relief25_set = load;
  u.valve17 = 1;
  u.valve7 = -1;
  u.heater_set = temp;
  rig.command(u);
  rig.simulator().advance(rig.time() + 2.0);
  u.valve17 = 0;
  u.valve7 = 0;
  u.throttle9_area = throttle_area_for(cfg, load, flow);
  rig.command(u);
  rig.simulator().advance(rig.time() + 0.5);
  u.valve7 = 1;
  rig.command(u);
  std::vector<Snapshot> out;
  const double t0 = rig.time();
  while (rig.time() - t0 < 8.0) {
    rig.simulator().advance(rig.time() + dt);
    out.push_back({rig.time() - t0, rig.state(), rig.model().true_signals(rig.state(), rig.inputs())});
    if (rig.state()[kX] > 245.0) break;
  }
  return out;
}

/// Viscosity ratio mu(T, p) / mu(40 degC, 0) by eq. 10 written out here.
double mu_ratio(const RigConfig& c, double temp, double p) {
  return std::exp(c.oil.alpha * p - c.oil.lambda * (temp - c.cylinder.k1_ref_temp));
}

}  // namespace

TEST(RigDynamics, SteadyExtensionSpeedAndForceBalance) {
  const RigConfig cfg = default_rig();
  const double s0 = std::numbers::pi / 4 * 0.050 * 0.050;                    // bore 50 mm
  const double sa = std::numbers::pi / 4 * (0.050 * 0.050 - 0.028 * 0.028);  // rod 28 mm
  for (double load : {2.0e6, 5.0e6, 9.0e6}) {
    const auto tr = extend_stroke(cfg, load, 6 * kLmin, 40.0, 1e-3);
    ASSERT_GT(tr.size(), 3000u);
    // steady window: 100 .. 150 mm
    size_t a = 0, b = 0;
    for (size_t i = 0; i < tr.size(); ++i) {
      if (a == 0 && tr[i].truth.x > 0.100) a = i;
      if (tr[i].truth.x < 0.150) b = i;
    }
    ASSERT_GT(b, a + 100);
    const double speed = (tr[b].truth.x - tr[a].truth.x) / (tr[b].t - tr[a].t);
    double qa = 0, pn = 0, pr = 0, temp = 0, pl = 0;
    const double n = static_cast<double>(b - a + 1);
    for (size_t i = a; i <= b; ++i) {
      qa += tr[i].truth.qa / n;
      pn += tr[i].truth.pn / n;
      pr += tr[i].truth.pr / n;
      temp += tr[i].truth.temp / n;
      pl += tr[i].x[kPL] * 1e6 / n;
    }
    // eq. 13 and 15 by hand: K1 follows 1/mu; (1 + dp/EB) correction with EB at pn
    const double k1 = 2e-13 / mu_ratio(cfg, temp, 0.5 * (pn + pr));
    const double eb = hctest::eb_by_hand(pn, 1.5e9, 0.005);
    const double q1 = k1 * (pn - pr) * (1 + (pn - pr) / eb);
    const double q2 = 1e-14 * pr;
    EXPECT_NEAR(speed, (qa - q1 - q2) / s0, 0.01 * speed) << "load " << load;
    // cap pressure from the force balance: load cylinder at relief 25 (5 % override over
    // its rated 15 L/min), rod-side pressure, Stribeck friction with viscous part following mu
    const double q25 = s0 * speed;  // load cylinder has the same bore
    const double p_load = load * (1.0 + 0.05 * q25 / (15 * kLmin));
    const double fr =
        300.0 + 60.0 * std::exp(-std::pow(speed / 0.010, 2)) +
        3e3 * speed * std::exp(cfg.oil.alpha * 0.5 * (pn + pr) - 0.025 * (temp - 40.0)) * 1.0075 / 1.0075;
    const double pn_expect = (p_load * s0 + pr * sa + fr) / s0;
    EXPECT_NEAR(pn, pn_expect, 0.02 * pn_expect) << "load " << load << " pl " << pl;
    // the flow set by the operator's throttle opening is near its target
    EXPECT_NEAR(qa, 6 * kLmin, 0.05 * 6 * kLmin);
  }
}

TEST(RigDynamics, BlockedChamberBuildsPressureAtEbTimesQOverV) {
  RigConfig cfg = default_rig();
  // a rigid end stop so the cap chamber is truly blocked (the default stop's
  // compliance would add S0^2/k to the chamber's capacitance)
  cfg.end_stops.stiffness = 1e12;
  cfg.end_stops.damping = 2e6;
  const double load = 11.5e6;
  SimulatedRig rig(cfg, 3, 40.0, load);
  RigInputs u = rig.inputs();
  u.relief25_set = load;
  u.valve8_flow = 2 * kLmin;
  u.valve7 = 1;
  rig.command(u);
  int checked = 0;
  double prev_p = rig.state()[kPA] * 1e6, prev_t = rig.time();
  while (rig.time() < 1.0) {
    rig.simulator().advance(rig.time() + 2e-4);
    const double p = rig.state()[kPA] * 1e6;
    const double t = rig.time();
    const auto truth = rig.model().true_signals(rig.state(), rig.inputs());
    if (p > 3e6 && p < 9e6) {
      const double pm = 0.5 * (p + prev_p);
      const double k1 = 2e-13 / mu_ratio(cfg, 40.0, 0.5 * (pm + truth.pr));
      const double q = truth.qa - k1 * (pm - truth.pr);
      const double v = 0.1e-3;  // dead volume of the cap side, the piston at 0
      const double expect = hctest::eb_by_hand(pm, 1.5e9, 0.005) * q / v;
      EXPECT_NEAR((p - prev_p) / (t - prev_t), expect, 0.02 * expect) << "at " << pm;
      ++checked;
    }
    prev_p = p;
    prev_t = t;
    if (p > 9e6) break;
  }
  EXPECT_GT(checked, 20);
}

TEST(RigDynamics, VolumeBalanceOverAStroke) {
  const RigConfig cfg = default_rig();
  const double s0 = std::numbers::pi / 4 * 0.05 * 0.05;
  SimulatedRig rig(cfg, 5, 35.0, 4e6);
  RigInputs u = rig.inputs();
  u.relief25_set = 4e6;
  u.throttle9_area = throttle_area_for(cfg, 4e6, 5 * kLmin);
  u.valve7 = 1;
  rig.command(u);
  double inflow = 0, leak = 0, comp = 0;
  const double x0 = rig.state()[kX] * 1e-3;
  double p_prev = rig.state()[kPA] * 1e6;
  const double dt = 2e-4;
  auto f_prev = rig.model().flows(rig.state(), u);
  while (rig.state()[kX] < 230.0 && rig.time() < 10.0) {
    rig.simulator().advance(rig.time() + dt);
    const auto f = rig.model().flows(rig.state(), u);
    const double p = rig.state()[kPA] * 1e6;
    inflow += 0.5 * (f.q_inlet + f_prev.q_inlet) * dt;
    leak += 0.5 * (f.q_internal + f_prev.q_internal) * dt;
    const double x = rig.state()[kX] * 1e-3;
    const double vol = 1e-4 + s0 * std::max(x, 0.0);
    comp += vol / hctest::eb_by_hand(0.5 * (p + p_prev), 1.5e9, 0.005) * (p - p_prev);
    p_prev = p;
    f_prev = f;
  }
  const double swept = s0 * (rig.state()[kX] * 1e-3 - x0);
  EXPECT_GT(swept, 1e-4 * 3);
  EXPECT_NEAR(inflow - leak - comp, swept, 0.005 * swept)
      << "inflow " << inflow << " leak " << leak << " comp " << comp;
}

TEST(RigDynamics, TighterToleranceChangesTrajectoryByLessThanTenMicrons) {
  const RigConfig cfg = default_rig();
  const auto a = extend_stroke(cfg, 6e6, 4 * kLmin, 30.0, 1e-2, cfg.solver_abs_tol, cfg.solver_rel_tol);
  const auto b =
      extend_stroke(cfg, 6e6, 4 * kLmin, 30.0, 1e-2, cfg.solver_abs_tol / 10, cfg.solver_rel_tol / 10);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i].truth.x - b[i].truth.x));
  EXPECT_LT(worst, 0.01e-3);
  RecordProperty("max_trajectory_change_mm", std::to_string(worst * 1e3));
  std::printf("tolerance / 10: max change of x(t) %.3g mm\n", worst * 1e3);
}

TEST(RigDynamics, SameSeedSameCampaignBitForBit) {
  const RigConfig cfg = default_rig();
  Protocol p = paper_protocol();
  p.temperatures = {30.0, 31.0};
  p.loads = {3e6, 8e6};
  p.flows = {{5 * kLmin, false}, {2 * kLmin, true}};
  auto run = [&](uint64_t seed, int threads) {
    std::vector<Stroke> out;
    RunOptions o;
    o.seed = seed;
    o.threads = threads;
    run_campaign(cfg, p, o, [&](RecordedStroke&& r) { out.push_back(std::move(r.stroke)); });
    return out;
  };
  const auto a = run(11, 1), b = run(11, 2), c = run(12, 2);
  ASSERT_EQ(a.size(), 8u);
  ASSERT_EQ(a.size(), b.size());
  bool measured_differs = false;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].samples.size(), b[i].samples.size());
    EXPECT_TRUE(a[i].samples == b[i].samples) << "stroke " << i;
    EXPECT_EQ(a[i].status, StrokeStatus::complete) << a[i].reason;
    if (!(a[i].samples == c[i].samples)) measured_differs = true;
  }
  EXPECT_TRUE(measured_differs);
}

TEST(RigDynamics, Valve7SpoolReachesNinetyPercentIn39ms) {
  const RigConfig cfg = default_rig();
  SimulatedRig rig(cfg, 1, 40.0, 3e6);
  RigInputs u = rig.inputs();
  u.valve7 = 1;
  rig.command(u);
  const double t0 = rig.time();
  double t90 = -1;
  while (rig.time() - t0 < 0.2) {
    rig.simulator().advance(rig.time() + 1e-4);
    if (rig.state()[kY7] >= 0.9) {
      t90 = rig.time() - t0;
      break;
    }
  }
  // critically damped 2nd order, wn = 100 rad/s: 1 - (1 + wn t) e^{-wn t} = 0.9 at wn t = 3.8897
  EXPECT_NEAR(t90, 0.038897, 0.1 * 0.039);
  EXPECT_NEAR(t90, 0.038897, 2e-4);
  std::printf("valve 7 spool t90 = %.2f ms\n", t90 * 1e3);
}
