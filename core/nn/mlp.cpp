// SPDX-License-Identifier: GPL-3.0-or-later
#include "nn/mlp.hpp"

#include <cmath>
#include <string>

#include "common/enum_names.hpp"
#include "nn/errors.hpp"

namespace hydrocast::nn {

namespace {
constexpr EnumNames<OutputActivation, 2> kOutputActivationNames{
    {{{OutputActivation::Linear, "linear"}, {OutputActivation::Sigmoid, "sigmoid"}}}};
constexpr EnumNames<InitScheme, 3> kInitSchemeNames{{{{InitScheme::Uniform01, "uniform01"},
                                                      {InitScheme::Xavier, "xavier"},
                                                      {InitScheme::NguyenWidrow, "nguyen_widrow"}}}};
}  // namespace

std::string_view to_string(OutputActivation a) { return kOutputActivationNames.name(a); }

std::string_view to_string(InitScheme s) { return kInitSchemeNames.name(s); }

Mlp::Mlp(int inputs, std::vector<int> hidden, int outputs, OutputActivation output)
    : inputs_(inputs), outputs_(outputs), hidden_(std::move(hidden)), output_(output) {
  if (inputs_ <= 0) throw ModelError("inputs: must be positive, got " + std::to_string(inputs_));
  if (outputs_ <= 0) throw ModelError("outputs: must be positive, got " + std::to_string(outputs_));
  for (std::size_t h = 0; h < hidden_.size(); ++h) {
    if (hidden_[h] <= 0) {
      throw ModelError("hidden[" + std::to_string(h) + "]: must be positive, got " +
                       std::to_string(hidden_[h]));
    }
  }
  dropout_.assign(hidden_.size(), 0.0);
  Eigen::Index off = 0;
  for (int l = 0; l < layer_count(); ++l) {
    offsets_.push_back(off);
    off += static_cast<Eigen::Index>(layer_outputs(l)) * (layer_inputs(l) + 1);
  }
  params_ = Eigen::VectorXd::Zero(off);
}

int Mlp::layer_inputs(int layer) const {
  return layer == 0 ? inputs_ : hidden_.at(static_cast<std::size_t>(layer - 1));
}

int Mlp::layer_outputs(int layer) const {
  return layer == layer_count() - 1 ? outputs_ : hidden_.at(static_cast<std::size_t>(layer));
}

Eigen::Index Mlp::bias_offset(int layer) const {
  return weights_offset(layer) + static_cast<Eigen::Index>(layer_outputs(layer)) * layer_inputs(layer);
}

void Mlp::set_dropout(double rate) {
  for (std::size_t h = 0; h < dropout_.size(); ++h) set_dropout(static_cast<int>(h), rate);
}

void Mlp::set_dropout(int hidden_layer, double rate) {
  if (hidden_layer < 0 || hidden_layer >= static_cast<int>(dropout_.size())) {
    throw ModelError("dropout[" + std::to_string(hidden_layer) + "]: no such hidden layer");
  }
  if (!(rate >= 0.0 && rate < 1.0)) {
    throw ModelError("dropout[" + std::to_string(hidden_layer) + "]: rate must be in [0, 1), got " +
                     std::to_string(rate));
  }
  dropout_[static_cast<std::size_t>(hidden_layer)] = rate;
}

bool Mlp::has_dropout() const {
  for (double p : dropout_) {
    if (p > 0.0) return true;
  }
  return false;
}

void Mlp::set_parameters(const Eigen::Ref<const Eigen::VectorXd>& p) {
  if (p.size() != params_.size()) {
    throw ModelError("parameters: expected " + std::to_string(params_.size()) + " values, got " +
                     std::to_string(p.size()));
  }
  params_ = p;
}

Eigen::Map<Eigen::MatrixXd> Mlp::weights(int layer) {
  return {params_.data() + weights_offset(layer), layer_outputs(layer), layer_inputs(layer)};
}
Eigen::Map<const Eigen::MatrixXd> Mlp::weights(int layer) const {
  return {params_.data() + weights_offset(layer), layer_outputs(layer), layer_inputs(layer)};
}
Eigen::Map<Eigen::VectorXd> Mlp::bias(int layer) {
  return {params_.data() + bias_offset(layer), layer_outputs(layer)};
}
Eigen::Map<const Eigen::VectorXd> Mlp::bias(int layer) const {
  return {params_.data() + bias_offset(layer), layer_outputs(layer)};
}

void Mlp::initialise(InitScheme scheme, std::uint64_t seed) {
  Rng rng(seed);
  initialise(scheme, rng);
}

void Mlp::initialise(InitScheme scheme, Rng& rng) {
  for (int l = 0; l < layer_count(); ++l) {
    auto w = weights(l);
    auto b = bias(l);
    const double fan_in = layer_inputs(l);
    const double fan_out = layer_outputs(l);
    const bool output_layer = l == layer_count() - 1;
    switch (scheme) {
      case InitScheme::Uniform01:
        for (Eigen::Index k = 0; k < w.size(); ++k) w.data()[k] = uniform01(rng);
        for (Eigen::Index k = 0; k < b.size(); ++k) b[k] = uniform01(rng);
        break;
      case InitScheme::Xavier: {
        const double a = std::sqrt(6.0 / (fan_in + fan_out));
        for (Eigen::Index k = 0; k < w.size(); ++k) w.data()[k] = uniform(rng, -a, a);
        b.setZero();
        break;
      }
      case InitScheme::NguyenWidrow: {
        for (Eigen::Index k = 0; k < w.size(); ++k) w.data()[k] = uniform(rng, -0.5, 0.5);
        if (output_layer) {
          for (Eigen::Index k = 0; k < b.size(); ++k) b[k] = uniform(rng, -0.5, 0.5);
        } else {
          const double beta = 0.7 * std::pow(fan_out, 1.0 / fan_in);
          for (Eigen::Index i = 0; i < w.rows(); ++i) {
            const double norm = w.row(i).norm();
            if (norm > 0.0) w.row(i) *= beta / norm;
          }
          for (Eigen::Index k = 0; k < b.size(); ++k) b[k] = uniform(rng, -beta, beta);
        }
        break;
      }
    }
  }
}

void Mlp::forward(const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::MatrixXd& y) const {
  if (x.rows() != inputs_) {
    throw ModelError("input: expected " + std::to_string(inputs_) + " rows (features), got " +
                     std::to_string(x.rows()));
  }
  Eigen::MatrixXd a;
  Eigen::MatrixXd next;
  for (int l = 0; l < layer_count(); ++l) {
    const bool last = l == layer_count() - 1;
    Eigen::MatrixXd& out = last ? y : next;
    if (l == 0) {
      out.noalias() = weights(l) * x;
    } else {
      out.noalias() = weights(l) * a;
    }
    out.colwise() += bias(l);
    if (!last || output_ == OutputActivation::Sigmoid) {
      out.array() = (1.0 + (-out.array()).exp()).inverse();
    }
    if (!last) a.swap(next);
  }
}

Eigen::MatrixXd Mlp::forward(const Eigen::Ref<const Eigen::MatrixXd>& x) const {
  Eigen::MatrixXd y;
  forward(x, y);
  return y;
}

Eigen::VectorXd Mlp::forward_one(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (x.size() != inputs_) {
    throw ModelError("input: expected " + std::to_string(inputs_) + " values, got " +
                     std::to_string(x.size()));
  }
  Eigen::VectorXd a = x;
  for (int l = 0; l < layer_count(); ++l) {
    Eigen::VectorXd z = bias(l);
    z.noalias() += weights(l) * a;
    if (l < layer_count() - 1 || output_ == OutputActivation::Sigmoid) {
      for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = logistic(z[i]);
    }
    a.swap(z);
  }
  return a;
}

bool operator==(const Mlp& a, const Mlp& b) {
  return a.inputs_ == b.inputs_ && a.outputs_ == b.outputs_ && a.hidden_ == b.hidden_ &&
         a.output_ == b.output_ && a.dropout_ == b.dropout_ && a.params_.size() == b.params_.size() &&
         (a.params_.array() == b.params_.array()).all();
}

}  // namespace hydrocast::nn
