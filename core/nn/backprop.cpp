// SPDX-License-Identifier: GPL-3.0-or-later
#include "nn/backprop.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "nn/errors.hpp"

namespace hydrocast::nn {

BackpropStep::BackpropStep(Mlp& net, const Dataset& data, int threads) : net_(net), data_(data) {
  grad_.setZero(net.parameter_count());
  if (!net.has_dropout())
    pass_ = std::make_unique<BatchPass>(net, data.inputs, data.targets, data.weights, threads);
}

double BackpropStep::mse() { return pass_ ? pass_->mse(net_) : nn::mse(net_, data_, ws_); }

double BackpropStep::evaluate(Rng* dropout_rng) {
  if (pass_ && (dropout_rng == nullptr || !net_.has_dropout())) return pass_->mse_gradient(net_, grad_);
  return mse_gradient(net_, data_.inputs, data_.targets, ws_, grad_, dropout_rng, data_.weights);
}

void BackpropStep::apply(double step, double momentum) {
  if (momentum == 0.0) {
    net_.parameters().noalias() -= step * grad_;
    return;
  }
  if (velocity_.size() != grad_.size()) velocity_.setZero(grad_.size());
  velocity_ = momentum * velocity_ - step * grad_;
  net_.parameters() += velocity_;
}

namespace {

void check_dataset(const Mlp& net, const Dataset& d, const char* what) {
  if (d.inputs.rows() != net.inputs() || d.targets.rows() != net.outputs() ||
      d.inputs.cols() != d.targets.cols() || d.inputs.cols() == 0) {
    throw TrainingError(std::string(what) + ": expected " + std::to_string(net.inputs()) +
                        " input rows and " + std::to_string(net.outputs()) +
                        " target rows with the same positive number of samples, got " +
                        std::to_string(d.inputs.rows()) + "x" + std::to_string(d.inputs.cols()) + " and " +
                        std::to_string(d.targets.rows()) + "x" + std::to_string(d.targets.cols()));
  }
}

}  // namespace

TrainResult train_backprop(Mlp& net, const Dataset& train, const Dataset* validation,
                           const BackpropConfig& config, std::uint64_t seed, const ProgressFn& progress) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  check_dataset(net, train, "training data");
  if (validation != nullptr) check_dataset(net, *validation, "validation data");
  if (config.max_iterations < 0) throw TrainingError("max_iterations: must be >= 0");
  if (!(config.learning_rate > 0.0)) throw TrainingError("learning_rate: must be positive");
  if (config.early_stopping && validation == nullptr)
    throw TrainingError("early_stopping: needs validation data");

  Rng rng(seed);
  if (config.initialise) net.initialise(config.init, rng);
  const bool dropout = net.has_dropout();
  const double span = config.schedule_span > 0 ? config.schedule_span : std::max(1, config.max_iterations);

  BackpropStep step(net, train, config.threads);
  Workspace eval_ws;
  // the validation MSE every iteration only where something reads it
  const bool track_val =
      validation != nullptr && (config.validation_history || config.early_stopping || progress);
  std::unique_ptr<BatchPass> val_pass;
  if (validation != nullptr)
    val_pass = std::make_unique<BatchPass>(net, validation->inputs, validation->targets, validation->weights,
                                           config.threads);
  TrainResult res;
  Eigen::VectorXd best = net.parameters();
  double best_val = std::numeric_limits<double>::infinity();
  int fails = 0;
  const double nan = std::numeric_limits<double>::quiet_NaN();

  for (int it = 0;; ++it) {
    const double pass_mse = step.evaluate(dropout ? &rng : nullptr);
    const double train_mse = dropout ? mse(net, train, eval_ws) : pass_mse;
    const double val_mse = track_val ? val_pass->mse(net) : nan;
    res.train_history.push_back(train_mse);
    if (track_val) res.val_history.push_back(val_mse);
    res.iterations = it;
    const double w = omega(config.schedule, it, span, config.omega_max, config.omega_min);
    if (track_val) {
      if (val_mse < best_val) {
        best_val = val_mse;
        best = net.parameters();
        res.best_iteration = it;
        fails = 0;
      } else {
        ++fails;
      }
    }
    if (progress) {
      const TrainProgress p{it, train_mse, val_mse, config.learning_rate * w,
                            std::chrono::duration<double>(Clock::now() - t0).count()};
      if (!progress(p)) {
        res.stop = StopReason::Cancelled;
        break;
      }
    }
    if (!std::isfinite(train_mse) || (track_val && !std::isfinite(val_mse))) {
      res.stop = StopReason::NonFinite;
      break;
    }
    if (train_mse <= config.goal_mse) {
      res.stop = StopReason::Goal;
      break;
    }
    if (config.early_stopping && fails >= config.patience) {
      res.stop = StopReason::ValidationStop;
      break;
    }
    if (it >= config.max_iterations) {
      res.stop = StopReason::MaxIterations;
      break;
    }
    step.apply(config.learning_rate * w, config.momentum);
  }

  // the returned MSEs from the same passes as the histories
  std::function<double()> val;
  if (val_pass) val = [&] { return val_pass->mse(net); };
  finish_training(
      net, res, config.early_stopping && config.restore_best, best, [&] { return step.mse(); }, val,
      std::chrono::duration<double>(Clock::now() - t0).count());
  return res;
}

}  // namespace hydrocast::nn
