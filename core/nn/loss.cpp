// SPDX-License-Identifier: GPL-3.0-or-later
#include "nn/loss.hpp"

#include <cmath>
#include <limits>

#include <string>

#include "nn/errors.hpp"

namespace hydrocast::nn {
namespace {

void check_shapes(const Mlp& net, const Eigen::Ref<const Eigen::MatrixXd>& x,
                  const Eigen::Ref<const Eigen::MatrixXd>& t) {
  if (x.rows() != net.inputs()) {
    throw TrainingError("inputs: expected " + std::to_string(net.inputs()) + " rows, got " +
                        std::to_string(x.rows()));
  }
  if (t.rows() != net.outputs()) {
    throw TrainingError("targets: expected " + std::to_string(net.outputs()) + " rows, got " +
                        std::to_string(t.rows()));
  }
  if (t.cols() != x.cols()) {
    throw TrainingError("targets: " + std::to_string(t.cols()) + " samples but inputs have " +
                        std::to_string(x.cols()));
  }
  if (x.cols() == 0) throw TrainingError("no samples");
}

void check_weights(const Mlp& net, const Eigen::VectorXd& w) {
  if (w.size() == 0) return;
  if (w.size() != net.outputs())
    throw TrainingError("output weights: expected " + std::to_string(net.outputs()) + ", got " +
                        std::to_string(w.size()));
  if (!(w.array() >= 0.0).all() || !w.allFinite())
    throw TrainingError("output weights: every weight must be finite and >= 0");
}

// sum_k w_k sum_n e_kn^2 (unweighted when w is empty), on an expression: no temporary matrix
template <class E>
double weighted_sse(const Eigen::MatrixBase<E>& e, const Eigen::VectorXd& w) {
  if (w.size() == 0) return e.squaredNorm();
  return (e.array().square().rowwise().sum() * w.array()).sum();
}

void apply_dropout(Eigen::MatrixXd& a, double keep, Rng& rng) {
  const double scale = 1.0 / keep;
  double* p = a.data();
  const Eigen::Index n = a.size();
  for (Eigen::Index k = 0; k < n; ++k) p[k] = uniform01(rng) < keep ? p[k] * scale : 0.0;
}

// Backpropagates ws.delta.back() (dE/dz of the output layer, already set)
// through the network and writes dE/dp to grad.
void backward(const Mlp& net, const Eigen::Ref<const Eigen::MatrixXd>& x, Workspace& ws,
              Eigen::VectorXd& grad) {
  grad.resize(net.parameter_count());
  for (int l = net.layer_count() - 1; l >= 0; --l) {
    Eigen::Map<Eigen::MatrixXd> gw(grad.data() + net.weights_offset(l), net.layer_outputs(l),
                                   net.layer_inputs(l));
    Eigen::Map<Eigen::VectorXd> gb(grad.data() + net.bias_offset(l), net.layer_outputs(l));
    const Eigen::MatrixXd& d = ws.delta[static_cast<std::size_t>(l)];
    if (l == 0) {
      gw.noalias() = d * x.transpose();
    } else {
      gw.noalias() = d * ws.act[static_cast<std::size_t>(l - 1)].transpose();
    }
    gb.noalias() = d.rowwise().sum();
    if (l > 0) {
      const auto lp = static_cast<std::size_t>(l - 1);
      Eigen::MatrixXd& dp = ws.delta[lp];
      const Eigen::MatrixXd& a = ws.act[lp];
      dp.noalias() = net.weights(l).transpose() * d;
      // a = m * s with m in {0, 1/q}: d a / d z = m s (1 - s) = a (1 - q a).
      const double q = ws.keep[lp];
      if (q == 1.0) {
        dp.array() *= a.array() * (1.0 - a.array());
      } else {
        dp.array() *= a.array() * (1.0 - q * a.array());
      }
    }
  }
}

}  // namespace

const Eigen::MatrixXd& forward_pass(const Mlp& net, const Eigen::Ref<const Eigen::MatrixXd>& x, Workspace& ws,
                                    Rng* dropout_rng) {
  const auto layers = static_cast<std::size_t>(net.layer_count());
  ws.act.resize(layers);
  ws.delta.resize(layers);
  ws.keep.assign(layers, 1.0);
  for (std::size_t l = 0; l < layers; ++l) {
    const int li = static_cast<int>(l);
    const bool last = l + 1 == layers;
    Eigen::MatrixXd& a = ws.act[l];
    if (l == 0) {
      a.noalias() = net.weights(0) * x;
    } else {
      a.noalias() = net.weights(li) * ws.act[l - 1];
    }
    a.colwise() += net.bias(li);
    if (!last || net.output_activation() == OutputActivation::Sigmoid) {
      a.array() = (1.0 + (-a.array()).exp()).inverse();
    }
    if (!last && dropout_rng != nullptr && net.dropout(li) > 0.0) {
      ws.keep[l] = 1.0 - net.dropout(li);
      apply_dropout(a, ws.keep[l], *dropout_rng);
    }
  }
  return ws.act.back();
}

double mse(const Mlp& net, const Eigen::Ref<const Eigen::MatrixXd>& x,
           const Eigen::Ref<const Eigen::MatrixXd>& t, Workspace& ws, const Eigen::VectorXd& w) {
  check_shapes(net, x, t);
  check_weights(net, w);
  const Eigen::MatrixXd& y = forward_pass(net, x, ws, nullptr);
  return weighted_sse(y - t, w) / static_cast<double>(t.size());
}

double mse(const Mlp& net, const Dataset& d, Workspace& ws) {
  return mse(net, d.inputs, d.targets, ws, d.weights);
}

double mse_gradient(const Mlp& net, const Eigen::Ref<const Eigen::MatrixXd>& x,
                    const Eigen::Ref<const Eigen::MatrixXd>& t, Workspace& ws, Eigen::VectorXd& grad,
                    Rng* dropout_rng, const Eigen::VectorXd& w) {
  check_shapes(net, x, t);
  check_weights(net, w);
  const Eigen::MatrixXd& y = forward_pass(net, x, ws, dropout_rng);
  Eigen::MatrixXd& d = ws.delta.back();
  d.noalias() = y - t;
  const double e = weighted_sse(d, w) / static_cast<double>(t.size());
  d *= 2.0 / static_cast<double>(t.size());
  if (w.size() != 0) d.array().colwise() *= w.array();
  if (net.output_activation() == OutputActivation::Sigmoid) d.array() *= y.array() * (1.0 - y.array());
  backward(net, x, ws, grad);
  return e;
}

double normal_equations(const Mlp& net, const Eigen::Ref<const Eigen::MatrixXd>& x,
                        const Eigen::Ref<const Eigen::MatrixXd>& t, Eigen::Index block_rows,
                        Eigen::MatrixXd& jtj, Eigen::VectorXd& jte, Workspace& ws, const Eigen::VectorXd& w) {
  check_shapes(net, x, t);
  check_weights(net, w);
  const Eigen::Index p = net.parameter_count();
  const Eigen::Index k_out = net.outputs();
  const Eigen::Index n = x.cols();
  const Eigen::Index per_block = std::max<Eigen::Index>(1, block_rows / k_out);
  const int layers = net.layer_count();
  jtj.setZero(p, p);
  jte.setZero(p);
  double sse = 0.0;
  for (Eigen::Index start = 0; start < n; start += per_block) {
    const Eigen::Index b = std::min(per_block, n - start);
    const auto xb = x.middleCols(start, b);
    const Eigen::MatrixXd& y = forward_pass(net, xb, ws, nullptr);
    const Eigen::Index rows = b * k_out;
    if (ws.jt.rows() != p || ws.jt.cols() != rows) ws.jt.resize(p, rows);
    ws.residual.resize(rows);
    for (Eigen::Index k = 0; k < k_out; ++k) {
      const Eigen::Index col0 = k * b;
      // weighted rows: residual and Jacobian of output k scaled by sqrt(w_k)
      const double sw = w.size() == 0 ? 1.0 : std::sqrt(w(k));
      ws.residual.segment(col0, b) = sw * (y.row(k) - t.row(k).segment(start, b)).transpose();
      // Seed: d y_k / d z of the output layer, one row non-zero.
      Eigen::MatrixXd& dl = ws.delta.back();
      dl.setZero(k_out, b);
      if (net.output_activation() == OutputActivation::Sigmoid) {
        dl.row(k) = (sw * y.row(k).array() * (1.0 - y.row(k).array())).matrix();
      } else {
        dl.row(k).setConstant(sw);
      }
      for (int l = layers - 1; l >= 0; --l) {
        const auto lu = static_cast<std::size_t>(l);
        const Eigen::MatrixXd& d = ws.delta[lu];
        const Eigen::Index nout = net.layer_outputs(l);
        const Eigen::Index woff = net.weights_offset(l);
        for (Eigen::Index j = 0; j < net.layer_inputs(l); ++j) {
          auto blk = ws.jt.block(woff + j * nout, col0, nout, b);
          if (l == 0) {
            blk = (d.array().rowwise() * xb.row(j).array()).matrix();
          } else {
            blk = (d.array().rowwise() * ws.act[lu - 1].row(j).array()).matrix();
          }
        }
        ws.jt.block(net.bias_offset(l), col0, nout, b) = d;
        if (l > 0) {
          Eigen::MatrixXd& dp = ws.delta[lu - 1];
          const Eigen::MatrixXd& a = ws.act[lu - 1];
          dp.noalias() = net.weights(l).transpose() * d;
          dp.array() *= a.array() * (1.0 - a.array());
        }
      }
    }
    jtj.selfadjointView<Eigen::Lower>().rankUpdate(ws.jt);
    jte.noalias() += ws.jt * ws.residual;
    sse += ws.residual.squaredNorm();
  }
  jtj.triangularView<Eigen::StrictlyUpper>() = jtj.transpose();
  return sse;
}

void finish_training(Mlp& net, TrainResult& res, bool restore, const Eigen::VectorXd& best,
                     const std::function<double()>& train_mse, const std::function<double()>& val_mse,
                     double wall_seconds) {
  if (restore)
    net.set_parameters(best);
  else
    res.best_iteration = res.iterations;
  res.train_mse = train_mse();
  res.val_mse = val_mse ? val_mse() : std::numeric_limits<double>::quiet_NaN();
  res.wall_seconds = wall_seconds;
}

void finish_training(Mlp& net, TrainResult& res, bool restore, const Eigen::VectorXd& best,
                     const Dataset& train, const Dataset* validation, Workspace& ws, double wall_seconds) {
  std::function<double()> val;
  if (validation) val = [&] { return mse(net, *validation, ws); };
  finish_training(
      net, res, restore, best, [&] { return mse(net, train, ws); }, val, wall_seconds);
}

}  // namespace hydrocast::nn
