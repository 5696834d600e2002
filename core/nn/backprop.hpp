// SPDX-License-Identifier: GPL-3.0-or-later
// Full-batch backpropagation (gradient descent on the MSE of loss.hpp) with
// the paper's preset: weights and biases uniform in [0, 1], learning rate
// 0.03, at most 2000 iterations, the nonlinear adaptive decreasing weight
// omega(t) (weight_schedule.hpp, sigmoid form, omega_max 0.9, omega_min 0.4)
// on the learning rate, and the stopping goal of the paper's eq. 22.
//
// Goal (eq. 22). The paper asks for a displacement error within 1 um on a
// displacement range of 239.746 - 6.104 = 233.642 mm, i.e. a normalised
// error of e = 1e-6 m / 0.233642 m = 4.28e-6. HydroCast's goal bounds the
// MSE over normalised outputs (mean of the squared normalised error over all
// samples and outputs): goal_mse = e^2 = 1.832e-11, so training stops when
// the normalised RMS error is at most the normalised 1 um. It does not bound
// the maximum error, and with the preset step size it is rarely reached
// before the 2000-iteration budget.
//
// Update at iteration t (t = 0, 1, ...):
//   v <- momentum * v - learning_rate * omega(t) * dE/dp;  p <- p + v
// with momentum 0 by default (plain steepest descent).
#pragma once

#include <cstdint>
#include <memory>

#include "nn/batch_pass.hpp"
#include "nn/dataset.hpp"
#include "nn/loss.hpp"
#include "nn/mlp.hpp"
#include "nn/training.hpp"
#include "nn/weight_schedule.hpp"

namespace hydrocast::nn {

inline constexpr double kPaperDisplacementRange = 0.239746 - 0.006104;  ///< m, paper section 3.3
inline constexpr double kPaperTolerance = 1e-6;                         ///< m, paper eq. 22
inline constexpr double kPaperGoalMse =
    (kPaperTolerance / kPaperDisplacementRange) * (kPaperTolerance / kPaperDisplacementRange);

struct BackpropConfig {
  double learning_rate = 0.03;
  int max_iterations = 2000;
  double goal_mse = kPaperGoalMse;  ///< stop when the training MSE (normalised) is <= this
  bool initialise = true;           ///< false: start from the network's current weights
  InitScheme init = InitScheme::Uniform01;
  WeightSchedule schedule = WeightSchedule::Sigmoid;
  double omega_max = kOmegaMax;
  double omega_min = kOmegaMin;
  int schedule_span = 0;  ///< t_max of the schedule; 0 means max_iterations
  double momentum = 0.0;
  bool early_stopping = false;  ///< needs validation data
  int patience = 6;             ///< validation checks without improvement before stopping
  bool restore_best = true;     ///< with early stopping, return the best validation weights
  /// false: the validation MSE is computed at the returned weights only (no
  /// val_history, no best weights), unless early stopping or a progress
  /// callback needs it every iteration. The weights do not change.
  bool validation_history = true;
  /// Threads of each full-batch pass (0: all cores). The sums run in the same
  /// order for any count (nn/batch_pass.hpp), so the weights do not depend on it.
  int threads = 1;
};

/// Trains `net` in place. `validation` may be null. The seed drives the
/// initialisation and the dropout masks. Throws TrainingError on bad data or
/// settings.
TrainResult train_backprop(Mlp& net, const Dataset& train, const Dataset* validation,
                           const BackpropConfig& config, std::uint64_t seed, const ProgressFn& progress = {});

/// One full-batch pass on fixed data with buffers kept between passes: the
/// building block of train_backprop, also used by the benchmark. Without
/// dropout the passes are those of nn/batch_pass.hpp on `threads` threads
/// (0: all cores); with dropout those of nn/loss.hpp.
class BackpropStep {
 public:
  BackpropStep(Mlp& net, const Dataset& data, int threads = 1);
  /// Forward and backward pass at the current weights; returns their MSE
  /// (of the thinned network when dropout_rng is given).
  double evaluate(Rng* dropout_rng = nullptr);
  /// E at the current weights, inference mode (no dropout).
  double mse();
  /// p += v, v = momentum * v - step * gradient (gradient of the last evaluate()).
  void apply(double step, double momentum = 0.0);
  /// evaluate() then apply(): one epoch. Returns the MSE before the update.
  double epoch(double step, Rng* dropout_rng = nullptr, double momentum = 0.0) {
    const double e = evaluate(dropout_rng);
    apply(step, momentum);
    return e;
  }
  const Eigen::VectorXd& gradient() const { return grad_; }

 private:
  Mlp& net_;
  const Dataset& data_;
  std::unique_ptr<BatchPass> pass_;  ///< null with dropout
  Workspace ws_;
  Eigen::VectorXd grad_;
  Eigen::VectorXd velocity_;
};

}  // namespace hydrocast::nn
