// SPDX-License-Identifier: GPL-3.0-or-later
// Training data for core/nn: inputs and targets in the batch layout of
// mlp.hpp (features x samples, one column per sample), already normalised.
#pragma once

#include <Eigen/Core>

namespace hydrocast::nn {

struct Dataset {
  Eigen::MatrixXd inputs;   ///< inputs x samples
  Eigen::MatrixXd targets;  ///< outputs x samples
  /// Weight of each output in the loss (empty: every output 1). The trainers
  /// minimise 1/(N*K) sum_n sum_k w_k (y_kn - t_kn)^2; weights with mean 1
  /// keep the loss on the scale of the unweighted one (nn/loss.hpp).
  Eigen::VectorXd weights{};

  Eigen::Index size() const { return inputs.cols(); }
};

}  // namespace hydrocast::nn
