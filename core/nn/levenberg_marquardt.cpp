// SPDX-License-Identifier: GPL-3.0-or-later
#include "nn/levenberg_marquardt.hpp"

#include <Eigen/Cholesky>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "nn/errors.hpp"
#include "nn/loss.hpp"

namespace hydrocast::nn {

TrainResult train_lm(Mlp& net, const Dataset& train, const Dataset* validation, const LmConfig& config,
                     std::uint64_t seed, const ProgressFn& progress) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto check = [&net](const Dataset& d, const char* what) {
    if (d.inputs.rows() != net.inputs() || d.targets.rows() != net.outputs() ||
        d.inputs.cols() != d.targets.cols() || d.inputs.cols() == 0) {
      throw TrainingError(std::string(what) + ": shape does not match the network (" +
                          std::to_string(net.inputs()) + " inputs, " + std::to_string(net.outputs()) +
                          " outputs)");
    }
  };
  check(train, "training data");
  if (validation) check(*validation, "validation data");
  if (config.block_rows <= 0) throw TrainingError("block_rows: must be positive");
  if (!(config.mu > 0.0) || !(config.mu_inc > 1.0) || !(config.mu_dec > 0.0 && config.mu_dec < 1.0)) {
    throw TrainingError("mu, mu_inc, mu_dec: need mu > 0, mu_inc > 1, 0 < mu_dec < 1");
  }

  Rng rng(seed);
  if (config.initialise) net.initialise(config.init, rng);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double count = static_cast<double>(train.targets.size());
  Workspace ws;
  Workspace eval_ws;
  Eigen::MatrixXd jtj;
  Eigen::VectorXd jte;
  Eigen::MatrixXd a;
  Eigen::VectorXd dp;
  double perf =
      normal_equations(net, train.inputs, train.targets, config.block_rows, jtj, jte, ws, train.weights) /
      count;
  double mu = config.mu;

  TrainResult res;
  Eigen::VectorXd best = net.parameters();
  double best_val = std::numeric_limits<double>::infinity();
  int fails = 0;

  for (int epoch = 0;; ++epoch) {
    const double val_mse = validation ? mse(net, *validation, eval_ws) : nan;
    res.train_history.push_back(perf);
    if (validation) res.val_history.push_back(val_mse);
    res.iterations = epoch;
    if (validation) {
      if (val_mse < best_val) {
        best_val = val_mse;
        best = net.parameters();
        res.best_iteration = epoch;
        fails = 0;
      } else if (val_mse > best_val) {
        ++fails;
      }
    }
    const double gradient = 2.0 * jte.norm() / count;
    if (progress) {
      const TrainProgress p{epoch, perf, val_mse, mu,
                            std::chrono::duration<double>(Clock::now() - t0).count()};
      if (!progress(p)) {
        res.stop = StopReason::Cancelled;
        break;
      }
    }
    if (!std::isfinite(perf)) {
      res.stop = StopReason::NonFinite;
      break;
    }
    if (perf <= config.goal_mse) {
      res.stop = StopReason::Goal;
      break;
    }
    if (gradient <= config.min_gradient) {
      res.stop = StopReason::MinGradient;
      break;
    }
    if (mu > config.mu_max) {
      res.stop = StopReason::MuMax;
      break;
    }
    if (validation && fails >= config.max_fail) {
      res.stop = StopReason::ValidationStop;
      break;
    }
    if (epoch >= config.epochs) {
      res.stop = StopReason::MaxIterations;
      break;
    }

    const Eigen::VectorXd p0 = net.parameters();
    bool accepted = false;
    while (mu <= config.mu_max) {
      a = jtj;
      a.diagonal().array() += mu;
      Eigen::LLT<Eigen::MatrixXd> llt(a);
      if (llt.info() == Eigen::Success) {
        dp = llt.solve(jte);
        net.parameters() = p0 - dp;
        const double perf2 = mse(net, train, eval_ws);
        if (perf2 < perf) {
          mu = std::max(mu * config.mu_dec, 1e-20);
          accepted = true;
          break;
        }
      }
      mu *= config.mu_inc;
    }
    if (accepted) {
      perf =
          normal_equations(net, train.inputs, train.targets, config.block_rows, jtj, jte, ws, train.weights) /
          count;
    } else {
      net.set_parameters(p0);
    }
  }

  finish_training(net, res, validation != nullptr, best, train, validation, eval_ws,
                  std::chrono::duration<double>(Clock::now() - t0).count());
  return res;
}

}  // namespace hydrocast::nn
