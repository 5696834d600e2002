// SPDX-License-Identifier: GPL-3.0-or-later
// Trainers on a known smooth function, y = sin(x1) + x2^2 on [0, 1]^2:
// LM reaches a low MSE, the paper preset decreases the error; stop reasons,
// early stopping, cancellation, determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "nn/backprop.hpp"
#include "nn/errors.hpp"
#include "nn/levenberg_marquardt.hpp"
#include "nn/loss.hpp"
#include "nn/min_max_scaler.hpp"

namespace hydrocast::nn {
namespace {

// Samples of sin(x1) + x2^2, inputs and target min-max scaled (fitted on the
// training set only).
struct Problem {
  Dataset train;
  Dataset val;
};

Dataset raw(int n, std::uint64_t seed) {
  Rng rng(seed);
  Dataset d{Eigen::MatrixXd(2, n), Eigen::MatrixXd(1, n)};
  for (int i = 0; i < n; ++i) {
    const double x1 = uniform01(rng), x2 = uniform01(rng);
    d.inputs.col(i) << x1, x2;
    d.targets(0, i) = std::sin(x1) + x2 * x2;
  }
  return d;
}

Problem problem() {
  Dataset tr = raw(300, 1), va = raw(100, 2);
  MinMaxScaler sx(2, {"x1", "x2"}), sy(1, {"y"});
  sx.fit(tr.inputs);
  sy.fit(tr.targets);
  return {{sx.transform(tr.inputs), sy.transform(tr.targets)},
          {sx.transform(va.inputs), sy.transform(va.targets)}};
}

TEST(TrainLm, ReachesLowErrorOnSmoothFunction) {
  const Problem p = problem();
  Mlp net(2, {8}, 1);
  LmConfig cfg;
  cfg.epochs = 200;
  const TrainResult r = train_lm(net, p.train, &p.val, cfg, 3);
  EXPECT_LT(r.train_mse, 1e-6) << to_string(r.stop);
  EXPECT_LT(r.val_mse, 1e-6) << to_string(r.stop);
  EXPECT_GT(r.iterations, 0);
  ASSERT_EQ(r.val_history.size(), r.train_history.size());
  EXPECT_EQ(r.val_mse, r.val_history[static_cast<std::size_t>(r.best_iteration)]);
  // The reported MSE is the MSE of the returned network.
  Workspace ws;
  EXPECT_EQ(r.train_mse, mse(net, p.train.inputs, p.train.targets, ws));
}

TEST(TrainLm, GoalAndMinGradientStops) {
  const Problem p = problem();
  Mlp net(2, {6}, 1);
  LmConfig cfg;
  cfg.goal_mse = 1e-3;
  TrainResult r = train_lm(net, p.train, nullptr, cfg, 3);
  EXPECT_EQ(r.stop, StopReason::Goal);
  EXPECT_LE(r.train_mse, 1e-3);
  EXPECT_GT(r.train_history.front(), 1e-3);
  cfg.goal_mse = 0.0;
  cfg.min_gradient = 1e30;
  r = train_lm(net, p.train, nullptr, cfg, 3);
  EXPECT_EQ(r.stop, StopReason::MinGradient);
  EXPECT_EQ(r.iterations, 0);
}

TEST(TrainLm, MultiOutputAndValidationStop) {
  // Two targets; a tiny, noisy training set so that validation error turns up.
  Rng rng(4);
  auto make = [&rng](int n) {
    Dataset d{Eigen::MatrixXd(2, n), Eigen::MatrixXd(2, n)};
    for (int i = 0; i < n; ++i) {
      const double a = uniform01(rng), b = uniform01(rng);
      d.inputs.col(i) << a, b;
      d.targets.col(i) << 0.5 * a + 0.3 * b + 0.2 * (uniform01(rng) - 0.5),
          a * b + 0.2 * (uniform01(rng) - 0.5);
    }
    return d;
  };
  const Dataset tr = make(25), va = make(200);
  Mlp net(2, {12}, 2);
  LmConfig cfg;
  const TrainResult r = train_lm(net, tr, &va, cfg, 1);
  EXPECT_EQ(r.stop, StopReason::ValidationStop);
  // Best weights restored: the reported validation error is the smallest seen.
  double best = r.val_history.front();
  for (double v : r.val_history) best = std::min(best, v);
  EXPECT_EQ(r.val_mse, best);
  EXPECT_LT(r.best_iteration, r.iterations);
  EXPECT_EQ(r.iterations - r.best_iteration, cfg.max_fail);
}

TEST(TrainBackprop, PaperPresetDecreasesError) {
  const Problem p = problem();
  Mlp net(2, {8}, 1);
  BackpropConfig cfg;  // paper preset: U[0,1], lr 0.03, 2000 iterations, sigmoid omega
  const TrainResult r = train_backprop(net, p.train, &p.val, cfg, 5);
  EXPECT_EQ(r.stop, StopReason::MaxIterations);
  EXPECT_EQ(r.iterations, 2000);
  ASSERT_EQ(r.train_history.size(), 2001u);
  EXPECT_LT(r.train_mse, 0.5 * r.train_history.front());
  EXPECT_LT(r.val_mse, 0.5 * r.val_history.front());
  EXPECT_LT(r.train_mse, 0.03);
}

TEST(TrainBackprop, StepUsesOmegaScaledLearningRate) {
  const Problem p = problem();
  Mlp net(2, {4}, 1);
  net.initialise(InitScheme::Xavier, 1);
  const Mlp start = net;
  BackpropConfig cfg;
  cfg.initialise = false;
  cfg.max_iterations = 3;
  std::vector<double> steps;
  train_backprop(net, p.train, nullptr, cfg, 0, [&](const TrainProgress& pr) {
    steps.push_back(pr.step);
    return true;
  });
  ASSERT_EQ(steps.size(), 4u);
  for (int t = 0; t < 4; ++t) EXPECT_DOUBLE_EQ(steps[t], 0.03 * omega_sigmoid(t, 3, 0.9, 0.4));
  // Reproduce the three updates by hand with the shared gradient.
  Mlp ref = start;
  Workspace ws;
  Eigen::VectorXd g;
  for (int t = 0; t < 3; ++t) {
    mse_gradient(ref, p.train.inputs, p.train.targets, ws, g);
    ref.parameters() -= 0.03 * omega_sigmoid(t, 3, 0.9, 0.4) * g;
  }
  EXPECT_LT((ref.parameters() - net.parameters()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(TrainBackprop, GoalEarlyStoppingAndCancel) {
  const Problem p = problem();
  EXPECT_GT(kPaperGoalMse, 1.83e-11);
  EXPECT_LT(kPaperGoalMse, 1.84e-11);  // (1 um / 233.642 mm)^2
  Mlp net(2, {8}, 1);
  BackpropConfig cfg;
  cfg.goal_mse = 1e3;  // met at once
  TrainResult r = train_backprop(net, p.train, nullptr, cfg, 5);
  EXPECT_EQ(r.stop, StopReason::Goal);
  EXPECT_EQ(r.iterations, 0);

  cfg.goal_mse = kPaperGoalMse;
  int calls = 0;
  r = train_backprop(net, p.train, nullptr, cfg, 5, [&](const TrainProgress& pr) {
    ++calls;
    return pr.iteration < 5;
  });
  EXPECT_EQ(r.stop, StopReason::Cancelled);
  EXPECT_EQ(r.iterations, 5);
  EXPECT_EQ(calls, 6);

  // Early stopping: a learning rate large enough to oscillate makes the
  // validation error stop improving.
  cfg.early_stopping = true;
  cfg.patience = 3;
  cfg.learning_rate = 40.0;
  cfg.schedule = WeightSchedule::Constant;
  cfg.init = InitScheme::Xavier;
  r = train_backprop(net, p.train, &p.val, cfg, 5);
  EXPECT_EQ(r.stop, StopReason::ValidationStop);
  double best = r.val_history.front();
  for (double v : r.val_history) best = std::min(best, v);
  EXPECT_EQ(r.val_mse, best);
  EXPECT_EQ(r.iterations - r.best_iteration, 3);

  BackpropConfig bad;
  bad.early_stopping = true;
  EXPECT_THROW(train_backprop(net, p.train, nullptr, bad, 1), TrainingError);
  Dataset wrong{Eigen::MatrixXd::Zero(3, 10), Eigen::MatrixXd::Zero(1, 10)};
  EXPECT_THROW(train_backprop(net, wrong, nullptr, BackpropConfig{}, 1), TrainingError);
}

TEST(TrainBackprop, MomentumAndDropoutTrain) {
  const Problem p = problem();
  Mlp net(2, {10}, 1);
  net.set_dropout(0.2);
  BackpropConfig cfg;
  cfg.init = InitScheme::Xavier;
  cfg.momentum = 0.9;
  cfg.max_iterations = 500;
  cfg.learning_rate = 0.5;
  const TrainResult r = train_backprop(net, p.train, nullptr, cfg, 5);
  EXPECT_LT(r.train_mse, 0.5 * r.train_history.front());
}

TEST(Determinism, SameSeedSameWeightsOtherSeedOtherWeights) {
  const Problem p = problem();
  auto bp = [&](std::uint64_t seed) {
    Mlp net(2, {6, 4}, 1);
    net.set_dropout(0.25);
    BackpropConfig cfg;
    cfg.max_iterations = 50;
    train_backprop(net, p.train, &p.val, cfg, seed);
    return net;
  };
  auto lm = [&](std::uint64_t seed) {
    Mlp net(2, {6}, 1);
    LmConfig cfg;
    cfg.epochs = 20;
    train_lm(net, p.train, &p.val, cfg, seed);
    return net;
  };
  EXPECT_TRUE(bp(11) == bp(11));
  EXPECT_FALSE(bp(11) == bp(12));
  EXPECT_TRUE(lm(11) == lm(11));
  EXPECT_FALSE(lm(11) == lm(12));
}

}  // namespace
}  // namespace hydrocast::nn
