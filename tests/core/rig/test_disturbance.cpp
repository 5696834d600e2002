// SPDX-License-Identifier: GPL-3.0-or-later
// Disturbances against independent truth: the profiles' closed forms (a
// raised-cosine step, a ramp's slope, a sinusoid's amplitude, a random load's
// RMS and spectrum band), the twin's response to a load step against the
// compressibility and leakage balance of the cap chamber, a flow step against
// q / S0, stick-slip with a friction set whose static force exceeds the
// Coulomb force by far and none with the default, the pump's ripple, and the
// scenario draw (feasibility, determinism, mix).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "rig/campaign_runner.hpp"
#include "rig/disturbance.hpp"
#include "rig/protocol.hpp"
#include "rig/simulated_rig.hpp"
#include "rig_test_util.hpp"

using namespace hydrocast;
using namespace hydrocast::rig;

namespace {

using hctest::kLmin;
constexpr double kMPa = 1e6;
const double kPi = std::numbers::pi;

Disturbance step(double size, double rise) {
  Disturbance d;
  d.kind = Disturbance::Kind::load_step;
  d.size = size;
  d.rise_time = rise;
  return d;
}

/// One extension on valve 8 alone (pressure compensated) or throttle 9, true
/// states every 1 ms, with an optional disturbance started when the true
/// displacement reaches `at` [m].
struct Trace {
  std::vector<double> t, x, v, pa, pl;
  double t_onset = NAN;
};
Trace extend(const RigConfig& cfg, double load, double flow, bool valve8, const Disturbance* d, double at,
             double seconds = 6.0) {
  SimulatedRig rig(cfg, 3, 40.0, load);
  Condition c;
  c.load_pa = load;
  c.flow_m3s = flow;
  c.temp_c = 40.0;
  c.valve8_only = valve8;
  retract_and_set_flow(rig, c, 0.01);
  rig.simulator().advance(rig.time() + 0.5);
  RigInputs u = rig.inputs();
  u.valve7 = 1;
  rig.command(u);
  Trace tr;
  const double t0 = rig.time();
  DisturbanceSchedule sched;
  while (rig.time() - t0 < seconds) {
    rig.simulator().advance(rig.time() + 1e-3);
    const State& s = rig.state();
    const double x = s[kX] * 1e-3;
    if (d && std::isnan(tr.t_onset) && x >= at) {
      DisturbanceSchedule::Active a;
      a.d = *d;
      a.onset = rig.time();
      a.on_valve8 = valve8;
      sched.add(a);
      rig.simulator().set_disturbances(sched);
      tr.t_onset = rig.time() - t0;
    }
    tr.t.push_back(rig.time() - t0);
    tr.x.push_back(x);
    tr.v.push_back(s[kV]);
    tr.pa.push_back(s[kPA] * kMPa);
    tr.pl.push_back(s[kPL] * kMPa);
    if (x > 0.245) break;
  }
  return tr;
}

size_t index_at(const Trace& tr, double t) {
  return static_cast<size_t>(std::lower_bound(tr.t.begin(), tr.t.end(), t) - tr.t.begin());
}

}  // namespace

TEST(Disturbance, ProfilesHaveTheirClosedForms) {
  const Disturbance s = step(2e6, 0.010);
  EXPECT_EQ(s.value(0.0), 0.0);
  EXPECT_NEAR(s.value(0.005), 1e6, 1e-6);  // half way at half the rise (raised cosine)
  EXPECT_NEAR(s.value(0.0025), 2e6 * 0.5 * (1 - std::cos(kPi / 4)), 1e-6);
  EXPECT_EQ(s.value(0.010), 2e6);
  EXPECT_EQ(s.value(5.0), 2e6);
  EXPECT_EQ(s.settle_time(), 0.010);

  Disturbance r;
  r.kind = Disturbance::Kind::load_ramp;
  r.size = -3e6;
  r.rate = 20e6;
  EXPECT_NEAR(r.value(0.05), -1e6, 1e-6);
  EXPECT_NEAR(r.value(1.0), -3e6, 1e-6);
  EXPECT_NEAR(r.settle_time(), 0.15, 1e-12);

  Disturbance sn;
  sn.kind = Disturbance::Kind::load_sinusoid;
  sn.amplitude = 0.5e6;
  sn.frequency = 4.0;
  EXPECT_NEAR(sn.value(1.0 + 1.0 / 16.0), 0.5e6, 1e-3);  // a crest, past the fade-in
  EXPECT_NEAR(sn.value(1.0 + 3.0 / 16.0), -0.5e6, 1e-3);
  EXPECT_TRUE(std::isinf(sn.settle_time()));
  EXPECT_LE(sn.max_step(), 1.0 / (20 * 4.0) + 1e-15);
}

