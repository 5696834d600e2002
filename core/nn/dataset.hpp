// Training data for core/nn: inputs and targets in the batch layout of
// mlp.hpp (features x samples, one column per sample), already normalised.
#pragma once

#include <Eigen/Core>

namespace hydrocast::nn {

struct Dataset {
  Eigen::MatrixXd inputs;   ///< inputs x samples
  Eigen::MatrixXd targets;  ///< outputs x samples

  Eigen::Index size() const { return inputs.cols(); }
};

}  // namespace hydrocast::nn
