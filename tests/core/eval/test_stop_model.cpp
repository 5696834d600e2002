// SPDX-License-Identifier: GPL-3.0-or-later
// The learned stop model of predictive valve closing, against plants computed
// by hand: on a plant whose dead time grows with the load, a strategy that
// closes by one constant delay misses speed x (dead time - assumed), exactly;
// the stop model must find that travel from the features and stop on target
// at conditions it never saw. Also the split of disturbed runs by onset and
// the per-run CSV, checked field by field.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "eval/dataset.hpp"
#include "eval/positioning.hpp"
#include "eval/stop_model.hpp"

namespace hydrocast::eval {
namespace {

Condition cond(double flow_lmin, double load_mpa) {
  Condition c;
  c.flow_m3s = flow_lmin / 6e4;
  c.load_pa = load_mpa * 1e6;
  c.temp_c = 40.0;
  return c;
}

constexpr double kTau = 0.020;  // valve time constant [s]
double dead_of(const Condition& c) { return 0.010 + 0.004 * c.load_pa * 1e-6; }
double speed_of(const Condition& c) { return c.flow_m3s * 1000.0; }  // 6 L/min -> 0.1 m/s

std::unique_ptr<PositioningPlant> plant() {
  SyntheticPlant::Params p;
  p.tau = kTau;
  p.speed = speed_of;
  p.dead_time_of = dead_of;
  return std::make_unique<SyntheticPlant>(p);
}

LoopSettings loop() {
  LoopSettings ls;
  ls.stop_timeout = 1.0;
  ls.rest_average = 0.05;
  return ls;
}

DelayMap constant_map(double d) {
  DelayMap m;
  m.constant = d;
  return m;
}

std::vector<Condition> grid(const std::vector<double>& flows, const std::vector<double>& loads) {
  std::vector<Condition> out;
  for (double q : flows)
    for (double p : loads) out.push_back(cond(q, p));
  return out;
}

StopCollectSettings settings(int per) {
  StopCollectSettings s;
  s.approaches_per_condition = per;
  s.loop = loop();
  s.threads = 2;
  return s;
}

TEST(StopModel, CollectedTravelIsSpeedTimesTheEffectiveDelay) {
  const DelayMap map = constant_map(0.030);
  const StrategySpec base = kinematic_strategy(map, 41);
  const auto conds = grid({2.0, 4.0, 6.0}, {1.0, 5.0, 9.0});
  const auto pts = collect_stop_points(plant, conds, base.predict, map, 41, settings(3));
  ASSERT_EQ(pts.size(), conds.size() * 3);
  for (const auto& p : pts) {
    const Condition& c = conds[static_cast<std::size_t>(p.condition)];
    const double v = speed_of(c);
    // the travel as if commanded at the sample: speed x (dead time + valve constant)
    EXPECT_NEAR(p.travel, v * (dead_of(c) + kTau), 1e-6) << p.condition;
    EXPECT_NEAR(p.features.base_travel, v * 0.030, 1e-9);
    EXPECT_NEAR(p.features.z[0], v * 0.030 * 1e3, 1e-6);   // base travel [mm]
    EXPECT_NEAR(p.features.z[4], c.load_pa * 1e-6, 1e-9);  // cap pressure [MPa]
    EXPECT_TRUE(std::isnan(p.onset_lead));                 // no disturbance
    EXPECT_TRUE(p.scenario.empty());
  }
}

TEST(StopModel, LearnsTheMissingTravelAndStopsOnTargetAtUnseenConditions) {
  const DelayMap map = constant_map(0.030);
  const StrategySpec base = kinematic_strategy(map, 41);
  const auto train = grid({1.5, 2.5, 3.5, 4.5, 5.5, 6.5}, {1.0, 3.0, 5.0, 7.0, 9.0});
  const auto pts = collect_stop_points(plant, train, base.predict, map, 41, settings(4));
  const StopFit fit = fit_stop_model(pts, {4, 8}, 3);
  ASSERT_TRUE(fit.model.fitted);
  EXPECT_EQ(fit.train_points + fit.validation_points, pts.size());
  // without the correction the travel misses v * 0.004 * P (0.5 to 2.6 mm); with it far less
  EXPECT_GT(fit.base_validation_rms, 0.5e-3);
  EXPECT_LT(fit.validation_rms, 0.1 * fit.base_validation_rms);

  StrategySpec learned = base;
  learned.predict = with_stop_model(base.predict, std::make_shared<const StopModel>(fit.model), map, 41);
  auto p = plant();
  double base_err = 0, learned_err = 0;
  int n = 0;
  for (const Condition& c : grid({2.0, 4.0, 6.0}, {2.0, 6.0, 8.0})) {  // between the training grid's points
    for (double target : {0.080, 0.160}) {
      const PositioningRun a = run_positioning(*p, c, 1, target, base, loop());
      const PositioningRun b = run_positioning(*p, c, 1, target, learned, loop());
      ASSERT_TRUE(a.reached && b.reached);
      // the base's error is the analytic miss, to the plant's exactness
      EXPECT_NEAR(a.error, speed_of(c) * (dead_of(c) + kTau - 0.030), 1e-6);
      base_err += std::abs(a.error);
      learned_err += std::abs(b.error);
      ++n;
    }
  }
  EXPECT_LT(learned_err / n, 0.1 * base_err / n) << learned_err / n << " against " << base_err / n;
}

TEST(StopModel, DecisionsBeforeTheirDisturbanceAreLeftOutOfTheFit) {
  // 120 learnable points (residual 0.5 mm x feature 2) and 80 whose disturbance began after the decision
  std::vector<StopPoint> pts;
  for (int i = 0; i < 200; ++i) {
    StopPoint p;
    for (int k = 0; k < StopFeatures::kCount; ++k)
      p.features.z[static_cast<std::size_t>(k)] = (i * (k + 3)) % 17;
    p.condition = i % 20;
    const double u = p.features.z[2];
    p.travel = 0.5e-3 * u;
    if (i % 5 < 2) {
      p.onset_lead = -0.01;
      p.travel += 5e-3;  // what the decision could not know
    }
    pts.push_back(p);
  }
  const StopFit fit = fit_stop_model(pts, {4}, 1);
  EXPECT_EQ(fit.train_points + fit.validation_points, 120u);
  ASSERT_TRUE(fit.model.fitted);
  for (const auto& p : pts)
    if (!(p.onset_lead < 0)) {
      EXPECT_NEAR(fit.model.correction(p.features), p.residual(), 0.2e-3);
    }
}

// --- the disturbance-schedule oracle (position --stop-oracle) ---

constexpr double kPi = 3.14159265358979323846;

// x = 0.1 m/s * t, sampled at 1 kHz up to t_end
History ramp_history(double t_end) {
  History h;
  h.period = 0.001;
  for (int k = 1; k * 0.001 <= t_end + 1e-12; ++k) {
    Reading r;
    r.pn = r.pr = r.qs = r.temp = 0.0;
    r.x = 0.1 * (k * 0.001);
    h.push(k * 0.001, r);
  }
  return h;
}

rig::Scenario load_then_flow() {
  rig::Scenario s;
  s.kind = rig::ScenarioKind::load_step_up;
  rig::Disturbance load;  // 2 MPa, raised-cosine rise over 10 ms, from x = 100.05 mm (t = 1.001 s)
  load.kind = rig::Disturbance::Kind::load_step;
  load.size = 2e6;
  load.rise_time = 0.010;
  load.at_position = 0.10005;
  rig::Disturbance flow;  // 1 L/min, rise 50 ms, from x = 120.05 mm (t = 1.201 s)
  flow.kind = rig::Disturbance::Kind::flow_step;
  flow.size = 1.0 / 6e4;
  flow.rise_time = 0.050;
  flow.at_position = 0.12005;
  s.disturbances = {load, flow};
  return s;
}

// the raised-cosine rise, written out: size * (1 - cos(pi tau / rise)) / 2, then size
double raised(double size, double rise, double tau) {
  if (tau <= 0) return 0.0;
  return tau >= rise ? size : size * 0.5 * (1.0 - std::cos(kPi * tau / rise));
}

TEST(StopOracle, ReadsEachBegunDisturbanceAsWrittenAndNothingBeforeItsOnset) {
  const rig::Scenario s = load_then_flow();
  {  // 5 ms after the load's onset, before the flow's
    const History h = ramp_history(1.006);
    const ScheduleFeatures now = ScheduleTracker(s, StopOracle::now).at(h);
    EXPECT_NEAR(now.z[0], raised(2.0, 0.010, 0.005), 1e-9);  // 1 MPa, half way up
    EXPECT_NEAR(now.z[1], (raised(2.0, 0.010, 0.005) - 0.0) / 0.005, 1e-6);
    for (int k : {2, 3, 4, 5}) EXPECT_EQ(now.z[static_cast<std::size_t>(k)], 0.0) << k;
    const ScheduleFeatures fut = ScheduleTracker(s, StopOracle::future).at(h);
    for (int k : {0, 1, 2}) EXPECT_NEAR(fut.z[static_cast<std::size_t>(k)], 1.0, 1e-9) << k;  // settled at 2
    for (int k : {3, 4, 5}) EXPECT_EQ(fut.z[static_cast<std::size_t>(k)], 0.0) << k;
    const ScheduleFeatures none = ScheduleTracker(s, StopOracle::none).at(h);
    for (double z : none.z) EXPECT_EQ(z, 0.0);
  }
  {  // 20 ms after the flow's onset: the load has settled (rate 0), the flow is rising
    const History h = ramp_history(1.221);
    const ScheduleFeatures now = ScheduleTracker(s, StopOracle::now).at(h);
    EXPECT_NEAR(now.z[0], 2.0, 1e-9);
    EXPECT_NEAR(now.z[1], 0.0, 1e-9);
    EXPECT_NEAR(now.z[3], raised(1.0, 0.050, 0.020), 1e-9);
    EXPECT_NEAR(now.z[4], (raised(1.0, 0.050, 0.020) - raised(1.0, 0.050, 0.015)) / 0.005, 1e-6);
    const ScheduleFeatures fut = ScheduleTracker(s, StopOracle::future).at(h);
    for (int q = 0; q < 3; ++q) {
      EXPECT_NEAR(fut.z[static_cast<std::size_t>(q)], 0.0, 1e-12);
      EXPECT_NEAR(fut.z[static_cast<std::size_t>(3 + q)],
                  raised(1.0, 0.050, 0.020 + 0.020 * (q + 1)) - raised(1.0, 0.050, 0.020), 1e-9)
          << q;
    }
  }
}

TEST(StopOracle, ATrackerFedSampleBySampleAgreesWithOneFedTheWholeHistory) {
  const rig::Scenario s = load_then_flow();
  const History full = ramp_history(1.3);
  ScheduleTracker inc(s, StopOracle::now);
  History h;
  h.period = full.period;
  for (std::size_t i = 0; i < full.size(); ++i) {
    Reading r;
    r.pn = r.pr = r.qs = r.temp = 0.0;
    r.x = full.x[i];
    h.push(full.t[i], r);
    const ScheduleFeatures a = inc.at(h);
    if (i % 97 == 0 || i + 1 == full.size()) {
      const ScheduleFeatures b = ScheduleTracker(s, StopOracle::now).at(h);
      for (int k = 0; k < ScheduleFeatures::kCount; ++k)
        EXPECT_EQ(a.z[static_cast<std::size_t>(k)], b.z[static_cast<std::size_t>(k)]) << i << " " << k;
    }
  }
}

TEST(StopOracle, ParsesItsNamesAndRejectsOthers) {
  for (StopOracle o : {StopOracle::none, StopOracle::now, StopOracle::future})
    EXPECT_EQ(parse_stop_oracle(to_string(o)), o);
  try {
    parse_stop_oracle("later");
    FAIL() << "accepted 'later'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("none, now, future"), std::string::npos) << e.what();
  }
}

TEST(StopOracle, EachRunGetsAPredictorBuiltFromItsOwnSchedule) {
  // the factory sees the run's disturbances; its predictor (naive) closes as the naive strategy does
  std::vector<double> seen;
  StrategySpec s = naive_strategy();
  s.predict_with_schedule = [&seen](const rig::Scenario& sc) -> PositionPredictor {
    seen.push_back(sc.disturbances.empty() ? -1.0 : sc.disturbances[0].at_position);
    return [](const History& h) { return h.x.back(); };
  };
  s.predict = [](const History&) { return NAN; };  // never called while the factory is set
  rig::Scenario sc = load_then_flow();
  auto p = plant();
  const PositioningRun a = run_positioning(*p, cond(4.0, 5.0), 3, 0.150, s, loop(), &sc);
  const PositioningRun b = run_positioning(*p, cond(4.0, 5.0), 3, 0.150, naive_strategy(), loop(), &sc);
  const PositioningRun c = run_positioning(*p, cond(4.0, 5.0), 3, 0.150, s, loop());
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0], 0.10005);
  EXPECT_EQ(seen[1], -1.0);  // no disturbance: an empty schedule
  ASSERT_TRUE(a.reached && b.reached && c.reached);
  EXPECT_EQ(a.t_close, b.t_close);
  EXPECT_EQ(a.error, b.error);
}