TEST(Disturbance, RandomLoadHasItsRmsAndBand) {
  Disturbance d;
  d.kind = Disturbance::Kind::load_random;
  d.rms = 0.3e6;
  d.band_lo = 0.5;
  d.band_hi = 20.0;
  d.seed = 11;
  d.draw_components();
  ASSERT_EQ(d.freq.size(), 32u);
  for (double f : d.freq) {
    EXPECT_GE(f, 0.5);
    EXPECT_LE(f, 20.0);
  }
  // RMS over 200 s (after the fade-in) within 5 % of the stated one; mean near 0
  double s = 0, s2 = 0;
  int n = 0;
  for (double t = 1.0; t < 201.0; t += 1e-3, ++n) {
    const double v = d.value(t);
    s += v;
    s2 += v * v;
  }
  const double mean = s / n, rms = std::sqrt(s2 / n - mean * mean);
  EXPECT_NEAR(rms, 0.3e6, 0.05 * 0.3e6);
  EXPECT_LT(std::abs(mean), 0.05 * 0.3e6);
  // a second draw with the same seed is the same process
  Disturbance e = d;
  e.freq.clear();
  e.phase.clear();
  e.draw_components();
  EXPECT_EQ(e.value(3.21), d.value(3.21));
}

TEST(Disturbance, LoadStepCompressesTheCapChamberByVdpOverE) {
  // Valve 8 alone holds the inlet flow, so after a load step the piston falls
  // behind the undisturbed run by the oil the cap chamber stores, V dp / E
  // (E of the entrained-air law, integrated over the rise), plus what the extra
  // pressure difference leaks past the piston: Dx = (V * int dp/E + dQleak * t) / S0.
  const RigConfig cfg = default_rig();
  const double load = 3.0e6, flow = 3.0 * kLmin, dp = 2.0e6;
  const Disturbance d = step(dp, 0.010);
  const Trace ref = extend(cfg, load, flow, true, nullptr, 0.0);
  const Trace dis = extend(cfg, load, flow, true, &d, 0.100);
  ASSERT_TRUE(std::isfinite(dis.t_onset));
  const size_t i0 = index_at(dis, dis.t_onset);
  const size_t i1 = index_at(dis, dis.t_onset + 0.4);
  ASSERT_LT(i1, std::min(dis.t.size(), ref.t.size()));
  // the cap pressure rises by the step (same bore on both cylinders)
  const double dpa = dis.pa[i1] - ref.pa[i1];
  EXPECT_NEAR(dpa, dp, 0.1 * dp);
  const double s0 = cfg.piston_area();
  const double v_cap = cfg.cylinder.dead_volume_cap + s0 * dis.x[i1];
  double stored = 0.0;  // int dp / E over the cap pressure's rise
  const double pa0 = ref.pa[i1];
  const int n = 200;
  for (int k = 0; k < n; ++k) {
    const double p = pa0 + (k + 0.5) * dpa / n;
    stored += dpa / n / hctest::eb_by_hand(p, cfg.oil.bulk_modulus, cfg.oil.air_fraction, cfg.oil.polytropic);
  }
  // eq. 13's leakage K1 (pa - pb) at 40 degC, the leakage reference temperature (viscosity ratio ~1)
  const double leak = cfg.cylinder.k1_ref * dpa * 0.4;
  const double expected = (v_cap * stored + leak) / s0;
  const double deficit = ref.x[i1] - dis.x[i1];
  EXPECT_NEAR(deficit, expected, 0.15 * expected) << "expected " << expected * 1e6 << " um";
  EXPECT_GT(deficit, 20e-6);  // far above the sensor's 10 um resolution
  // before the onset the runs agree
  EXPECT_NEAR(ref.x[i0 - 1], dis.x[i0 - 1], 1e-9);
}

