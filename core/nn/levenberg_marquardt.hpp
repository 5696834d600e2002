// SPDX-License-Identifier: GPL-3.0-or-later
// Levenberg-Marquardt training with the semantics of MATLAB's trainlm:
// step dp = -(J^T J + mu I)^-1 J^T r on the residuals r = y - t; mu starts at
// 1e-3, is multiplied by 10 after a step that does not lower the training
// MSE (the step is retried) and by 0.1 after one that does; training stops
// when mu exceeds 1e10, the MSE reaches the goal, the gradient norm
// |dE/dp| = 2 |J^T r| / (N K) falls below min_gradient, the validation MSE
// has failed to improve max_fail (6) times in a row (early stopping; the best
// validation weights are returned), or after `epochs` (1000) updates.
// J^T J and J^T r are accumulated blockwise (loss.hpp, normal_equations), so
// the Jacobian is never held whole. Dropout is not applied: LM needs a
// deterministic objective to accept or reject a step.
#pragma once

#include <cstdint>

#include "nn/dataset.hpp"
#include "nn/mlp.hpp"
#include "nn/training.hpp"

namespace hydrocast::nn {

struct LmConfig {
  int epochs = 1000;
  double goal_mse = 0.0;
  double min_gradient = 1e-7;
  double mu = 1e-3;
  double mu_dec = 0.1;
  double mu_inc = 10.0;
  double mu_max = 1e10;
  int max_fail = 6;
  Eigen::Index block_rows = 256;  ///< Jacobian rows per block
  bool initialise = true;         ///< false: start from the network's current weights
  InitScheme init = InitScheme::NguyenWidrow;
};

/// Trains `net` in place; `validation` may be null (then no early stopping).
/// The seed drives the initialisation. Throws TrainingError on bad data.
TrainResult train_lm(Mlp& net, const Dataset& train, const Dataset* validation, const LmConfig& config,
                     std::uint64_t seed, const ProgressFn& progress = {});

}  // namespace hydrocast::nn
