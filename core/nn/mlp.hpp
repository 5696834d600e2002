// SPDX-License-Identifier: GPL-3.0-or-later
// Dense feed-forward network (multilayer perceptron) of HydroCast: logistic
// (sigmoid) hidden units, a linear or logistic output layer, inverted dropout
// in the hidden layers during training only.
//
// Data layout: a batch is an Eigen::MatrixXd of features x samples, column
// major, so each column is one sample and a layer is one matrix product
// A_{l+1} = f(W_l * A_l + b_l) over the whole batch.
//
// Parameters live in one contiguous vector, layer after layer; layer l holds
// its weight matrix W_l (outputs x inputs, column major: W_l(i, j) at
// offset + i + j * outputs) followed by its bias vector b_l. weights(l) and
// bias(l) are views into that vector, so flattening for Levenberg-Marquardt
// or gradient checks costs nothing.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

#include "nn/logistic_exp.hpp"
#include "nn/random.hpp"

namespace hydrocast::nn {

enum class OutputActivation { Linear, Sigmoid };

/// Weight initialisation. The draw order is fixed (layer by layer, W_l column
/// major then b_l), so a seed gives the same network on every platform.
enum class InitScheme {
  /// Weights and biases uniform in [0, 1): the paper's preset.
  Uniform01,
  /// Glorot/Xavier uniform: W in [-a, a], a = sqrt(6 / (fan_in + fan_out)), b = 0.
  Xavier,
  /// Nguyen-Widrow: each hidden unit's weight vector drawn in [-0.5, 0.5] and
  /// scaled to norm 0.7 * H^(1/fan_in), its bias uniform in [-that, that];
  /// the output layer uniform in [-0.5, 0.5].
  NguyenWidrow,
};

std::string_view to_string(OutputActivation a);
std::string_view to_string(InitScheme s);

/// The logistic function 1 / (1 + exp(-z)) of forward_one, with the
/// exponential of logistic_exp.hpp (the real-time predictor's exact mode
/// computes the same bits four units at a time).
inline double logistic(double z) { return 1.0 / (1.0 + logistic_exp(-z)); }

class Mlp {
 public:
  Mlp() = default;
  /// A network with `inputs` inputs, one hidden layer per entry of `hidden`
  /// (each > 0; none is allowed) and `outputs` outputs; parameters are zero
  /// until initialise() or set_parameters(). Throws ModelError on a bad shape.
  Mlp(int inputs, std::vector<int> hidden, int outputs, OutputActivation output = OutputActivation::Linear);

  int inputs() const { return inputs_; }
  int outputs() const { return outputs_; }
  const std::vector<int>& hidden() const { return hidden_; }
  OutputActivation output_activation() const { return output_; }
  /// Number of weight layers (hidden layers + 1).
  int layer_count() const { return static_cast<int>(hidden_.size()) + 1; }
  int layer_inputs(int layer) const;
  int layer_outputs(int layer) const;

  /// Dropout rate p in [0, 1) of hidden layer h (0-based), applied only by the
  /// training passes (inverted dropout: kept units are scaled by 1/(1-p), so
  /// inference uses the weights as they are).
  double dropout(int hidden_layer) const { return dropout_.at(static_cast<std::size_t>(hidden_layer)); }
  const std::vector<double>& dropout_rates() const { return dropout_; }
  void set_dropout(double rate);  ///< every hidden layer
  void set_dropout(int hidden_layer, double rate);
  bool has_dropout() const;

  Eigen::Index parameter_count() const { return params_.size(); }
  const Eigen::VectorXd& parameters() const { return params_; }
  Eigen::VectorXd& parameters() { return params_; }
  /// Throws ModelError if the size differs from parameter_count().
  void set_parameters(const Eigen::Ref<const Eigen::VectorXd>& p);
  Eigen::Index weights_offset(int layer) const { return offsets_.at(static_cast<std::size_t>(layer)); }
  Eigen::Index bias_offset(int layer) const;

  Eigen::Map<Eigen::MatrixXd> weights(int layer);
  Eigen::Map<const Eigen::MatrixXd> weights(int layer) const;
  Eigen::Map<Eigen::VectorXd> bias(int layer);
  Eigen::Map<const Eigen::VectorXd> bias(int layer) const;

  void initialise(InitScheme scheme, Rng& rng);
  void initialise(InitScheme scheme, std::uint64_t seed);

  /// Inference on a batch (inputs x samples); never applies dropout.
  void forward(const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::MatrixXd& y) const;
  Eigen::MatrixXd forward(const Eigen::Ref<const Eigen::MatrixXd>& x) const;
  /// Inference on one sample.
  Eigen::VectorXd forward_one(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  friend bool operator==(const Mlp& a, const Mlp& b);

 private:
  int inputs_ = 0;
  int outputs_ = 0;
  std::vector<int> hidden_;
  OutputActivation output_ = OutputActivation::Linear;
  std::vector<double> dropout_;
  std::vector<Eigen::Index> offsets_;  // start of W_l in params_
  Eigen::VectorXd params_;
};

}  // namespace hydrocast::nn
