// SPDX-License-Identifier: GPL-3.0-or-later
// What every HydroCast trainer shares: progress reports with cancellation,
// the result record and the reasons a run stops.
#pragma once

#include <functional>
#include <string_view>
#include <vector>

namespace hydrocast::nn {

enum class StopReason {
  Goal,            ///< training MSE reached the goal
  MaxIterations,   ///< iteration / epoch budget used up
  ValidationStop,  ///< validation error did not improve for the allowed number of checks
  MinGradient,     ///< gradient norm below the minimum (Levenberg-Marquardt)
  MuMax,           ///< damping mu above mu_max (Levenberg-Marquardt)
  NonFinite,       ///< the error became NaN or infinite
  Cancelled,       ///< the progress callback returned false
};

std::string_view to_string(StopReason r);

struct TrainProgress {
  int iteration = 0;       ///< updates done so far
  double train_mse = 0.0;  ///< training MSE at the current weights (inference mode)
  double val_mse = 0.0;    ///< validation MSE, NaN without validation data
  double step = 0.0;       ///< backprop: learning rate * omega; LM: mu
  double elapsed_seconds = 0.0;
};

/// Called once per iteration before the update; return false to cancel.
using ProgressFn = std::function<bool(const TrainProgress&)>;

struct TrainResult {
  double train_mse = 0.0;  ///< at the returned weights, inference mode
  double val_mse = 0.0;    ///< at the returned weights; NaN without validation data
  int iterations = 0;      ///< weight updates performed
  int best_iteration = 0;  ///< iteration whose weights were returned
  double wall_seconds = 0.0;
  std::vector<double> train_history;  ///< training MSE per iteration (index = updates done)
  std::vector<double> val_history;    ///< validation MSE per iteration; empty without validation data
  StopReason stop = StopReason::MaxIterations;
};

}  // namespace hydrocast::nn
