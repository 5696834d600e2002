// SPDX-License-Identifier: GPL-3.0-or-later
// The cascade with gating evaluated by FANN's fann_run (libfann, double
// build) on the same weights, for the latency comparison of latency.hpp and
// the benchmark. FANN's sigmoid is 1 / (1 + exp(-2 s z)) and it multiplies a
// linear output's sum by its steepness, so steepness 0.5 on the hidden layers
// and 1.0 on the output compute the logistic networks of core/nn exactly.
// Scaling, gating and the feature plumbing are done here, as in the
// real-time predictor, so that only the network evaluation differs.
#pragma once

#include <memory>

#include "predict/model.hpp"

namespace hydrocast::predict {

/// True when this build links libdoublefann (FannCascade usable).
bool fann_available();

class FannCascade {
 public:
  /// Throws std::runtime_error when FANN is not available.
  explicit FannCascade(const Model& m);
  ~FannCascade();
  FannCascade(const FannCascade&) = delete;
  FannCascade& operator=(const FannCascade&) = delete;

  /// x1 [m] (not const: fann_run writes the networks' neuron values).
  double predict(const Features& f);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hydrocast::predict