TEST(Disturbance, FlowStepOnValve8ChangesTheSpeedToQOverS0) {
  const RigConfig cfg = default_rig();
  Disturbance d;
  d.kind = Disturbance::Kind::flow_step;
  d.size = 1.0 * kLmin;
  d.rise_time = 0.05;
  const Trace tr = extend(cfg, 4e6, 2.0 * kLmin, true, &d, 0.040, 9.0);
  ASSERT_TRUE(std::isfinite(tr.t_onset));
  ASSERT_GT(tr.t.back(), tr.t_onset + 1.5);
  const double s0 = cfg.piston_area();
  auto mean_speed = [&](double a, double b) {
    const size_t i = index_at(tr, a), j = index_at(tr, b);
    return (tr.x[j] - tr.x[i]) / (tr.t[j] - tr.t[i]);
  };
  const double before = mean_speed(tr.t_onset - 0.8, tr.t_onset - 0.1);
  const double after = mean_speed(tr.t_onset + 0.5, tr.t_onset + 1.5);
  // 2 L/min over S0 less what leaks and what valve 8 regulates away; after the step 3 L/min,
  // i.e. 1.5 times the speed before
  EXPECT_NEAR(before, 2.0 * kLmin / s0, 0.05 * 2.0 * kLmin / s0);
  EXPECT_NEAR(after / before, 1.5, 0.02);
}

TEST(Disturbance, StickSlipAtLowSpeedWithAHighStaticFriction) {
  // Below the Stribeck speed, with static friction well above the Coulomb
  // force, the friction falls as the piston speeds up and the oil column is a
  // spring: the piston sticks and slips. The default set (Fs/Fc 1.2 at
  // 17 mm/s) runs smoothly.
  auto speed_variation = [](const RigConfig& cfg, double flow) {
    const Trace tr = extend(cfg, 2e6, flow, true, nullptr, 0.0, 8.0);
    const size_t a = index_at(tr, 3.0), b = index_at(tr, 7.0);
    double s = 0, s2 = 0;
    for (size_t i = a; i < b; ++i) {
      s += tr.v[i];
      s2 += tr.v[i] * tr.v[i];
    }
    const double n = static_cast<double>(b - a), mean = s / n;
    return std::sqrt(std::max(s2 / n - mean * mean, 0.0)) / mean;
  };
  RigConfig sticky = default_rig();
  sticky.friction.static_ratio = 3.0;
  sticky.friction.coulomb = 600.0;
  sticky.friction.stribeck_velocity = 0.005;
  sticky.friction.viscous = 100.0;
  const double low = 0.3 * kLmin;  // 2.5 mm/s
  const double cv_sticky = speed_variation(sticky, low);
  const double cv_default = speed_variation(default_rig(), 2.0 * kLmin);
  EXPECT_GT(cv_sticky, 0.5) << "speed varies by " << cv_sticky * 100 << " %";
  EXPECT_LT(cv_default, 0.05) << "speed varies by " << cv_default * 100 << " %";
}