TEST(StopOracle, AFitThatReadsTheScheduleLearnsWhatTheSensorsDoNotCarry) {
  // the residual is 0.4 mm x (the schedule's first feature - 2), independent of every sensor feature
  std::mt19937_64 rng(11);
  auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<StopPoint> pts;
  for (int i = 0; i < 300; ++i) {
    StopPoint p;
    for (int k = 0; k < StopFeatures::kCount; ++k)
      p.features.z[static_cast<std::size_t>(k)] = 17.0 * uniform();
    p.schedule.z[0] = 4.0 * uniform();  // 0 to 4 MPa, drawn apart from the features above
    p.condition = i % 30;
    p.onset_lead = 0.01;
    p.travel = 0.4e-3 * (p.schedule.z[0] - 2.0);  // mean 0: no constant to learn blind
    pts.push_back(p);
  }
  const StopFit blind = fit_stop_model(pts, {4}, 1);
  const StopFit sees = fit_stop_model(pts, {4}, 1, StopOracle::now);
  EXPECT_EQ(sees.model.inputs(), StopFeatures::kCount + ScheduleFeatures::kCount);
  ASSERT_TRUE(sees.model.fitted);
  EXPECT_LT(sees.validation_rms, 0.1 * sees.base_validation_rms);
  EXPECT_GT(blind.validation_rms, 0.8 * blind.base_validation_rms);
  const nlohmann::json j = stop_fit_json(sees);
  EXPECT_EQ(j["oracle"], "now");
  EXPECT_EQ(j["features"].size(), static_cast<std::size_t>(sees.model.inputs()));
}

