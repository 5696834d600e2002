// SPDX-License-Identifier: GPL-3.0-or-later
// The loss of every HydroCast trainer and its derivatives, written once.
//
// Loss: mean squared error over normalised targets,
//   E = 1/(N*K) * sum_n sum_k w_k (y_kn - t_kn)^2,
// N samples, K outputs (the mean runs over samples and outputs), w_k the
// weight of output k (every w_k = 1 when no weights are given). With
// weights, the residuals of Levenberg-Marquardt are sqrt(w_k) (y_kn - t_kn).
// Gradient: dE/dp for every parameter in the order of Mlp::parameters().
// Levenberg-Marquardt: residuals r = y - t, Jacobian J = dr/dp with one row per
// (sample, output); J^T J and J^T r are accumulated over blocks of rows so
// that J is never held whole.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "nn/dataset.hpp"
#include "nn/mlp.hpp"
#include "nn/random.hpp"
#include "nn/training.hpp"

namespace hydrocast::nn {

/// Buffers reused across passes over a batch; sized on first use, kept while
/// the batch size stays the same. One workspace per thread.
struct Workspace {
  std::vector<Eigen::MatrixXd> act;    ///< act[l]: output of layer l (after dropout for hidden layers)
  std::vector<Eigen::MatrixXd> delta;  ///< delta[l]: dE/d(pre-activation) of layer l
  std::vector<double> keep;            ///< keep probability 1 - p of each layer used in the last pass
  Eigen::MatrixXd jt;                  ///< block of J^T (parameters x rows)
  Eigen::VectorXd residual;            ///< residuals of the rows of jt
};

/// Forward pass in training mode: dropout is applied in the hidden layers
/// when `dropout_rng` is non-null (masks drawn in column-major order, layer by
/// layer); with a null generator this is inference. Returns ws.act.back().
const Eigen::MatrixXd& forward_pass(const Mlp& net, const Eigen::Ref<const Eigen::MatrixXd>& x, Workspace& ws,
                                    Rng* dropout_rng = nullptr);

/// E at the current parameters (inference mode, no dropout).
/// `w`: the outputs' weights (empty: all 1), also in the functions below.
double mse(const Mlp& net, const Eigen::Ref<const Eigen::MatrixXd>& x,
           const Eigen::Ref<const Eigen::MatrixXd>& t, Workspace& ws, const Eigen::VectorXd& w = {});
/// E of a dataset with its weights.
double mse(const Mlp& net, const Dataset& d, Workspace& ws);

/// E and dE/dp (written to grad, resized to parameter_count()). With a
/// non-null dropout_rng the pass is a training pass with dropout, and E and
/// the gradient are those of the thinned network.
double mse_gradient(const Mlp& net, const Eigen::Ref<const Eigen::MatrixXd>& x,
                    const Eigen::Ref<const Eigen::MatrixXd>& t, Workspace& ws, Eigen::VectorXd& grad,
                    Rng* dropout_rng = nullptr, const Eigen::VectorXd& w = {});

/// Gauss-Newton quantities for Levenberg-Marquardt over all N*K residual
/// rows: jtj = J^T J (full symmetric P x P), jte = J^T r (P), returns the sum
/// of squared residuals (weighted: the rows of output k scaled by sqrt(w_k)). Rows are processed `block_rows`
/// at a time (max(1, block_rows / K) samples per block). No dropout.
double normal_equations(const Mlp& net, const Eigen::Ref<const Eigen::MatrixXd>& x,
                        const Eigen::Ref<const Eigen::MatrixXd>& t, Eigen::Index block_rows,
                        Eigen::MatrixXd& jtj, Eigen::VectorXd& jte, Workspace& ws,
                        const Eigen::VectorXd& w = {});

/// The end of a training run, shared by the trainers: with `restore` the
/// best weights are put back, else the last iteration's are the ones
/// returned; then the result's training and validation MSE at the returned
/// weights (validation NaN without data) and its wall time.
void finish_training(Mlp& net, TrainResult& res, bool restore, const Eigen::VectorXd& best,
                     const Dataset& train, const Dataset* validation, Workspace& ws, double wall_seconds);
/// The same with the MSEs at the returned weights measured by the trainer's
/// own passes: train_mse(), and val_mse() where given (else NaN).
void finish_training(Mlp& net, TrainResult& res, bool restore, const Eigen::VectorXd& best,
                     const std::function<double()>& train_mse, const std::function<double()>& val_mse,
                     double wall_seconds);

}  // namespace hydrocast::nn
