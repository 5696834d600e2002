// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of core/eval and core/predict/reference: splits, rows, lag, pick
// rules, baselines, metrics against hand values and second implementations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "eval/baselines.hpp"
#include "eval/dataset.hpp"
#include "eval/metrics.hpp"
#include "eval/pipeline.hpp"
#include "eval/search.hpp"
#include "eval/split.hpp"
#include "nn/errors.hpp"
#include "nn/random.hpp"
#include "physics/flow_balance.hpp"
#include "predict/model_file.hpp"
#include "predict/realtime.hpp"
#include "predict/reference.hpp"

using namespace hydrocast;
using namespace hydrocast::eval;

namespace {

// Synthetic strokes: constant speed from the flow, pressures from the load,
// slight temperature drift, sensor noise; true displacement kept.
std::vector<Stroke> synthetic_strokes(int n, std::uint64_t seed, int samples = 160) {
  const rig::RigConfig rig = rig::default_rig();
  const double s0 = rig.piston_area();
  nn::Rng rng(seed);
  std::vector<Stroke> out;
  for (int k = 0; k < n; ++k) {
    Stroke s;
    s.id = k + 1;
    s.status = StrokeStatus::complete;
    const double q = 3e-5 + 7e-5 * ((k * 7) % 11) / 10.0;
    const double load = 1.5e6 + 8.5e6 * ((k * 5) % 13) / 12.0;
    const double temp = 24.0 + 16.0 * (k % 3) / 2.0;
    double x = 0.006;
    for (int i = 0; i < samples; ++i) {
      Sample p;
      p.t = 0.01 * i;
      const double ramp = std::min(1.0, 0.2 + i / 30.0);
      const double v = ramp * q / s0;
      x += v * 0.01;
      p.truth = {load + 2e4 * std::sin(i / 7.0), 2e5 + 1e4 * std::cos(i / 5.0), ramp * q, temp + 0.002 * i,
                 x};
      p.measured = p.truth;
      p.measured.pn += nn::uniform(rng, -5e3, 5e3);
      p.measured.pr += nn::uniform(rng, -5e3, 5e3);
      p.measured.qs =
          (i >= 2 ? std::min(1.0, 0.2 + (i - 2) / 30.0) : 0.2) * q + nn::uniform(rng, -2e-7, 2e-7);
      p.measured.temp += nn::uniform(rng, -0.01, 0.01);
      p.measured.x = std::round((x + nn::uniform(rng, -3e-6, 3e-6)) / 1e-5) * 1e-5;
      s.samples.push_back(p);
    }
    out.push_back(s);
  }
  return out;
}

/// Every network of two models equal bit for bit (cascade, single BP, the ensemble's stage 3).
void expect_same_networks(const predict::Model& a, const predict::Model& b) {
  EXPECT_EQ(a.cascade.stage1.net, b.cascade.stage1.net);
  EXPECT_EQ(a.cascade.stage2.net, b.cascade.stage2.net);
  EXPECT_EQ(a.cascade.stage3.net, b.cascade.stage3.net);
  EXPECT_EQ(a.single_bp.net, b.single_bp.net);
  for (std::size_t g = 0; g < 3; ++g)
    EXPECT_EQ(a.ensemble.members[g].stage3.net, b.ensemble.members[g].stage3.net);
}

TrainOptions tiny_options() {
  TrainOptions t;
  t.search = "quick";
  t.quick_folds = 2;
  t.quick_grid = {3};
  t.preset = "lm";
  t.trainer.lm.epochs = 15;
  t.search_stride = 0.3;
  t.rows.stride = 0.1;
  t.search_single = false;
  t.threads = 2;
  return t;
}

}  // namespace

TEST(Split, SixTwoTwoByStrokeDisjointAndComplete) {
  const StrokeSplit s = split_strokes(100, 5);
  EXPECT_EQ(s.train.size(), 60u);
  EXPECT_EQ(s.validation.size(), 20u);
  EXPECT_EQ(s.test.size(), 20u);
  std::set<int> all(s.train.begin(), s.train.end());
  all.insert(s.validation.begin(), s.validation.end());
  all.insert(s.test.begin(), s.test.end());
  EXPECT_EQ(all.size(), 100u);
  EXPECT_EQ(split_strokes(100, 5).test, s.test);  // reproducible
  EXPECT_NE(split_strokes(100, 6).test, s.test);
  EXPECT_THROW(split_strokes(2, 1), EvalError);
}

TEST(Split, KFoldCoversEveryStrokeOnce) {
  std::vector<int> v;
  for (int i = 0; i < 23; ++i) v.push_back(i * 2);
  const auto f = kfold(v, 10, 3);
  ASSERT_EQ(f.size(), 10u);
  std::multiset<int> seen;
  for (const auto& g : f) {
    EXPECT_GE(g.size(), 2u);
    EXPECT_LE(g.size(), 3u);
    seen.insert(g.begin(), g.end());
  }
  EXPECT_EQ(std::vector<int>(seen.begin(), seen.end()), v);
  EXPECT_THROW(kfold(std::vector<int>(9, 1), 10, 1), EvalError);
  EXPECT_EQ(complement({1, 2, 3, 4}, {2, 4}), (std::vector<int>{1, 3}));
}