PositioningRun run(Strategy s, double target, double onset, double x_close, double error) {
  PositioningRun r;
  r.condition = cond(6.0, 5.0);
  r.target = target;
  r.strategy = s;
  r.reached = true;
  r.scenario = "load_step_up";
  r.onset_position = onset;
  r.x_true_at_close = x_close;
  r.error = error;
  return r;
}

TEST(StopModel, DisturbedRunsSplitByWhenTheDisturbanceStarted) {
  // approach at 100 mm: onset at 95 mm, before the kinematic close at 99 mm; at 150 mm: onset after it
  const std::vector<PositioningRun> runs = {run(Strategy::naive, 0.100, 0.095, 0.1000, 2e-3),
                                            run(Strategy::kinematic, 0.100, 0.095, 0.0990, 0.4e-3),
                                            run(Strategy::model, 0.100, 0.095, 0.0991, 0.2e-3),
                                            run(Strategy::naive, 0.150, 0.1495, 0.1500, 3e-3),
                                            run(Strategy::kinematic, 0.150, 0.1495, 0.1490, -0.5e-3),
                                            run(Strategy::model, 0.150, 0.1495, 0.1489, 0.6e-3)};
  const nlohmann::json d = summarize_disturbed(runs, LoadTerciles::of({5e6}), 3);
  const auto& before = d["onset_before_close"];
  const auto& during = d["onset_during_stop"];
  EXPECT_EQ(before["runs_per_strategy"].get<int>(), 1);
  EXPECT_EQ(during["runs_per_strategy"].get<int>(), 1);
  EXPECT_NEAR(before["strategies"]["model"]["mean_mm"].get<double>(), 0.2, 1e-9);
  EXPECT_NEAR(before["model_over_kinematic"].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(during["strategies"]["kinematic"]["mean_mm"].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(during["model_over_kinematic"].get<double>(), 1.2, 1e-9);
  EXPECT_NEAR(d["model_over_kinematic"].get<double>(), 0.8 / 0.9, 1e-9);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

TEST(StopModel, RunsCsvHoldsEveryRunWithItsUnits) {
  PositioningRun steady = run(Strategy::kinematic, 0.100, NAN, 0.099, 0.123e-3);
  steady.scenario.clear();
  steady.x_rest = 0.100123;
  const PositioningRun dist = run(Strategy::model, 0.150, 0.1495, 0.149, -0.25e-3);
  std::stringstream out;
  write_runs_csv(out, {steady, dist});
  std::string header, a, b, extra;
  std::getline(out, header);
  std::getline(out, a);
  std::getline(out, b);
  EXPECT_FALSE(std::getline(out, extra));
  const auto h = split(header), fa = split(a), fb = split(b);
  ASSERT_EQ(fa.size(), h.size());
  ASSERT_EQ(fb.size(), h.size());
  auto col = [&](const std::vector<std::string>& row, const std::string& name) {
    for (std::size_t i = 0; i < h.size(); ++i)
      if (h[i] == name) return row[i];
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  EXPECT_EQ(col(fa, "strategy"), "kinematic");
  EXPECT_EQ(col(fa, "scenario"), "");
  EXPECT_EQ(col(fa, "onset_mm"), "");
  EXPECT_NEAR(std::stod(col(fa, "error_mm")), 0.123, 1e-6);
  EXPECT_NEAR(std::stod(col(fa, "x_rest_mm")), 100.123, 1e-6);
  EXPECT_NEAR(std::stod(col(fa, "load_mpa")), 5.0, 1e-12);
  EXPECT_EQ(col(fb, "scenario"), "load_step_up");
  EXPECT_NEAR(std::stod(col(fb, "onset_mm")), 149.5, 1e-6);
  EXPECT_NEAR(std::stod(col(fb, "target_mm")), 150.0, 1e-9);
  EXPECT_NEAR(std::stod(col(fb, "error_mm")), -0.25, 1e-6);
}

}  // namespace
}  // namespace hydrocast::eval
