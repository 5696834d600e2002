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
#include <sstream>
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