TEST(Disturbance, PumpRippleModulatesThePumpFlowAtItsFrequency) {
  RigConfig cfg = default_rig();
  cfg.pump.ripple = 0.015;
  EXPECT_NEAR(cfg.pump.ripple_frequency(), 18 * 1450.0 / 60.0, 1e-9);  // 435 Hz
  RigSimulator sim(cfg, RigModel(cfg).rest_state(40, 2e6), RigInputs{}, 0.0);
  EXPECT_TRUE(sim.time_varying());
  const double f = cfg.pump.ripple_frequency();
  EXPECT_NEAR(sim.effective_inputs(0.25 / f).pump_factor, 1.015, 1e-9);
  EXPECT_NEAR(sim.effective_inputs(0.75 / f).pump_factor, 0.985, 1e-9);
  // with ripple the mean speed of a stroke on throttle 9 stays q / S0 within 2 %
  const Trace tr = extend(cfg, 3e6, 5.0 * kLmin, false, nullptr, 0.0, 1.5);
  const size_t i = index_at(tr, 0.8), j = index_at(tr, 1.3);
  const double v = (tr.x[j] - tr.x[i]) / (tr.t[j] - tr.t[i]);
  EXPECT_NEAR(v, 5.0 * kLmin / cfg.piston_area(), 0.04 * 5.0 * kLmin / cfg.piston_area());
}

TEST(Disturbance, ScenarioDrawIsFeasibleDeterministicAndMixed) {
  const Protocol p = load_protocol_file(hctest::source_dir() + "/resources/protocols/disturbed.json");
  ASSERT_TRUE(p.scenarios.has_value());
  EXPECT_TRUE(p.whole_stroke);
  EXPECT_EQ(p.matrix().size(), 900u);
  const ScenarioMix& mix = *p.scenarios;
  std::map<ScenarioKind, int> count;
  for (const Condition& c : p.matrix()) {
    const Scenario s = draw_scenario(mix, c, scenario_seed(7, c.index));
    const Scenario again = draw_scenario(mix, c, scenario_seed(7, c.index));
    EXPECT_EQ(s.kind, again.kind);
    ++count[s.kind];
    ASSERT_EQ(s.disturbances.size(), s.kind == ScenarioKind::steady ? 0u : 1u);
    if (s.disturbances.empty()) continue;
    const Disturbance& d = s.disturbances[0];
    EXPECT_EQ(d.value(1e9) == again.disturbances[0].value(1e9), true);
    EXPECT_GE(d.at_position, mix.onset.lo);
    EXPECT_LE(d.at_position, mix.onset.hi);
    if (d.kind == Disturbance::Kind::load_step || d.kind == Disturbance::Kind::load_ramp) {
      const double end = c.load_pa + d.size;  // the load after it settles
      EXPECT_LE(end, mix.max_load + 1e-6);
      EXPECT_GE(end, mix.min_load - 1e-6);
    }
    if (s.kind == ScenarioKind::load_step_up) {
      EXPECT_GT(d.size, 0.0);
    }
    if (s.kind == ScenarioKind::load_step_down) {
      EXPECT_LT(d.size, 0.0);
    }
    // at 10 MPa there is no room for a step up of at least 1 MPa below 10.5 MPa
    if (c.load_pa > mix.max_load - mix.step_size.lo) {
      EXPECT_NE(s.kind, ScenarioKind::load_step_up);
    }
  }
  ASSERT_EQ(count.size(), 7u);
  // equal weights: each scenario near 900 / 7 = 129 (binomial sd ~10, with the infeasible
  // step-up share moved to the others)
  for (const auto& [k, n] : count) {
    EXPECT_GT(n, 80) << to_string(k);
    EXPECT_LT(n, 180) << to_string(k);
  }
}