TEST(Metrics, HandValues) {
  // errors 1, -2, 0, 1 on ref 1..4: MAE 1, RMSE sqrt(6/4), max 2, R2 = 1 - 6/5
  const Metrics m = compute_metrics({2, 0, 3, 5}, {1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(m.mae, 1.0);
  EXPECT_DOUBLE_EQ(m.rmse, std::sqrt(1.5));
  EXPECT_DOUBLE_EQ(m.max, 2.0);
  EXPECT_DOUBLE_EQ(m.r2, 1.0 - 6.0 / 5.0);
  EXPECT_EQ(m.n, 4u);
  const auto j = metrics_json(compute_metrics({1e-6}, {0.0}), 0.25);
  EXPECT_NEAR(j["mae_um"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(j["rmse_pct_stroke"].get<double>(), 4e-4, 1e-12);
}

TEST(Rows, FeaturesTargetsAndLagShift) {
  const auto strokes = synthetic_strokes(3, 1);
  const CampaignData d = make_campaign(strokes, rig::default_rig());
  EXPECT_NEAR(d.sample_period, 0.01, 1e-12);
  RowSettings rs;
  rs.lag = 2;
  const auto rows = build_rows(d, {1}, rs);
  ASSERT_FALSE(rows.empty());
  const auto& s = strokes[1].samples;
  const Row& r = rows[1];
  EXPECT_EQ(r.i, 19 + 10);  // history 20 -> first t0 at 19, stride 10 samples
  EXPECT_EQ(r.f.x, s[29].measured.x);
  EXPECT_EQ(r.f.dx, s[29].measured.x - s[24].measured.x);
  EXPECT_EQ(r.qs0, s[31].measured.qs);
  EXPECT_EQ(r.qs1, s[41].measured.qs);
  EXPECT_EQ(r.x1, s[39].measured.x);
  EXPECT_EQ(r.x1_true, s[39].truth.x);
  // last row leaves horizon + max_lag samples
  EXPECT_LT(rows.back().i + 10 + 10, 160);
  EXPECT_THROW(
      [&] {
        RowSettings b = rs;
        b.horizon = 0.105;
        build_rows(d, {0}, b);
      }(),
      EvalError);
}

TEST(Rows, NanInDataIsAClearError) {
  auto strokes = synthetic_strokes(3, 1);
  strokes[2].samples[50].measured.qs = kNaN;
  const CampaignData d = make_campaign(strokes, rig::default_rig());
  try {
    build_rows(d, {0, 1, 2}, RowSettings{});
    FAIL() << "expected EvalError";
  } catch (const EvalError& e) {
    EXPECT_NE(std::string(e.what()).find("stroke 3, sample 50"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("qs"), std::string::npos);
  }
  RowSettings skip;
  skip.skip_nonfinite = true;
  const auto rows = build_rows(d, {2}, skip);
  for (const Row& r : rows) EXPECT_TRUE(r.i + 20 < 50 || r.i - 19 > 50);
  EXPECT_LT(rows.size(), build_rows(d, {1}, skip).size());
}

TEST(Rows, EmptyCampaignAndConstantChannelAreClearErrors) {
  EXPECT_THROW(make_campaign({}, rig::default_rig()), EvalError);
  auto strokes = synthetic_strokes(12, 2);
  for (auto& s : strokes)
    for (auto& p : s.samples) p.measured.temp = 24.0;
  const CampaignData d = make_campaign(strokes, rig::default_rig());
  try {
    train_model(d, tiny_options());
    FAIL() << "expected EvalError";
  } catch (const EvalError& e) {
    EXPECT_NE(std::string(e.what()).find("'T' is constant"), std::string::npos) << e.what();
  }
  // fewer strokes than folds
  TrainOptions t = tiny_options();
  t.quick_folds = 10;
  try {
    train_model(make_campaign(synthetic_strokes(6, 1), rig::default_rig()), t);
    FAIL() << "expected EvalError";
  } catch (const EvalError& e) {
    EXPECT_NE(std::string(e.what()).find("10-fold cross-validation needs at least 10"), std::string::npos)
        << e.what();
  }
  // NaN in a measured channel through the whole pipeline
  auto nan_strokes = synthetic_strokes(12, 2);
  for (auto& s : nan_strokes) s.samples[60].measured.pn = kNaN;
  try {
    train_model(make_campaign(nan_strokes, rig::default_rig()), tiny_options());
    FAIL() << "expected EvalError";
  } catch (const EvalError& e) {
    EXPECT_NE(std::string(e.what()).find("measured channel pn is not a finite number"), std::string::npos)
        << e.what();
  }
  // a log without a flow meter (imported with the flow missing) with the default, flow-reading options:
  // refused, saying what needs the flow and what would do without it
  auto no_flow = synthetic_strokes(12, 2);
  for (auto& s : no_flow)
    for (auto& x : s.samples) x.measured.qs = kNaN;
  try {
    train_model(make_campaign(no_flow, rig::default_rig()), tiny_options());
    FAIL() << "expected EvalError";
  } catch (const EvalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no flow readings"), std::string::npos) << m;
    EXPECT_NE(m.find("--flow-target theoretical"), std::string::npos) << m;
    EXPECT_NE(m.find("--single-inputs cascade"), std::string::npos) << m;
    EXPECT_NE(m.find("eq. 17"), std::string::npos) << m;
  }
}

TEST(Model, WithoutAFlowMeterTheTheoreticalTargetTrainsTheSameNetworks) {
  // with the theoretical stage-1 target (eq. 20) and the cascade's inputs for the single network, nothing
  // the networks learn reads the measured flow: a campaign whose flow readings are removed trains the same
  // networks bit for bit; eq. 17 and the oracle, which read it, are left out and said to be
  auto with = synthetic_strokes(12, 7);
  auto without = with;
  for (auto& s : without)
    for (auto& p : s.samples) p.measured.qs = kNaN;
  TrainOptions t = tiny_options();
  t.rows.flow_target = FlowTarget::Theoretical;
  t.single_inputs = "cascade";
  const CampaignData dw = make_campaign(with, rig::default_rig()),
                     dn = make_campaign(without, rig::default_rig());
  EXPECT_TRUE(has_flow_readings(dw));
  EXPECT_FALSE(has_flow_readings(dn));
  const auto a = train_model(dw, t);
  const auto b = train_model(dn, t);
  expect_same_networks(a.model, b.model);
  // the flow is not in the envelope of a model that never read it
  EXPECT_EQ(std::count(b.model.envelope.names.begin(), b.model.envelope.names.end(), "qs"), 0);
  EXPECT_EQ(std::count(a.model.envelope.names.begin(), a.model.envelope.names.end(), "qs"), 1);
  // evaluated: the same metrics for every network, no eq. 17 or oracle, and why
  RobustnessOptions ro;
  ro.repetitions = 2;
  const nlohmann::json ja = evaluate_model(dw, a.model, ro), jb = evaluate_model(dn, b.model, ro);
  for (const char* n : {"cascade", "ensemble", "single_bp", "kinematic"})
    EXPECT_EQ(ja["models"][n]["measured"]["rmse_um"], jb["models"][n]["measured"]["rmse_um"]) << n;
  EXPECT_TRUE(ja["models"].contains("eq17") && ja["models"].contains("oracle"));
  EXPECT_FALSE(jb["models"].contains("eq17") || jb["models"].contains("oracle"));
  EXPECT_TRUE(jb["left_out"].contains("eq17") && jb["left_out"].contains("oracle"));
  // a model trained on the measured flow cannot be evaluated on a campaign without it
  EXPECT_THROW(evaluate_model(dn, train_model(dw, tiny_options()).model, ro), EvalError);
}

TEST(Lag, CrossCorrelationFindsTheShift) {
  const rig::RigConfig rig = rig::default_rig();
  const double s0 = rig.piston_area();
  std::vector<Stroke> strokes;
  nn::Rng rng(4);
  for (int k = 0; k < 4; ++k) {
    Stroke s;
    s.id = k + 1;
    s.status = StrokeStatus::complete;
    std::vector<double> q(300);
    for (auto& v : q) v = 5e-5 + nn::uniform(rng, -2e-5, 2e-5);
    double x = 0;
    for (int i = 0; i < 300; ++i) {
      Sample p;
      p.t = 0.01 * i;
      p.measured = {1e6, 1e5, i >= 3 ? q[static_cast<std::size_t>(i - 3)] : 5e-5, 30, x};
      p.truth = p.measured;
      s.samples.push_back(p);
      x += 0.01 * 0.5 * (q[static_cast<std::size_t>(i)] + q[static_cast<std::size_t>(std::min(i + 1, 299))]) /
           s0;
    }
    strokes.push_back(s);
  }
  const CampaignData d = make_campaign(strokes, rig);
  EXPECT_EQ(identify_flow_lag(d, {0, 1, 2, 3}, 10), 3);
  const LagIdentification li = identify_flow_lag_detail(d, {0, 1, 2, 3}, 10);
  EXPECT_TRUE(li.identifiable);
  EXPECT_EQ(li.correlation.size(), 11u);
  EXPECT_GT(li.best_correlation, 0.5);
}

// Strokes at constant flow (the default campaign's strokes once the start
// transient is cut): the measured flow is noise around a constant, no shift
// correlates, and the lag is reported as not identifiable (lag 0) whatever
// shift the noise happens to favour.
TEST(Lag, ConstantFlowIsNotIdentifiable) {
  const rig::RigConfig rig = rig::default_rig();
  const double s0 = rig.piston_area();
  std::vector<Stroke> strokes;
  nn::Rng rng(9);
  for (int k = 0; k < 6; ++k) {
    Stroke s;
    s.id = k + 1;
    s.status = StrokeStatus::complete;
    const double q = 4e-5 + 1e-5 * k;
    for (int i = 0; i < 400; ++i) {
      Sample p;
      p.t = 0.01 * i;
      const double x = 0.006 + q / s0 * p.t;
      p.truth = {1e6, 1e5, q, 30, x};
      p.measured = p.truth;
      p.measured.qs = q * (1 + nn::uniform(rng, -0.007, 0.007));
      p.measured.x = std::round((x + nn::uniform(rng, -3e-6, 3e-6)) / 1e-5) * 1e-5;
      s.samples.push_back(p);
    }
    strokes.push_back(s);
  }
  const CampaignData d = make_campaign(strokes, rig);
  const LagIdentification li = identify_flow_lag_detail(d, {0, 1, 2, 3, 4, 5}, 10);
  EXPECT_FALSE(li.identifiable);
  EXPECT_EQ(li.lag, 0);
  for (double c : li.correlation) EXPECT_LT(std::abs(c), 0.2);
  // a threshold of -1 accepts any peak: then the noise's favourite shift is returned
  EXPECT_EQ(identify_flow_lag(d, {0, 1, 2, 3, 4, 5}, 10, -1.0), li.best_shift);
}

// A first-order flow sensor (time constant 4 samples) on a flow that steps
// between levels: for step-like flow the correlation peaks near the median of
// the sensor's impulse response (ln 2 * 4 = 2.8 samples; the discrete median
// is 2), less the half sample by which the central-difference QL lags here.
TEST(Lag, FirstOrderSensorOnFlowSteps) {
  const rig::RigConfig rig = rig::default_rig();
  const double s0 = rig.piston_area();
  std::vector<Stroke> strokes;
  nn::Rng rng(5);
  const double a = std::exp(-1.0 / 4.0);
  for (int k = 0; k < 4; ++k) {
    Stroke s;
    s.id = k + 1;
    s.status = StrokeStatus::complete;
    double x = 0.006, q = 5e-5, qm = q;
    for (int i = 0; i < 400; ++i) {
      if (i % 20 == 0) q = 3e-5 + nn::uniform(rng, 0.0, 6e-5);
      qm = a * qm + (1 - a) * q;
      Sample p;
      p.t = 0.01 * i;
      p.truth = {1e6, 1e5, q, 30, x};
      p.measured = p.truth;
      p.measured.qs = qm;
      s.samples.push_back(p);
      x += 0.01 * q / s0;
    }
    strokes.push_back(s);
  }
  const LagIdentification li = identify_flow_lag_detail(make_campaign(strokes, rig), {0, 1, 2, 3}, 10);
  EXPECT_TRUE(li.identifiable);
  EXPECT_GE(li.lag, 1);
  EXPECT_LE(li.lag, 2);
  EXPECT_GT(li.correlation[static_cast<std::size_t>(li.lag)], li.correlation[0]);
  EXPECT_GT(li.correlation[static_cast<std::size_t>(li.lag)], li.correlation[4]);
}

TEST(Rows, CapRowsIsEvenlySpacedAndKeepsOrder) {
  std::vector<Row> rows(1000);
  for (int k = 0; k < 1000; ++k) rows[static_cast<std::size_t>(k)].i = k;
  const auto c = cap_rows(rows, 300);
  ASSERT_EQ(c.size(), 300u);
  for (std::size_t k = 1; k < c.size(); ++k) {
    EXPECT_GT(c[k].i, c[k - 1].i);
    EXPECT_LE(c[k].i - c[k - 1].i, 4);
  }
  EXPECT_EQ(c.front().i, 0);
  EXPECT_GE(c.back().i, 990);
  EXPECT_EQ(cap_rows(rows, 0).size(), 1000u);
  EXPECT_EQ(cap_rows(rows, 5000).size(), 1000u);
}

TEST(Pick, PaperAndFewestRules) {
  auto pt = [](std::vector<int> h, double score, std::vector<double> rmse) {
    CvPoint p;
    p.hidden = std::move(h);
    p.score = score;
    p.rmse = std::move(rmse);
    return p;
  };
  PickRules r;  // 5 % RMSE tolerance, 10 % output threshold
  std::vector<CvPoint> one = {pt({4}, 1.20, {1}), pt({6}, 1.05, {1}), pt({9}, 1.0, {1}), pt({12}, 1.01, {1})};
  EXPECT_EQ(pick_paper(one, false, r), 2);
  EXPECT_EQ(pick_fewest(one, r), 1);  // sqrt(1.05) <= 1.05 sqrt(1.0); sqrt(1.2) is not
  std::vector<CvPoint> two = {pt({4, 4}, 1.0, {1.0, 1.5}), pt({5, 6}, 1.2, {1.09, 1.05}),
                              pt({9, 10}, 0.9, {1.05, 1.0}), pt({4, 5}, 1.3, {1.2, 1.0})};
  EXPECT_EQ(pick_paper(two, true, r), 1);  // fewest nodes with every output within 10 % of its best
}

TEST(Baselines, KinematicIsExactOnALineAndPicksN) {
  StrokeSeries s;
  for (int i = 0; i < 40; ++i) s.x.push_back(0.01 + 0.002 * i);
  EXPECT_NEAR(kinematic_predict(s, 30, 5, 0.01, 0.1), 0.01 + 0.002 * 40, 1e-15);
  // LS slope of (0, 1, 0, 1) over k = 0..3 is 0.2 per sample
  StrokeSeries z;
  z.x = {0, 1, 0, 1};
  EXPECT_NEAR(kinematic_predict(z, 3, 4, 1.0, 2.0), 1.0 + 0.4, 1e-12);
}

TEST(Baselines, Eq17LeastSquaresRecoversParameters) {
  const rig::RigConfig rig = rig::default_rig();
  CampaignData d;
  d.rig = rig;
  const double s0 = rig.piston_area(), v0 = rig.cylinder.dead_volume_cap;
  const double k1 = 3e-13, k2 = 2e-14, eb = 1.2e9, h = 0.1;
  nn::Rng rng(9);
  std::vector<Row> rows;
  for (int k = 0; k < 200; ++k) {
    Row r;
    r.f.pn = nn::uniform(rng, 1e6, 1e7);
    r.f.pr = nn::uniform(rng, 1e5, 5e5);
    r.f.qs = nn::uniform(rng, 3e-5, 1e-4);
    r.f.x = nn::uniform(rng, 0.01, 0.2);
    r.pn1 = r.f.pn + nn::uniform(rng, -5e5, 5e5);
    physics::Eq17Inputs in{h, r.f.qs, r.f.pn, r.pn1, r.f.pr, r.f.x, s0, v0, k1, k2, eb};
    r.x1 = physics::one_step_displacement(in);
    rows.push_back(r);
  }
  RowSettings rs;
  const Eq17Fit f = fit_eq17(d, rows, rs);
  EXPECT_NEAR(f.k1 / k1, 1.0, 1e-6);
  EXPECT_NEAR(f.k2 / k2, 1.0, 1e-5);
  EXPECT_NEAR(f.eb / eb, 1.0, 1e-6);
  EXPECT_TRUE(f.eb_identified);
}

TEST(Baselines, Eq17WithoutPressureChangeTakesEbFromTheRigFile) {
  // pn1 == pn0 on every row: 1/EB cannot be identified; K1 and K2 still can
  const rig::RigConfig rig = rig::default_rig();
  CampaignData d;
  d.rig = rig;
  const double s0 = rig.piston_area(), v0 = rig.cylinder.dead_volume_cap;
  const double k1 = 3e-13, k2 = 2e-14, h = 0.1;
  nn::Rng rng(4);
  std::vector<Row> rows;
  double pn_mean = 0;
  for (int k = 0; k < 100; ++k) {
    Row r;
    r.f.pn = nn::uniform(rng, 1e6, 1e7);
    r.f.pr = nn::uniform(rng, 1e5, 5e5);
    r.f.qs = nn::uniform(rng, 3e-5, 1e-4);
    r.f.x = nn::uniform(rng, 0.01, 0.2);
    r.pn1 = r.f.pn;
    physics::Eq17Inputs in{h, r.f.qs, r.f.pn, r.pn1, r.f.pr, r.f.x, s0, v0, k1, k2, 1e9};
    r.x1 = physics::one_step_displacement(in);
    pn_mean += r.f.pn / 100.0;
    rows.push_back(r);
  }
  const Eq17Fit f = fit_eq17(d, rows, RowSettings{});
  EXPECT_FALSE(f.eb_identified);
  EXPECT_DOUBLE_EQ(f.eb, rig::RigModel(rig).bulk_modulus(pn_mean));
  EXPECT_NEAR(f.k1 / k1, 1.0, 1e-6);
  EXPECT_NEAR(f.k2 / k2, 1.0, 1e-5);
}

TEST(Baselines, OracleWithoutLeakageIsFlowOverArea) {
  rig::RigConfig rig = rig::default_rig();
  rig.cylinder.k1_ref = 0.0;
  rig.cylinder.k2 = 0.0;
  Row r;
  r.f = {5e6, 2e5, 8e-5, 35.0, 0.1, 0.0};
  EXPECT_NEAR(Oracle(rig).predict(r, 0.1), 0.1 + 0.1 * 8e-5 / rig.piston_area(), 1e-15);
  // with leakage: Q1 = Ks dp Ka (1 + dp/EB) and Q2 = K2 pr lower the speed
  const rig::RigConfig full = rig::default_rig();
  const rig::RigModel m(full);
  const double mu = m.viscosity(35.0, 0.5 * (5e6 + 2e5)), eb = m.bulk_modulus(5e6);
  const double q1 = full.cylinder.k1_ref * m.viscosity(40.0, 0.0) / mu * 4.8e6 * (1 + 4.8e6 / eb);
  const double q2 = full.cylinder.k2 * 2e5;
  EXPECT_NEAR(Oracle(full).predict(r, 0.1), 0.1 + 0.1 * (8e-5 - q1 - q2) / full.piston_area(), 1e-15);
}

/// Stage 1 of a 12-stroke synthetic campaign and a 3-fold LM search over it.
struct SmallSearch {
  CampaignData d = make_campaign(synthetic_strokes(12, 3), rig::default_rig());
  std::vector<int> all = [] {
    std::vector<int> v;
    for (int i = 0; i < 12; ++i) v.push_back(i);
    return v;
  }();
  RowSettings rs;
  std::vector<Row> rows = build_rows(d, all, rs);
  StageData s1 = stage1_data(rows, rs);
  SearchSettings ss = [] {
    SearchSettings s;
    s.folds = 3;
    s.trainer.trainer = "lm";
    s.trainer.lm.epochs = 10;
    return s;
  }();
};

TEST(Search, SamePicksAndErrorsForAnyThreadCount) {
  const SmallSearch x;
  const auto& [rows, all, s1] = std::tie(x.rows, x.all, x.s1);
  SearchSettings ss = x.ss;
  ss.threads = 1;
  const auto a = node_search("stage1", s1, rows, all, {{2}, {3}, {4}}, -1, ss);
  ss.threads = 3;
  const auto b = node_search("stage1", s1, rows, all, {{2}, {3}, {4}}, -1, ss);
  ASSERT_EQ(a.points.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a.points[i].fold_rmse, b.points[i].fold_rmse);
    EXPECT_EQ(a.points[i].fold_rmse.size(), 3u);
  }
  EXPECT_EQ(a.pick_paper, b.pick_paper);
  EXPECT_EQ(a.pick_fewest, b.pick_fewest);
}

TEST(Search, TaskCallbackReportsEveryFoldScore) {
  // each (candidate, fold) once, with the held-out fold's normalised MSE:
  // (fold RMSE / target range)^2 for the one output of stage 1
  const SmallSearch x;
  const auto& [rows, all, s1] = std::tie(x.rows, x.all, x.s1);
  SearchSettings ss = x.ss;
  ss.threads = 2;
  std::map<std::pair<int, int>, double> seen;
  int calls = 0;
  ss.task_done = [&](int c, int k, double score) {
    ++calls;
    seen[{c, k}] = score;
  };
  const auto r = node_search("stage1", s1, rows, all, {{2}, {3}}, -1, ss);
  EXPECT_EQ(calls, 6);
  ASSERT_EQ(seen.size(), 6u);
  const double range = s1.y.row(0).maxCoeff() - s1.y.row(0).minCoeff();
  for (int c = 0; c < 2; ++c)
    for (int k = 0; k < 3; ++k) {
      const double rmse = r.points[static_cast<std::size_t>(c)].fold_rmse[static_cast<std::size_t>(k)][0];
      const double got = seen[std::make_pair(c, k)];
      EXPECT_NEAR(got, (rmse / range) * (rmse / range), 1e-15) << c << "," << k;
    }
}

TEST(Model, StageGridsOverrideTheGrid) {
  TrainOptions t = tiny_options();
  t.stage_grids["stage1"] = {4};
  t.stage_grids["stage3"] = {2, 5};
  std::map<std::string, std::set<std::vector<int>>> seen;
  t.cv_task = [&](const std::string& stage, const std::vector<int>& h, int, double) {
    seen[stage].insert(h);
  };
  const auto out = train_model(make_campaign(synthetic_strokes(12, 7), rig::default_rig()), t);
  EXPECT_EQ(seen["stage1"], (std::set<std::vector<int>>{{4}}));
  EXPECT_EQ(seen["stage2"], (std::set<std::vector<int>>{{3, 3}}));  // the quick grid, in pairs
  EXPECT_EQ(seen["stage3"], (std::set<std::vector<int>>{{2}, {5}}));
  EXPECT_EQ(out.summary.picks.at("stage1").used, std::vector<int>{4});
  t.stage_grids["stage2"] = {};
  EXPECT_THROW(train_model(make_campaign(synthetic_strokes(12, 7), rig::default_rig()), t), EvalError);
}

TEST(Model, TrueChannelsDoNotChangeTheModel) {
  auto with = synthetic_strokes(12, 7);
  auto without = with;
  for (auto& s : without)
    for (auto& p : s.samples) p.truth = Reading{};
  const TrainOptions t = tiny_options();
  const auto a = train_model(make_campaign(with, rig::default_rig()), t);
  const auto b = train_model(make_campaign(without, rig::default_rig()), t);
  expect_same_networks(a.model, b.model);
  EXPECT_EQ(a.model.baselines.kinematic_n, b.model.baselines.kinematic_n);
  EXPECT_EQ(a.model.baselines.eq17_eb, b.model.baselines.eq17_eb);
  EXPECT_EQ(a.model.ensemble.rule.thresholds, b.model.ensemble.rule.thresholds);
  EXPECT_NE(a.model.cascade.stage3.net.parameters().norm(), 0.0);
}

TEST(Reference, MatchesTheBatchPathAndRejectsAnotherHorizon) {
  const CampaignData d = make_campaign(synthetic_strokes(12, 8), rig::default_rig());
  const auto out = train_model(d, tiny_options());
  const predict::Model& m = out.model;
  const RowSettings rs = row_settings_of(m);
  const auto rows = build_rows(d, {0, 5}, rs);
  const auto batch = cascade_batch(m.cascade, rows, rs);
  const auto ens = ensemble_batch(m.ensemble, rows, rs);
  const auto sng = single_batch(m.single_bp, rows, rs);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_NEAR(predict::predict_cascade(m.cascade, rows[k].f, m.horizon, m.window), batch[k], 1e-12);
    EXPECT_NEAR(predict::predict_ensemble(m.ensemble, rows[k].f, m.horizon, m.window), ens[k], 1e-12);
    EXPECT_NEAR(predict::predict_single(m.single_bp, rows[k].f, m.horizon), sng[k], 1e-12);
  }
  EXPECT_THROW(predict::predict_cascade(m.cascade, rows[0].f, 0.2, m.window), nn::ScalingError);
}

TEST(Robustness, ZeroNoiseGivesZeroAndErrorGrowsWithLevel) {
  const CampaignData d = make_campaign(synthetic_strokes(12, 8), rig::default_rig());
  const auto out = train_model(d, tiny_options());
  const RowSettings rs = row_settings_of(out.model);
  const auto rows = build_rows(d, {0, 1}, rs);
  RobustnessOptions o;
  o.levels = {0.0, 0.001, 0.1};
  o.repetitions = 5;
  const auto e = robustness(out.model.cascade, rows, rs, o);
  EXPECT_EQ(e[0], 0.0);
  EXPECT_GT(e[2], e[1]);
  EXPECT_NEAR(loglog_slope({0.1, 0.01, 0.001}, {5.0, 0.5, 0.05}), 1.0, 1e-12);
}

TEST(Evaluate, ResultsByPhaseAndScenarioPartitionTheTestRows) {
  // phases by sample index and a scenario per stroke; every test row falls in
  // the group of its t0, so the group counts are the hand counts and the
  // groups' squared errors add up to the whole's (n rmse^2 = sum n_g rmse_g^2)
  auto strokes = synthetic_strokes(12, 9);
  for (std::size_t k = 0; k < strokes.size(); ++k) {
    strokes[k].scenario = k % 2 ? "flow_step" : "steady";
    for (std::size_t i = 0; i < strokes[k].samples.size(); ++i) {
      Phase p = Phase::steady;
      if (i < 30) p = Phase::startup;
      if (i >= 70 && i < 100 && k % 2) p = Phase::disturbed;
      if (i >= 130) p = Phase::stopping;
      strokes[k].samples[i].phase = p;
    }
  }
  const CampaignData d = make_campaign(strokes, rig::default_rig());
  const auto out = train_model(d, tiny_options());
  RobustnessOptions ro;
  ro.repetitions = 1;
  const nlohmann::json j = evaluate_model(d, out.model, ro);
  const RowSettings rs = row_settings_of(out.model);
  std::vector<int> test;
  const nlohmann::json summary = nlohmann::json::parse(out.model.summary_json);
  for (const auto& id : summary["split"]["test"])
    for (std::size_t k = 0; k < d.strokes.size(); ++k)
      if (d.strokes[k].id == id.get<std::int64_t>()) test.push_back(static_cast<int>(k));
  const auto rows = build_rows(d, test, rs);
  std::map<std::string, int> by_phase, by_scenario;
  for (const Row& r : rows) {
    const auto& s = strokes[static_cast<std::size_t>(d.strokes[static_cast<std::size_t>(r.stroke)].id - 1)];
    ++by_phase[std::string(to_string(s.samples[static_cast<std::size_t>(r.i)].phase))];
    ++by_scenario[s.scenario];
  }
  ASSERT_FALSE(by_phase.empty()) << test.size() << " test strokes, " << rows.size() << " rows; "
                                 << j["test_rows"];
  EXPECT_EQ(j["phases"].size(), by_phase.size());
  for (const auto& [phase, n] : by_phase) {
    ASSERT_TRUE(j["phases"].contains(phase)) << phase;
    EXPECT_EQ(j["phases"][phase]["cascade"]["n"].get<int>(), n) << phase;
    EXPECT_EQ(j["phases"][phase]["kinematic"]["n"].get<int>(), n) << phase;
    EXPECT_TRUE(j["phases"][phase]["cascade"].contains("true"));
  }
  for (const auto& [sc, n] : by_scenario) EXPECT_EQ(j["scenarios"][sc]["single_bp"]["n"].get<int>(), n) << sc;
  for (const char* model : {"cascade", "single_bp", "kinematic", "oracle"}) {
    for (const char* group : {"phases", "scenarios"}) {
      double sum = 0;
      int n = 0;
      for (const auto& [key, g] : j[group].items()) {
        const double r = g[model]["rmse_um"].get<double>();
        sum += g[model]["n"].get<int>() * r * r;
        n += g[model]["n"].get<int>();
      }
      const double whole = j["models"][model]["measured"]["rmse_um"].get<double>();
      EXPECT_EQ(n, static_cast<int>(rows.size()));
      EXPECT_NEAR(std::sqrt(sum / n), whole, 1e-9 * whole + 1e-12) << model << " " << group;
    }
  }
}

TEST(Fit, PaperPresetStopsByGoalOrIterationsAndEachStageHasItsOwnGoal) {
  const CampaignData d = make_campaign(synthetic_strokes(8, 4), rig::default_rig());
  RowSettings rs;
  rs.stride = 0.05;
  const auto rows = build_rows(d, {0, 1, 2, 3, 4, 5, 6, 7}, rs);
  const StageData s3 = stage3_data(rows, rs), s1 = stage1_data(rows, rs);
  const StageData fit = select_strokes(s3, rows, {0, 1, 2, 3, 4, 5}), stop = select_strokes(s3, rows, {6, 7});
  TrainerSpec spec;  // the paper preset as it comes: no early stopping
  spec.bp.max_iterations = 300;
  EXPECT_FALSE(spec.bp.early_stopping);
  const FitResult a = fit_stage(fit, &stop, {4}, 6, spec, 3);
  // the displacement network learns x1 - x0: its goal is 1 um over that target's range
  double lo = INFINITY, hi = -INFINITY;
  for (Eigen::Index c = 0; c < fit.x.cols(); ++c) {
    const double dx1 = fit.y(0, c) - fit.x(6, c);
    lo = std::min(lo, dx1);
    hi = std::max(hi, dx1);
  }
  EXPECT_NEAR(a.goal_mse, std::pow(1e-6 / (hi - lo), 2), 1e-12 * a.goal_mse);
  EXPECT_GT(a.goal_mse, 1e3 * nn::kPaperGoalMse);  // a range of millimetres, not 233.6 mm
  // not reached in 300 iterations: all 300 run, whatever the inner split says
  EXPECT_EQ(a.result.iterations, 300);
  EXPECT_EQ(a.result.stop, nn::StopReason::MaxIterations);
  // the flow network's goal is the paper's relative tolerance of its own range
  const FitResult f = fit_stage(select_strokes(s1, rows, {0, 1, 2, 3, 4, 5}), nullptr, {4}, -1, spec, 3);
  EXPECT_EQ(f.goal_mse, nn::kPaperGoalMse);
  // early stopping only when asked; then it may stop before the budget on the inner split
  spec.bp.early_stopping = true;
  spec.bp.patience = 2;
  spec.bp.max_iterations = 3000;
  const FitResult e = fit_stage(fit, &stop, {4}, 6, spec, 3);
  EXPECT_EQ(e.result.stop, nn::StopReason::ValidationStop);
  EXPECT_LT(e.result.iterations, 3000);
}

TEST(Model, StageTwoIsTrainedOnStageOnesFlowByDefault) {
  // The scaler of stage 2's flow input is fitted on what stage 2 was trained
  // on: with the paper's wiring its extremes are stage-1 predictions on
  // training rows; with teacher forcing they are measured stage-1 targets.
  const CampaignData d = make_campaign(synthetic_strokes(12, 5), rig::default_rig());
  auto extremes_found = [&](const TrainOptions& t) {
    const auto out = train_model(d, t);
    const predict::Model& m = out.model;
    const RowSettings rs = row_settings_of(m);
    const nlohmann::json sum = nlohmann::json::parse(m.summary_json);
    std::vector<int> train;
    for (const auto& id : sum["split"]["train"])
      for (std::size_t k = 0; k < d.strokes.size(); ++k)
        if (d.strokes[k].id == id.get<std::int64_t>()) train.push_back(static_cast<int>(k));
    const auto rows = build_rows(d, train, rs);
    const Eigen::MatrixXd q = predict_batch(m.cascade.stage1, stage1_data(rows, rs).x);
    const double lo = m.cascade.stage2.in.min(4), hi = m.cascade.stage2.in.max(4);
    bool pred_lo = false, pred_hi = false, meas_lo = false, meas_hi = false;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const double p = q(0, static_cast<Eigen::Index>(k));
      pred_lo |= std::abs(p - lo) <= 1e-12 * std::abs(lo);
      pred_hi |= std::abs(p - hi) <= 1e-12 * std::abs(hi);
      meas_lo |= rows[k].qs0 == lo;
      meas_hi |= rows[k].qs0 == hi;
    }
    EXPECT_EQ(sum["choices"]["stage2_flow"], t.stage2_flow);
    return std::array<bool, 4>{pred_lo, pred_hi, meas_lo, meas_hi};
  };
  TrainOptions t = tiny_options();
  const auto chained = extremes_found(t);
  EXPECT_TRUE(chained[0] && chained[1]);
  EXPECT_FALSE(chained[2] || chained[3]);
  t.stage2_flow = "measured";
  const auto forced = extremes_found(t);
  EXPECT_TRUE(forced[2] && forced[3]);
  EXPECT_FALSE(forced[0] || forced[1]);
  t.stage2_flow = "oracle";
  EXPECT_THROW(train_model(d, t), EvalError);
}

TEST(Model, TheoreticalFlowTargetFeedsStageThreeNothingAfterT0) {
  // With the theoretical flow target, Qs1 = S0 (x1 - x(t1 - window)) / window
  // holds the target x1. Stage 3 is trained on the cascade's stage-2 outputs
  // instead, so its input scaler (fitted on its training inputs) spans stage
  // 2's estimates of Qs1 from t0, not the x1-derived values.
  const auto strokes = synthetic_strokes(12, 6);
  TrainOptions t = tiny_options();
  t.rows.flow_target = FlowTarget::Theoretical;
  const auto out = train_model(make_campaign(strokes, rig::default_rig()), t);
  const nlohmann::json sum = nlohmann::json::parse(out.model.summary_json);
  EXPECT_EQ(sum["choices"]["stage3_inputs"], "cascade");
  // stage 3's Qs1 input range is the range of stage 2's predicted Qs1 on training rows, not of the
  // measured x1-derived flow: compare against the cascade's own outputs
  const CampaignData d = make_campaign(strokes, rig::default_rig());
  const RowSettings rs = row_settings_of(out.model);
  std::vector<int> train;
  for (const auto& id : sum["split"]["train"])
    for (std::size_t k = 0; k < d.strokes.size(); ++k)
      if (d.strokes[k].id == id.get<std::int64_t>()) train.push_back(static_cast<int>(k));
  const auto rows = build_rows(d, train, rs);
  StageData s2 = stage2_data(rows, rs);
  s2.x.row(4) = predict_batch(out.model.cascade.stage1, stage1_data(rows, rs).x).row(0);
  const Eigen::MatrixXd st = predict_batch(out.model.cascade.stage2, s2.x);
  const double lo = out.model.cascade.stage3.in.min(4), hi = out.model.cascade.stage3.in.max(4);
  EXPECT_GE(lo, st.row(4).minCoeff() - 1e-15);
  EXPECT_LE(hi, st.row(4).maxCoeff() + 1e-15);
  // its extremes are stage-2 estimates of some training rows, and none of the x1-derived values
  const StageData s3 = stage3_data(rows, rs);
  bool lo_est = false, hi_est = false, lo_x1 = false, hi_x1 = false;
  for (Eigen::Index k = 0; k < st.cols(); ++k) {
    lo_est |= std::abs(st(4, k) - lo) <= 1e-12 * std::abs(lo);
    hi_est |= std::abs(st(4, k) - hi) <= 1e-12 * std::abs(hi);
    lo_x1 |= s3.x(4, k) == lo;
    hi_x1 |= s3.x(4, k) == hi;
  }
  EXPECT_TRUE(lo_est && hi_est);
  EXPECT_FALSE(lo_x1 || hi_x1);
}

TEST(Rows, HistoryGivesTheLeastSquaresSlopeAsDx) {
  // on a line the least-squares slope is exact; on noise around a line it
  // matches the closed-form slope of the same points (a second implementation)
  std::vector<double> x(60);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = 0.01 + 2e-4 * static_cast<double>(k);
  EXPECT_NEAR(predict::dx_feature(x.data(), 40, 0.01, 0.05, 0.19), 2e-4 * 5, 1e-15);
  EXPECT_EQ(predict::dx_samples_back(0.01, 0.05, 0.19), 19u);
  EXPECT_EQ(predict::dx_samples_back(0.01, 0.05, 0.0), 5u);
  EXPECT_EQ(predict::dx_feature(x.data(), 40, 0.01, 0.05, 0.0), x[40] - x[35]);
  nn::Rng rng(3);
  for (auto& v : x) v += nn::uniform(rng, -1e-5, 1e-5);
  // slope by the normal equations over t = 0.21 .. 0.40 s (samples 21..40)
  double st = 0, sx = 0, stt = 0, stx = 0;
  for (int k = 21; k <= 40; ++k) {
    const double t = 0.01 * k;
    st += t, sx += x[static_cast<std::size_t>(k)], stt += t * t, stx += t * x[static_cast<std::size_t>(k)];
  }
  const double slope = (20 * stx - st * sx) / (20 * stt - st * st);
  EXPECT_NEAR(predict::dx_feature(x.data(), 40, 0.01, 0.05, 0.19), slope * 0.05, 1e-12);
  // the rows and the model carry it
  const CampaignData d = make_campaign(synthetic_strokes(12, 2), rig::default_rig());
  TrainOptions t = tiny_options();
  t.rows.slope_span = 0.19;
  const auto out = train_model(d, t);
  EXPECT_EQ(out.model.slope_span, 0.19);
  const RowSettings rs = row_settings_of(out.model);
  EXPECT_EQ(rs.slope_span, 0.19);
  const auto rows = build_rows(d, {0}, rs);
  ASSERT_FALSE(rows.empty());
  const auto& s = d.strokes[0];
  EXPECT_EQ(rows[0].f.dx,
            predict::dx_feature(s.x.data(), static_cast<std::size_t>(rows[0].i), 0.01, 0.05, 0.19));
}

TEST(Evaluate, RefusesAModelWhoseChoicesItCannotReproduce) {
  const CampaignData d = make_campaign(synthetic_strokes(12, 3), rig::default_rig());
  auto out = train_model(d, tiny_options());
  nlohmann::json sum = nlohmann::json::parse(out.model.summary_json);
  ASSERT_TRUE(sum.contains("choices"));
  EXPECT_EQ(sum["choices"]["stage2_flow"], "predicted");
  RobustnessOptions ro;
  ro.repetitions = 1;
  EXPECT_NO_THROW(evaluate_model(d, out.model, ro));
  auto refused = [&](const std::string& key, const nlohmann::json& value) {
    nlohmann::json s = sum;
    s["choices"][key] = value;
    predict::Model m = out.model;
    m.summary_json = s.dump();
    try {
      evaluate_model(d, m, ro);
    } catch (const EvalError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(refused("stage2_flow", "oracle").find("stage2_flow = oracle"), std::string::npos);
  EXPECT_NE(refused("stage3_history", 20).find("'stage3_history'"), std::string::npos);
  EXPECT_NE(refused("residual", "quadratic").find("residual = quadratic"), std::string::npos);
  EXPECT_NE(refused("slope_span", -1).find("slope_span"), std::string::npos);
}

TEST(Model, StageTwoLearnsTheChangeOverTheHorizonByDefault) {
  // the default stage 2 learns pn1 - pn, ..., Qs1 - Qs: its output scaler spans
  // the changes (a range far smaller than the states'), and its predictions
  // are its inputs plus those changes, in the batch path and the reference
  const CampaignData d = make_campaign(synthetic_strokes(12, 4), rig::default_rig());
  TrainOptions t = tiny_options();
  const auto out = train_model(d, t);
  const auto& s2 = out.model.cascade.stage2;
  EXPECT_TRUE(s2.residual_all);
  EXPECT_EQ(s2.out.name(0), "dpn1");
  EXPECT_EQ(nlohmann::json::parse(out.model.summary_json)["choices"]["stage2_target"], "change");
  const RowSettings rs = row_settings_of(out.model);
  const auto rows = build_rows(d, {0, 1, 2}, rs);
  const StageData st = stage2_data(rows, rs);
  EXPECT_LT(s2.out.max(0) - s2.out.min(0), 0.5 * (st.y.row(0).maxCoeff() - st.y.row(0).minCoeff()));
  const Eigen::MatrixXd p = predict_batch(s2, st.x);
  for (Eigen::Index k = 0; k < st.x.cols(); k += 7) {
    const Eigen::VectorXd one = predict::predict_scaled(s2, st.x.col(k));
    for (Eigen::Index o = 0; o < 5; ++o) EXPECT_NEAR(one(o), p(o, k), 1e-9 * std::abs(p(o, k)) + 1e-15);
  }
  t.stage2_target = "absolute";
  const auto abs = train_model(d, t);
  EXPECT_FALSE(abs.model.cascade.stage2.residual_all);
  EXPECT_EQ(abs.model.cascade.stage2.out.name(0), "pn1");
  t.stage2_target = "delta";
  EXPECT_THROW(train_model(d, t), EvalError);
}

TEST(Summary, WhatTrainingWritesReadsBackWithEveryKey) {
  // the typed summary carries every key train_model writes: the file's JSON,
  // read into the struct and written again, is the same JSON
  const CampaignData d = make_campaign(synthetic_strokes(12, 8), rig::default_rig());
  TrainOptions t = tiny_options();
  t.studies = true;
  const auto out = train_model(d, t);
  const nlohmann::json file = nlohmann::json::parse(out.model.summary_json);
  const ModelSummary s = summary_from_json(file);
  EXPECT_EQ(to_json(s), file);
  EXPECT_EQ(to_json(out.summary), file);
  // the typed fields agree with what they describe
  ASSERT_TRUE(s.split && s.rows && s.choices && s.eq17);
  EXPECT_EQ(s.split->train.size() + s.split->validation.size() + s.split->test.size(), d.strokes.size());
  EXPECT_EQ(s.best, out.model.best);
  EXPECT_EQ(s.final_fits.size(), FinalFits::kCount);
  EXPECT_EQ(s.row_settings().horizon, out.model.horizon);
  EXPECT_FALSE(s.ablation.is_null());
  for (const auto& [stage, r] : s.search_results) {
    ASSERT_GE(r.pick_paper, 0) << stage;
    EXPECT_EQ(r.points[static_cast<std::size_t>(r.pick_paper)].hidden, s.picks.at(stage).paper_rule);
  }
  // the test strokes the summary names are the split's, by id
  const std::vector<int> test = test_strokes_of(d, s);
  ASSERT_EQ(test.size(), s.split->test.size());
  for (std::size_t k = 0; k < test.size(); ++k)
    EXPECT_EQ(d.strokes[static_cast<std::size_t>(test[k])].id, s.split->test[k]);
}

TEST(Summary, OlderFilesReadAndWrongTypesAreNamed) {
  // a version-1 summary: no choices, no sample period in rows (taken from lag_s / lag)
  const nlohmann::json v1 = {
      {"seed", 3},
      {"rows", {{"horizon", 0.1}, {"lag", 4}, {"lag_s", 0.04}, {"flow_target", "lag"}}},
      {"split", {{"train", {1, 2}}, {"validation", {3}}, {"test", {4, 99}}}}};
  const ModelSummary s = summary_from_json(v1);
  EXPECT_FALSE(s.choices.has_value());
  ASSERT_TRUE(s.rows.has_value());
  EXPECT_NEAR(s.rows->sample_period, 0.01, 1e-15);
  EXPECT_EQ(s.row_settings().lag, 4);
  const CampaignData d = make_campaign(synthetic_strokes(5, 1), rig::default_rig());
  EXPECT_EQ(test_strokes_of(d, s), std::vector<int>{3});     // id 99 is not in the campaign
  EXPECT_EQ(test_strokes_of(d, ModelSummary{}).size(), 5u);  // no split: every stroke
  try {
    summary_from_json({{"folds", "ten"}});
    FAIL() << "accepted folds = \"ten\"";
  } catch (const EvalError& e) {
    EXPECT_NE(std::string(e.what()).find("summary.folds"), std::string::npos) << e.what();
  }
  EXPECT_THROW(summary_from_json({{"choices", {{"stage2_target", "sideways"}}}}), EvalError);
}

TEST(Train, StagesRunByHandGiveTrainModelsNetworks) {
  // train_model is its stages in order: running them by hand gives the same
  // picks, the same final networks and the same validation scores
  const CampaignData d = make_campaign(synthetic_strokes(12, 9), rig::default_rig());
  const TrainOptions t = tiny_options();
  const auto whole = train_model(d, t);
  Prepared p = prepare_training(d, t);
  EXPECT_EQ(p.rows_train.size(), whole.summary.rows->train_rows);
  const NodeSearches s = search_nodes(p, t);
  for (const auto& [stage, h] : s.used) EXPECT_EQ(h, whole.summary.picks.at(stage).used) << stage;
  ASSERT_TRUE(s.stage1_final.has_value());  // the paper's wiring: stage 1 fitted before stage 2's search
  const FinalFits f = fit_finals(p, s, t);
  for (std::size_t k = 0; k < FinalFits::kCount; ++k)
    EXPECT_EQ(f.fits[k].result.train_mse, whole.summary.final_fits.at(FinalFits::names()[k]).train_mse)
        << FinalFits::names()[k];
  predict::Model m = whole.model;
  m.cascade = {f.fits[0].net, f.fits[1].net, f.fits[2].net};
  const Choice c = choose_best(d, m, p);
  EXPECT_EQ(c.validation_rmse_um, whole.summary.validation_rmse_um);
  EXPECT_EQ(fit_baselines(d, p).kinematic_n, whole.model.baselines.kinematic_n);
}

TEST(Stage2Loss, NoiseFromSecondDifferencesRecoversTheSensorNoise) {
  // a smooth signal with a real step, plus white noise of known size
  nn::Rng rng(31);
  std::vector<std::vector<double>> s(4);
  for (auto& v : s)
    for (int i = 0; i < 3000; ++i)
      v.push_back(2e6 + 3e5 * std::sin(i / 150.0) + (i > 1500 ? 5e5 : 0.0) +
                  nn::uniform(rng, -1.7320508e4, 1.7320508e4));
  std::vector<const std::vector<double>*> p;
  for (auto& v : s) p.push_back(&v);
  EXPECT_NEAR(noise_sd(p), 1e4, 0.03e4);
  const std::vector<double> flat(100, 3.0);
  EXPECT_EQ(noise_sd({&flat}), 0.0);
  // the stage-2 targets of a campaign: the synthetic strokes' pressure noise is uniform +-5 kPa
  const CampaignData d = make_campaign(synthetic_strokes(6, 2, 400), rig::default_rig());
  const Eigen::VectorXd n = stage2_target_noise(d, {0, 1, 2, 3, 4, 5}, RowSettings{});
  const double pn = 5e3 / std::sqrt(3.0);
  EXPECT_NEAR(n(0), pn, 0.1 * pn);
  EXPECT_NEAR(n(2), std::sqrt(2.0) * pn, 0.1 * std::sqrt(2.0) * pn);  // dp = pn - pr, independent noise
  EXPECT_NEAR(n(3), 0.01 / std::sqrt(3.0), 0.1 * 0.01 / std::sqrt(3.0));
}

TEST(Stage2Loss, FitAndScoreWeighEachOutputByOneOverItsNoiseSquared) {
  const CampaignData d = make_campaign(synthetic_strokes(10, 12), rig::default_rig());
  const RowSettings rs;
  const auto rows = build_rows(d, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, rs);
  StageData st = stage2_data(rows, rs);
  st.target_noise = stage2_target_noise(d, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, rs);
  TrainerSpec spec;
  spec.trainer = "lm";
  spec.lm.epochs = 10;
  const StageData a = select_strokes(st, rows, {0, 1, 2, 3, 4, 5, 6}),
                  b = select_strokes(st, rows, {7, 8, 9});
  const FitResult f = fit_stage(a, &b, {4}, kResidualAll, spec, 5);
  // the reported validation MSE is the weighted one, recomputed in SI units:
  // sum_k (e_k / noise_k)^2 / N, over sum_k 1 / (noise_k in scaled units)^2
  const Eigen::MatrixXd p = predict_batch(f.net, b.x);
  double num = 0, den = 0;
  for (Eigen::Index k = 0; k < 5; ++k) {
    const double nk = st.target_noise(k);
    num += (p.row(k) - b.y.row(k)).squaredNorm() / (nk * nk);
    const double ns = std::abs(f.net.out.transform_value(k, nk) - f.net.out.transform_value(k, 0.0));
    den += 1.0 / (ns * ns);
  }
  const double expect = num / static_cast<double>(b.x.cols()) / den;
  EXPECT_NEAR(f.result.val_mse, expect, 1e-9 * expect);
  // without the noise, the unweighted MSE: a different number
  StageData a0 = a, b0 = b;
  a0.target_noise.resize(0);
  b0.target_noise.resize(0);
  const FitResult g = fit_stage(a0, &b0, {4}, kResidualAll, spec, 5);
  EXPECT_GT(std::abs(g.result.val_mse - f.result.val_mse), 1e-3 * g.result.val_mse);
  // the node search's score: the point's per-output RMSE weighed the same way
  SearchSettings ss;
  ss.folds = 2;
  ss.trainer = spec;
  ss.threads = 2;
  const StageSearch s =
      node_search("stage2", st, rows, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, {{3, 3}}, kResidualAll, ss);
  Eigen::MatrixXd y = st.y - st.x.topRows(5);
  double wsum = 0, score = 0;
  std::vector<double> w(5);
  for (Eigen::Index k = 0; k < 5; ++k) {
    const double r = y.row(k).maxCoeff() - y.row(k).minCoeff();
    w[static_cast<std::size_t>(k)] = r * r / (st.target_noise(k) * st.target_noise(k));
    wsum += w[static_cast<std::size_t>(k)];
  }
  for (Eigen::Index k = 0; k < 5; ++k) {
    const double r = y.row(k).maxCoeff() - y.row(k).minCoeff();
    const double e = s.points[0].rmse[static_cast<std::size_t>(k)] / r;
    score += 5.0 * w[static_cast<std::size_t>(k)] / wsum * e * e / 5.0;
  }
  EXPECT_NEAR(s.points[0].score, score, 1e-12 * score);
}

TEST(Model, SingleNetworkOnTheCascadesRawInputs) {
  // --single-inputs cascade: the single network without the measured flow,
  // through the batch path, the reference predictor and the model file alike
  const CampaignData d = make_campaign(synthetic_strokes(12, 13), rig::default_rig());
  TrainOptions t = tiny_options();
  t.single_inputs = "cascade";
  const auto out = train_model(d, t);
  const predict::ScaledNet& s = out.model.single_bp;
  ASSERT_EQ(s.net.inputs(), predict::kSingleInputsNoFlow);
  for (Eigen::Index c = 0; c < s.in.columns(); ++c) EXPECT_NE(s.in.name(c), "qs");
  EXPECT_EQ(out.summary.choices->single_inputs, "cascade");
  const RowSettings rs = row_settings_of(out.model);
  const auto rows = build_rows(d, {0, 1}, rs);
  const auto batch = single_batch(s, rows, rs);
  const auto path = std::filesystem::temp_directory_path() / "hc-single-cascade-inputs.json";
  predict::save_model(out.model, path.string());
  const predict::Model back = predict::load_model(path.string());
  std::filesystem::remove(path);
  for (std::size_t k = 0; k < rows.size(); k += 5) {
    const double one = predict::predict_single(s, rows[k].f, rs.horizon);
    EXPECT_NEAR(one, batch[k], 1e-12);
    EXPECT_EQ(predict::predict_single(back.single_bp, rows[k].f, rs.horizon), one);
    // the measured flow does not enter
    predict::Features f = rows[k].f;
    f.qs *= 3.0;
    EXPECT_EQ(predict::predict_single(s, f, rs.horizon), one);
  }
  t.single_inputs = "everything";
  EXPECT_THROW(train_model(d, t), EvalError);
}

TEST(Model, SingleNetworkOverTheKinematicExtrapolation) {
  // --residual kinematic: the single network learns x1 - (x0 + dx h / window).
  // On strokes at constant speed the kinematic extrapolation is nearly the
  // target, so the output scaler spans far less than x1 - x0 does; an output
  // of zero change gives exactly x0 + dx h / window (checked by setting the
  // last layer to the scaler's zero), and the file keeps the choice.
  const CampaignData d = make_campaign(synthetic_strokes(12, 14), rig::default_rig());
  TrainOptions t = tiny_options();
  const auto plain = train_model(d, t);
  t.residual = "kinematic";
  const auto out = train_model(d, t);
  const predict::ScaledNet& s = out.model.single_bp;
  ASSERT_EQ(s.slope_input, 5);
  const RowSettings rs = row_settings_of(out.model);
  EXPECT_DOUBLE_EQ(s.slope_gain, rs.horizon / rs.window);
  const auto& p = plain.model.single_bp;
  EXPECT_LT(s.out.max(0) - s.out.min(0), 0.5 * (p.out.max(0) - p.out.min(0)));
  const auto rows = build_rows(d, {0, 1}, rs);
  const auto batch = single_batch(s, rows, rs);
  predict::ScaledNet zero = s;
  const int last = zero.net.layer_count() - 1;
  zero.net.weights(last).setZero();
  zero.net.bias(last).setConstant(zero.out.transform_value(0, 0.0));
  const auto path = std::filesystem::temp_directory_path() / "hc-single-kinematic.json";
  predict::save_model(out.model, path.string());
  const predict::Model back = predict::load_model(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(back.single_bp.slope_input, s.slope_input);
  for (std::size_t k = 0; k < rows.size(); k += 5) {
    const double one = predict::predict_single(s, rows[k].f, rs.horizon);
    EXPECT_NEAR(one, batch[k], 1e-12);
    EXPECT_EQ(predict::predict_single(back.single_bp, rows[k].f, rs.horizon), one);
    EXPECT_NEAR(predict::predict_single(zero, rows[k].f, rs.horizon),
                rows[k].f.x + rows[k].f.dx * rs.horizon / rs.window, 1e-12);
  }
  EXPECT_EQ(out.summary.choices->residual, "kinematic");
}

TEST(Model, Stage3OverTheKinematicExtrapolation) {
  // --residual kinematic also makes stage 3 learn x1 - (x0 + dx h / window),
  // dx being the cascade's own window input: every cascade records the gain,
  // stage 3's output scaler spans less than it does over x0 alone, a stage 3
  // of zero change predicts exactly the kinematic extrapolation, and the
  // batch, the one-sample reference, the real-time predictor (exact mode: bit
  // for bit) and the saved file agree.
  const CampaignData d = make_campaign(synthetic_strokes(12, 16), rig::default_rig());
  TrainOptions t = tiny_options();
  const auto plain = train_model(d, t);
  EXPECT_EQ(plain.model.cascade.stage3_dx_gain, 0.0);
  t.residual = "kinematic";
  const auto out = train_model(d, t);
  const RowSettings rs = row_settings_of(out.model);
  const predict::Cascade& c = out.model.cascade;
  EXPECT_DOUBLE_EQ(c.stage3_dx_gain, rs.horizon / rs.window);
  for (const auto& member : out.model.ensemble.members) EXPECT_EQ(member.stage3_dx_gain, c.stage3_dx_gain);
  const auto& p3 = plain.model.cascade.stage3;
  EXPECT_LT(c.stage3.out.max(0) - c.stage3.out.min(0), 0.5 * (p3.out.max(0) - p3.out.min(0)));
  const auto rows = build_rows(d, {0, 1}, rs);
  const auto batch = cascade_batch(c, rows, rs);
  predict::Cascade zero = c;
  const int last = zero.stage3.net.layer_count() - 1;
  zero.stage3.net.weights(last).setZero();
  zero.stage3.net.bias(last).setConstant(zero.stage3.out.transform_value(0, 0.0));
  const auto zero_batch = cascade_batch(zero, rows, rs);
  const auto path = std::filesystem::temp_directory_path() / "hc-stage3-kinematic.json";
  predict::save_model(out.model, path.string());
  const predict::Model back = predict::load_model(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(back.cascade.stage3_dx_gain, c.stage3_dx_gain);
  predict::Model only = out.model;
  only.has_ensemble = false;
  const predict::RealtimePredictor rt(only, predict::ExpMode::Exact);
  for (std::size_t k = 0; k < rows.size(); k += 5) {
    const predict::Features& f = rows[k].f;
    const double one = predict::predict_cascade(c, f, rs.horizon, rs.window);
    EXPECT_NEAR(one, batch[k], 1e-12);
    EXPECT_EQ(predict::predict_cascade(back.cascade, f, rs.horizon, rs.window), one);
    EXPECT_EQ(rt.predict(f).x1, one);
    const double kinematic = f.x + f.dx * rs.horizon / rs.window;
    EXPECT_NEAR(predict::predict_cascade(zero, f, rs.horizon, rs.window), kinematic, 1e-12);
    EXPECT_NEAR(zero_batch[k], kinematic, 1e-12);
  }
}

TEST(Model, HistoryOptionGivesTheSlopeSpanOfItsSamples) {
  // TrainOptions::history_samples (train --history, the training view's
  // "Displacement history") sets the dx slope over N samples of the campaign
  const CampaignData d = make_campaign(synthetic_strokes(12, 15), rig::default_rig());
  TrainOptions t = tiny_options();
  t.history_samples = 20;
  const auto out = train_model(d, t);
  EXPECT_NEAR(out.model.slope_span, 19 * d.sample_period, 1e-12);
  EXPECT_GE(row_settings_of(out.model).history, 20);
  t.history_samples = 1;
  EXPECT_THROW(train_model(d, t), EvalError);
}
