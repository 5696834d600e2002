// SPDX-License-Identifier: GPL-3.0-or-later
// The positioning experiment pinned by cases computed by hand: a plant at
// constant speed with a dead time plus first-order valve overshoots by
// speed * (dead time + time constant) after a close, so every strategy's
// stop error follows from the closing rule alone.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "eval/dataset.hpp"
#include "eval/positioning.hpp"
#include "rig/rig_config.hpp"

namespace hydrocast::eval {
namespace {

Condition cond(double flow_lmin, double load_mpa = 5.0) {
  Condition c;
  c.index = 0;
  c.flow_m3s = flow_lmin / 6e4;
  c.load_pa = load_mpa * 1e6;
  c.temp_c = 40.0;
  return c;
}

SyntheticPlant::Params params(double dead, double tau) {
  SyntheticPlant::Params p;
  p.dead_time = dead;
  p.tau = tau;
  p.speed = [](const Condition& c) { return c.flow_m3s * 1000.0; };  // 6 L/min -> 0.1 m/s
  return p;
}

LoopSettings loop() {
  LoopSettings ls;
  ls.stop_timeout = 1.0;
  return ls;
}

TEST(Positioning, NaiveOvershootIsSpeedTimesEffectiveDelay) {
  // 0.1 m/s, 10 ms dead time + 20 ms valve: 0.1 * 0.030 = 3.0 mm past the target
  SyntheticPlant plant(params(0.010, 0.020));
  for (double target : {0.050, 0.1234, 0.200}) {
    const PositioningRun r = run_positioning(plant, cond(6.0), 1, target, naive_strategy(), loop());
    ASSERT_TRUE(r.reached);
    EXPECT_TRUE(r.stopped);
    EXPECT_NEAR(r.error, 3.0e-3, 1e-7) << target;
    EXPECT_NEAR(r.error_true, 3.0e-3, 1e-7);
    EXPECT_NEAR(r.t_close, target / 0.1, 1e-9);  // closed between samples at the crossing
  }
  // half the speed, half the overshoot
  const PositioningRun r = run_positioning(plant, cond(3.0), 1, 0.1, naive_strategy(), loop());
  EXPECT_NEAR(r.error, 1.5e-3, 1e-7);
}

TEST(Positioning, WithoutInterpolationTheCloseWaitsForTheSample) {
  // target crossed 0.4 ms before a sample: the close comes at the sample, 0.4 ms * 0.1 m/s later
  SyntheticPlant plant(params(0.010, 0.020));
  LoopSettings ls = loop();
  ls.interpolate = false;
  const PositioningRun r = run_positioning(plant, cond(6.0), 1, 0.10006, naive_strategy(), ls);
  EXPECT_NEAR(r.t_close, 1.001, 1e-9);
  EXPECT_NEAR(r.error, 3.0e-3 + 0.04e-3, 1e-7);
}

TEST(Positioning, KinematicWithTheRightDelayStopsOnTarget) {
  SyntheticPlant plant(params(0.010, 0.020));
  const PositioningRun r = run_positioning(plant, cond(6.0), 1, 0.150, kinematic_strategy(0.030, 41), loop());
  EXPECT_NEAR(r.error, 0.0, 1e-7);
  // a delay 10 ms short leaves 0.1 m/s * 10 ms = 1 mm of overshoot
  const PositioningRun s = run_positioning(plant, cond(6.0), 1, 0.150, kinematic_strategy(0.020, 41), loop());
  EXPECT_NEAR(s.error, 1.0e-3, 1e-7);
}

TEST(Positioning, PredictorLatencyCountsAsDelay) {
  // a perfect predictor of the position 30 ms ahead, 2.5 ms late: 0.1 m/s * 2.5 ms = 0.25 mm over
  SyntheticPlant plant(params(0.010, 0.020));
  StrategySpec s;
  s.kind = Strategy::model;
  s.predict = [](const History& h) { return h.x.back() + 0.1 * 0.030; };
  s.fixed_latency = 0.0025;
  const PositioningRun r = run_positioning(plant, cond(6.0), 1, 0.100, s, loop());
  EXPECT_NEAR(r.error, 0.25e-3, 1e-7);
  EXPECT_DOUBLE_EQ(r.latency_max, 0.0025);
}

TEST(Positioning, MeasuredErrorAndTrueErrorDifferByTheSensorOffset) {
  SyntheticPlant::Params p = params(0.010, 0.020);
  p.offset = 0.2e-3;  // the sensor reads 0.2 mm high: naive stops 0.2 mm short in truth
  SyntheticPlant plant(p);
  const PositioningRun r = run_positioning(plant, cond(6.0), 1, 0.100, naive_strategy(), loop());
  EXPECT_NEAR(r.error, 3.0e-3, 1e-7);
  EXPECT_NEAR(r.error_true, 2.8e-3, 1e-7);
}

TEST(Positioning, CalibrationRecoversTheEffectiveDelay) {
  SyntheticPlant plant(params(0.015, 0.025));
  const Calibration c = calibrate_stopping_delay(plant, {cond(2.0), cond(4.0), cond(6.0)}, 1, 0.120, loop());
  ASSERT_EQ(c.points.size(), 3u);
  EXPECT_NEAR(c.delay, 0.040, 1e-6);
  EXPECT_NEAR(c.delay_true, 0.040, 1e-6);
  EXPECT_NEAR(c.points[0].speed, 2.0 / 6e4 * 1000.0, 1e-9);
  EXPECT_LT(c.rms_residual, 1e-7);  // the valve's exponential tail still creeps at the stop criterion
  EXPECT_NEAR(c.max_delay - c.min_delay, 0.0, 1e-5);
}

TEST(Positioning, QuantisedSensorStaysWithinItsResolution) {
  SyntheticPlant::Params p = params(0.010, 0.020);
  p.resolution = 0.01e-3;
  SyntheticPlant plant(p);
  const PositioningRun r = run_positioning(plant, cond(5.0), 1, 0.100, kinematic_strategy(0.030, 41), loop());
  EXPECT_NEAR(r.error, 0.0, 0.01e-3);
  EXPECT_NEAR(r.error_true, 0.0, 0.01e-3);
}

TEST(Positioning, AbsStatsByHand) {
  // |v| sorted: 1 2 3 4 5; p95 rank 0.95 * 4 = 3.8 -> 4 + 0.8 * (5 - 4) = 4.8
  const AbsStats s = abs_stats({-3.0, 1.0, 5.0, -2.0, 4.0, NAN});
  EXPECT_EQ(s.n, 5u);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_NEAR(s.p95, 4.8, 1e-12);
}

TEST(Positioning, LoadTercilesSplitDistinctLoadsInThree) {
  const LoadTerciles t = LoadTerciles::of({1.5e6, 2e6, 2.5e6, 3e6, 3.5e6, 4e6, 4e6});
  EXPECT_EQ(t.regime(1.5e6), 0);
  EXPECT_EQ(t.regime(2e6), 0);
  EXPECT_EQ(t.regime(2.5e6), 1);
  EXPECT_EQ(t.regime(3e6), 1);
  EXPECT_EQ(t.regime(3.5e6), 2);
  EXPECT_EQ(t.regime(4e6), 2);
}

TEST(Positioning, ExperimentSummaryByHand) {
  // loads 2 / 5 / 8 MPa, one target, 0.05 m/s: naive 1.5 mm, kinematic with the
  // right delay 0, model with a delay 5 ms short 0.25 mm
  auto make = [] { return std::make_unique<SyntheticPlant>(params(0.010, 0.020)); };
  StrategySpec m = kinematic_strategy(0.025, 41);
  m.kind = Strategy::model;
  ExperimentSettings es;
  es.targets = {0.100};
  es.loop = loop();
  es.threads = 2;
  const std::vector<Condition> cs = {cond(3.0, 2.0), cond(3.0, 5.0), cond(3.0, 8.0)};
  const auto runs = run_experiment(make, cs, {naive_strategy(), kinematic_strategy(0.030, 41), m}, es);
  ASSERT_EQ(runs.size(), 9u);
  const nlohmann::json j = summarize(runs, LoadTerciles::of({2e6, 5e6, 8e6}));
  EXPECT_NEAR(j["strategies"]["naive"]["mean_mm"].get<double>(), 1.5, 1e-4);
  EXPECT_NEAR(j["strategies"]["kinematic"]["max_mm"].get<double>(), 0.0, 1e-4);
  EXPECT_NEAR(j["strategies"]["model"]["p95_mm"].get<double>(), 0.25, 1e-4);
  EXPECT_NEAR(j["regimes"]["high"]["naive"]["mean_mm"].get<double>(), 1.5, 1e-4);
  EXPECT_EQ(j["regimes"]["low"]["model"]["n"].get<int>(), 1);
  EXPECT_NEAR(j["true"]["strategies"]["naive"]["mean_mm"].get<double>(), 1.5, 1e-4);
  ASSERT_EQ(j["conditions"].size(), 3u);
  EXPECT_NEAR(j["conditions"][0]["model_minus_kinematic_mm"].get<double>(), 0.25, 1e-4);
  EXPECT_TRUE(j["checks"]["model_never_worse_than_naive_per_condition"].get<bool>());
  EXPECT_FALSE(j["checks"]["model_mean_le_0_05_mm"].get<bool>());
  EXPECT_NEAR(j["checks"]["model_over_naive"].get<double>(), 0.25 / 1.5, 1e-4);
}

// --- the stopping-delay map ----------------------------------------------------

/// Dead time in the span of the map's features: 10 ms + 4 ms L/min / Q - 1 ms/MPa * P
/// (Q the measured flow of the plant, speed x piston area).
double dead_time_by_hand(const Condition& c) {
  const double q_meas_lmin = c.flow_m3s * 1000.0 * std::numbers::pi * 0.025 * 0.025 * 6e4;
  return 0.010 + 0.004 / q_meas_lmin - 0.001 * c.load_pa * 1e-6;
}

SyntheticPlant::Params varying_params() {
  SyntheticPlant::Params p = params(0.010, 0.020);
  p.dead_time_of = dead_time_by_hand;
  return p;
}

std::vector<Condition> grid() {
  std::vector<Condition> cs;
  for (double load : {2.0, 5.0, 8.0})
    for (double flow : {2.0, 3.0, 4.0, 6.0})
      for (double temp : {30.0, 45.0}) {
        Condition c = cond(flow, load);
        c.temp_c = temp;
        cs.push_back(c);
      }
  return cs;  // 24 = 3 points per feature
}

TEST(Positioning, DelayMapRecoversAConditionDependentDelay) {
  SyntheticPlant plant(varying_params());
  const Calibration cal = calibrate_stopping_delay(plant, grid(), 1, 0.120, loop());
  ASSERT_TRUE(cal.map.fitted());
  EXPECT_LT(cal.map_rms_residual, 1e-7);
  EXPECT_GT(cal.rms_residual, 1e-5);  // one constant delay cannot fit these points
  // at a condition the calibration did not see: the map's delay is the plant's
  Condition c = cond(5.0, 6.5);
  c.temp_c = 38.0;
  plant.prepare(c, 1);
  CommandState st;
  st.pn = c.load_pa;
  st.qs = c.flow_m3s * 1000.0 * std::numbers::pi * 0.025 * 0.025;
  st.temp = c.temp_c;
  EXPECT_NEAR(cal.map(st), plant.effective_delay(c), 1e-6);
}

TEST(Positioning, DelayMapJsonRoundTripAndErrors) {
  SyntheticPlant plant(varying_params());
  const Calibration cal = calibrate_stopping_delay(plant, grid(), 1, 0.120, loop());
  ASSERT_TRUE(cal.map.fitted());
  const nlohmann::json j = delay_map_to_json(cal.map);
  // from the object itself and from a whole position --json output
  for (const nlohmann::json& in : {j, nlohmann::json{{"calibration", {{"delay_map", j}}}}}) {
    const DelayMap m = delay_map_from_json(nlohmann::json::parse(in.dump()));
    ASSERT_EQ(m.w.size(), cal.map.w.size());
    for (std::size_t i = 0; i < m.w.size(); ++i) EXPECT_NEAR(m.w[i], cal.map.w[i], 1e-15);
    EXPECT_NEAR(m.lo, cal.map.lo, 1e-15);
    EXPECT_NEAR(m.hi, cal.map.hi, 1e-15);
    CommandState st;
    st.pn = 6.5e6;
    st.qs = 1e-4;
    st.temp = 38.0;
    EXPECT_NEAR(m(st), cal.map(st), 1e-12);
  }
  auto error_of = [](const nlohmann::json& in) {
    try {
      delay_map_from_json(in);
    } catch (const EvalError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  nlohmann::json bad = j;
  bad["coefficients_ms"][3] = "x";
  EXPECT_NE(error_of(bad).find("coefficients_ms[3]"), std::string::npos);
  bad = j;
  bad["features"][7] = "Q";
  EXPECT_NE(error_of(bad).find("features[7]"), std::string::npos);
  bad = j;
  bad["fitted"] = false;
  EXPECT_NE(error_of(bad).find("fitted"), std::string::npos);
  EXPECT_NE(error_of(nlohmann::json{{"strategies", 1}}).find("no stopping-delay map"), std::string::npos);
}

TEST(Positioning, TooFewConditionsLeaveTheMapConstant) {
  SyntheticPlant plant(varying_params());
  std::vector<Condition> few = grid();
  few.resize(23);
  const Calibration cal = calibrate_stopping_delay(plant, few, 1, 0.120, loop());
  EXPECT_FALSE(cal.map.fitted());
  EXPECT_TRUE(std::isnan(cal.map_rms_residual));
  EXPECT_DOUBLE_EQ(cal.map(CommandState{}), cal.delay);
}

TEST(Positioning, KinematicWithTheMapStopsOnTargetWhereOneDelayCannot) {
  SyntheticPlant plant(varying_params());
  const Calibration cal = calibrate_stopping_delay(plant, grid(), 1, 0.120, loop());
  for (const Condition& c : {cond(5.0, 6.5), cond(2.5, 3.0)}) {
    const double v = c.flow_m3s * 1000.0;
    const PositioningRun m = run_positioning(plant, c, 1, 0.150, kinematic_strategy(cal.map, 41), loop());
    EXPECT_NEAR(m.error, 0.0, 1e-6);
    // one delay: the overshoot is v * (the condition's delay - the calibrated delay)
    const PositioningRun k = run_positioning(plant, c, 1, 0.150, kinematic_strategy(cal.delay, 41), loop());
    EXPECT_NEAR(k.error, v * (plant.effective_delay(c) - cal.delay), 1e-6);
    EXPECT_GT(std::abs(k.error), 2e-5);
  }
}

TEST(Positioning, PredictionScaledToTheMapsDelayStopsOnTarget) {
  // a perfect predictor of the position 30 ms ahead, scaled to the state's delay
  SyntheticPlant plant(varying_params());
  const Calibration cal = calibrate_stopping_delay(plant, grid(), 1, 0.120, loop());
  const Condition c = cond(5.0, 6.5);
  const double v = c.flow_m3s * 1000.0;
  StrategySpec s;
  s.kind = Strategy::model;
  s.predict = scale_to_delay([v](const History& h) { return h.x.back() + v * 0.030; }, 0.030, cal.map, 41);
  const PositioningRun r = run_positioning(plant, c, 1, 0.100, s, loop());
  EXPECT_NEAR(r.error, 0.0, 1e-6);
  // unscaled it closes at its own horizon: v * (delay - 30 ms) over
  s.predict = [v](const History& h) { return h.x.back() + v * 0.030; };
  const PositioningRun u = run_positioning(plant, c, 1, 0.100, s, loop());
  EXPECT_NEAR(u.error, v * (plant.effective_delay(c) - 0.030), 1e-6);
}

TEST(Positioning, TwinNaiveOvershootsByItsCalibratedDelay) {
  // on the digital twin at one condition: the naive stop error is the
  // calibrated overshoot (speed * delay) of the same condition, and the
  // kinematic strategy with that delay removes most of it
  TwinPlant plant(rig::default_rig());
  Condition c;
  c.index = 0;
  c.load_pa = 4e6;
  c.flow_m3s = 6.0 / 6e4;
  c.temp_c = 30.0;
  LoopSettings ls;
  const Calibration cal = calibrate_stopping_delay(plant, {c}, 3, 0.080, ls);
  ASSERT_GT(cal.delay, 0.0);
  EXPECT_LT(cal.delay, 0.1);  // well under 100 ms for docs/rig.md's valve
  const PositioningRun n = run_positioning(plant, c, 5, 0.100, naive_strategy(), ls);
  ASSERT_TRUE(n.reached);
  EXPECT_TRUE(n.stopped);
  EXPECT_NEAR(n.error, cal.points[0].overshoot, 0.1 * cal.points[0].overshoot);
  const PositioningRun k = run_positioning(plant, c, 5, 0.100, kinematic_strategy(cal.delay, 41), ls);
  EXPECT_LT(std::abs(k.error), 0.1 * n.error);
  // measured and true stop positions differ by the sensor's error at rest
  EXPECT_NEAR(n.error - n.error_true, n.x_rest - n.x_rest_true, 1e-12);
}

TEST(Positioning, ApproachDisturbancesStartInTheLast200msBeforeTheTarget) {
  rig::ScenarioMix mix;
  Condition a = cond(6.0, 4.0), b = cond(3.0, 8.0);
  b.index = 1;
  const auto draw =
      approach_disturbances(mix, {{a, "load_step_down"}, {b, ""}}, rig::default_rig().piston_area());
  const double v = a.flow_m3s / rig::default_rig().piston_area();
  for (std::uint64_t seed = 1; seed < 40; ++seed) {
    const rig::Scenario s = draw(a, 0.150, seed);
    ASSERT_EQ(s.kind, rig::ScenarioKind::load_step_down);
    ASSERT_EQ(s.disturbances.size(), 1u);
    const rig::Disturbance& d = s.disturbances[0];
    EXPECT_LE(d.at_position, 0.150);
    EXPECT_GE(d.at_position, 0.150 - 0.2 * v);
    EXPECT_LT(d.size, 0.0);
    EXPECT_GE(4e6 + d.size, mix.min_load - 1e-6);
    // the same seed gives the same disturbance (every strategy of an approach meets the same one)
    EXPECT_EQ(draw(a, 0.150, seed).disturbances[0].at_position, d.at_position);
    EXPECT_TRUE(draw(b, 0.150, seed).disturbances.empty());  // a steady condition stays steady
  }
}

TEST(Positioning, TwinApproachWithALoadStepCarriesItsScenario) {
  // a load step of +2 MPa armed 10 mm before the target: the run is labelled
  // with its scenario, and the extra load slows the piston (the load cylinder
  // pushes harder, throttle 9 passes less), so the naive strategy, which closes
  // at the target whatever the speed, overshoots less than without it
  TwinPlant plant(rig::default_rig());
  Condition c = cond(6.0, 3.0);
  LoopSettings ls;
  const PositioningRun steady = run_positioning(plant, c, 5, 0.100, naive_strategy(), ls);
  rig::Scenario sc;
  sc.kind = rig::ScenarioKind::load_step_up;
  rig::Disturbance d;
  d.kind = rig::Disturbance::Kind::load_step;
  d.size = 2e6;
  d.rise_time = 0.01;
  d.at_position = 0.090;
  sc.disturbances.push_back(d);
  const PositioningRun hit = run_positioning(plant, c, 5, 0.100, naive_strategy(), ls, &sc);
  EXPECT_EQ(steady.scenario, "");
  EXPECT_EQ(hit.scenario, "load_step_up");
  ASSERT_TRUE(hit.reached && steady.reached);
  EXPECT_LT(hit.speed_at_close, 0.97 * steady.speed_at_close);
  EXPECT_LT(hit.error, steady.error);
  EXPECT_GT(hit.t_close, steady.t_close);
}

}  // namespace
}  // namespace hydrocast::eval