TEST(Disturbance, ProtocolScenarioSectionRoundTripsAndNamesBadFields) {
  const std::string text = hctest::read_file(hctest::source_dir() + "/resources/protocols/disturbed.json");
  const Protocol p = parse_protocol_json(text);
  const Protocol q = parse_protocol_json(protocol_to_json(p));
  ASSERT_TRUE(q.scenarios.has_value());
  EXPECT_EQ(q.whole_stroke, p.whole_stroke);
  EXPECT_DOUBLE_EQ(q.close_at, p.close_at);
  EXPECT_DOUBLE_EQ(q.scenarios->step_size.hi, p.scenarios->step_size.hi);
  EXPECT_DOUBLE_EQ(q.scenarios->flow_rise.lo, p.scenarios->flow_rise.lo);
  EXPECT_EQ(q.scenarios->weights, p.scenarios->weights);
  auto field_of = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    try {
      parse_protocol_json(t);
    } catch (const ProtocolError& e) {
      return e.field;
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(field_of("\"size_MPa\": [1.0, 5.0]", "\"size_MPa\": [5.0, 1.0]"), "scenarios.load_step.size_MPa");
  EXPECT_EQ(field_of("\"rise_ms\": [5.0, 20.0]", "\"rise_ms\": \"fast\""), "scenarios.load_step.rise_ms");
  EXPECT_EQ(field_of("\"load_step_down\": 1", "\"load_jump\": 1"), "scenarios.weights.load_jump");
  EXPECT_EQ(field_of("\"load_path\": \"relief25\"", "\"load_path\": \"spring\""), "scenarios.load_path");
  EXPECT_EQ(field_of("\"close_at_mm\": 230.0", "\"close_at_mm\": -3"), "recording.close_at_mm");
  EXPECT_EQ(field_of("\"rms_pct\": [1.0, 5.0]", "\"rms_pct\": [1.0, 80.0]"), "scenarios.load_random.rms_pct");
}

TEST(Disturbance, WholeDisturbedStrokeCarriesItsPhasesAndScenario) {
  Protocol p = load_protocol_file(hctest::source_dir() + "/resources/protocols/disturbed.json");
  const RigConfig cfg = default_rig();
  SimulatedRig rig(cfg, 5, 30.0, 4e6);
  Condition c;
  c.index = 3;
  c.load_pa = 4e6;
  c.flow_m3s = 5.0 * kLmin;
  c.temp_c = 30.0;
  Scenario sc;
  sc.kind = ScenarioKind::load_step_up;
  Disturbance d = step(2e6, 0.01);
  d.at_position = 0.120;
  sc.disturbances.push_back(d);
  const RecordedStroke r = run_stroke(rig, c, p, &sc);
  ASSERT_EQ(r.stroke.status, StrokeStatus::complete) << r.stroke.reason;
  EXPECT_EQ(r.stroke.scenario, "load_step_up");
  const auto& s = r.stroke.samples;
  ASSERT_GT(s.size(), 200u);
  // from 0.2 s of rest before the command (20 samples at 100 Hz; the last is read at the command's
  // instant and so starts the startup phase; the 19 before it are unknown) to rest after the close
  EXPECT_LT(s.front().measured.x, 1e-3);
  for (size_t i = 0; i < 19; ++i) {
    EXPECT_EQ(s[i].phase, Phase::unknown) << i;
  }
  EXPECT_EQ(s[19].phase, Phase::startup);
  EXPECT_EQ(s.back().phase, Phase::stopping);
  EXPECT_GT(s.back().measured.x, p.close_at);
  std::map<Phase, int> n;
  double first_disturbed_x = NAN, last_disturbed_t = NAN, t_onset = NAN;
  for (const auto& x : s) {
    ++n[x.phase];
    if (x.phase == Phase::disturbed) {
      if (std::isnan(first_disturbed_x)) first_disturbed_x = x.measured.x, t_onset = x.t;
      last_disturbed_t = x.t;
    }
  }
  EXPECT_GE(n[Phase::startup], 2);
  EXPECT_GT(n[Phase::steady], 100);
  EXPECT_GT(n[Phase::stopping], 5);
  // disturbed from the onset at 120 mm until 200 ms after the 10 ms rise (21 samples at 100 Hz)
  EXPECT_NEAR(first_disturbed_x, 0.120, 0.002);
  EXPECT_NEAR(last_disturbed_t - t_onset, 0.21, 0.011);
  EXPECT_EQ(n[Phase::disturbed], 22);
  bool logged = false;
  for (const auto& e : r.events)
    logged |= e.kind == "disturbance" && e.message.find("+2.000 MPa") != std::string::npos;
  EXPECT_TRUE(logged);
}
