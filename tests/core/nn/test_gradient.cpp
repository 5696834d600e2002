// SPDX-License-Identifier: GPL-3.0-or-later
// The shared loss: dE/dp against central finite differences, and the
// blockwise J^T J, J^T r against a full Jacobian built by finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <ostream>

#include "nn/loss.hpp"
#include "nn/mlp.hpp"

namespace hydrocast::nn {
namespace {

struct Case {
  int inputs;
  std::vector<int> hidden;
  int outputs;
  OutputActivation out;
  double dropout;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.inputs;
  for (int h : c.hidden) *os << "-" << h;
  *os << "-" << c.outputs << (c.out == OutputActivation::Linear ? " linear" : " sigmoid") << " dropout "
      << c.dropout;
}

void random_fill(Eigen::MatrixXd& m, Rng& rng, double lo, double hi) {
  for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = uniform(rng, lo, hi);
}

Mlp make_net(const Case& c, std::uint64_t seed) {
  Mlp net(c.inputs, c.hidden, c.outputs, c.out);
  Rng rng(seed);
  for (Eigen::Index k = 0; k < net.parameter_count(); ++k) net.parameters()[k] = uniform(rng, -1.5, 1.5);
  if (c.dropout > 0.0) net.set_dropout(c.dropout);
  return net;
}

// Fourth-order central difference of f at p along coordinate k:
// [8 (f(p+h) - f(p-h)) - (f(p+2h) - f(p-2h))] / (12 h), truncation O(h^4).
double central_difference(const std::function<double(const Eigen::VectorXd&)>& f, Eigen::VectorXd p,
                          Eigen::Index k, double h) {
  const double p0 = p[k];
  auto at = [&](double d) {
    p[k] = p0 + d;
    return f(p);
  };
  return (8.0 * (at(h) - at(-h)) - (at(2 * h) - at(-2 * h))) / (12.0 * h);
}

double relative_error(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-6});
}

class GradientCheck : public ::testing::TestWithParam<Case> {};

TEST_P(GradientCheck, MatchesFiniteDifferences) {
  const Case c = GetParam();
  Mlp net = make_net(c, 17);
  Rng rng(23);
  Eigen::MatrixXd x(c.inputs, 13), t(c.outputs, 13);
  random_fill(x, rng, 0.0, 1.0);
  random_fill(t, rng, 0.0, 1.0);
  const std::uint64_t mask_seed = 99;

  Workspace ws;
  Eigen::VectorXd grad;
  Rng mask_rng(mask_seed);
  const double e = mse_gradient(net, x, t, ws, grad, c.dropout > 0 ? &mask_rng : nullptr);
  ASSERT_EQ(grad.size(), net.parameter_count());

  // The loss as a function of the parameters; with dropout the same masks
  // are drawn on every evaluation (same seed), so the thinned network is fixed.
  auto loss = [&](const Eigen::VectorXd& p) {
    Mlp m = net;
    m.set_parameters(p);
    Workspace w;
    Eigen::VectorXd g;
    Rng r(mask_seed);
    return mse_gradient(m, x, t, w, g, c.dropout > 0 ? &r : nullptr);
  };
  EXPECT_NEAR(loss(net.parameters()), e, 1e-15);
  if (c.dropout == 0.0) {
    EXPECT_NEAR(mse(net, x, t, ws), e, 1e-15);
  }

  double worst = 0.0;
  for (Eigen::Index k = 0; k < net.parameter_count(); ++k) {
    const double fd = central_difference(loss, net.parameters(), k, 1e-3);
    worst = std::max(worst, relative_error(grad[k], fd));
    EXPECT_LT(relative_error(grad[k], fd), 1e-6) << "parameter " << k << ": " << grad[k] << " vs " << fd;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", worst);
  RecordProperty("worst_relative_error", buf);
  // The check is not vacuous: the gradient is far from zero.
  EXPECT_GT(grad.cwiseAbs().maxCoeff(), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Shapes, GradientCheck,
                         ::testing::Values(Case{3, {4}, 1, OutputActivation::Linear, 0.0},
                                           Case{3, {4}, 1, OutputActivation::Sigmoid, 0.0},
                                           Case{4, {5, 3}, 1, OutputActivation::Linear, 0.0},
                                           Case{4, {5, 3}, 1, OutputActivation::Sigmoid, 0.0},
                                           Case{3, {4}, 3, OutputActivation::Linear, 0.0},
                                           Case{6, {4, 5}, 3, OutputActivation::Sigmoid, 0.0},
                                           Case{2, {}, 2, OutputActivation::Linear, 0.0},
                                           Case{4, {6, 5}, 2, OutputActivation::Linear, 0.3}));

// Full Jacobian of the residuals r = y - t (rows (sample, output)) by central
// differences of the network outputs.
Eigen::MatrixXd fd_jacobian(const Mlp& net, const Eigen::MatrixXd& x) {
  const Eigen::Index n = x.cols(), k_out = net.outputs();
  Eigen::MatrixXd j(n * k_out, net.parameter_count());
  for (Eigen::Index p = 0; p < net.parameter_count(); ++p) {
    const double h = 1e-3;
    auto out = [&](double d) {
      Mlp m = net;
      m.parameters()[p] += d;
      return Eigen::MatrixXd(m.forward(x));
    };
    const Eigen::MatrixXd d = (8.0 * (out(h) - out(-h)) - (out(2 * h) - out(-2 * h))) / (12.0 * h);
    for (Eigen::Index s = 0; s < n; ++s) {
      for (Eigen::Index k = 0; k < k_out; ++k) j(s * k_out + k, p) = d(k, s);
    }
  }
  return j;
}

class NormalEquations : public ::testing::TestWithParam<Case> {};

TEST_P(NormalEquations, BlockwiseMatchesFullFiniteDifferenceJacobian) {
  const Case c = GetParam();
  const Mlp net = make_net(c, 5);
  Rng rng(8);
  Eigen::MatrixXd x(c.inputs, 11), t(c.outputs, 11);
  random_fill(x, rng, 0.0, 1.0);
  random_fill(t, rng, 0.0, 1.0);

  const Eigen::MatrixXd j = fd_jacobian(net, x);
  const Eigen::MatrixXd y = net.forward(x);
  Eigen::VectorXd r(x.cols() * c.outputs);
  for (Eigen::Index s = 0; s < x.cols(); ++s) {
    for (int k = 0; k < c.outputs; ++k) r(s * c.outputs + k) = y(k, s) - t(k, s);
  }
  const Eigen::MatrixXd jtj_ref = j.transpose() * j;
  const Eigen::VectorXd jte_ref = j.transpose() * r;

  // Block sizes: one row, rows not a multiple of the outputs, a partial last
  // block, everything in one block.
  for (Eigen::Index block : {1, 4, 7, 256}) {
    Workspace ws;
    Eigen::MatrixXd jtj;
    Eigen::VectorXd jte;
    const double sse = normal_equations(net, x, t, block, jtj, jte, ws);
    EXPECT_NEAR(sse, r.squaredNorm(), 1e-12 * r.squaredNorm());
    ASSERT_EQ(jtj.rows(), net.parameter_count());
    EXPECT_LT((jtj - jtj_ref).cwiseAbs().maxCoeff(), 1e-9 * jtj_ref.cwiseAbs().maxCoeff())
        << "block " << block;
    EXPECT_LT((jte - jte_ref).cwiseAbs().maxCoeff(), 1e-9 * jte_ref.cwiseAbs().maxCoeff())
        << "block " << block;
    EXPECT_TRUE(jtj.isApprox(jtj.transpose(), 0.0)) << "symmetric";
  }
  // Consistency with the loss: dE/dp = 2 J^T r / (N K).
  Workspace ws;
  Eigen::VectorXd grad;
  mse_gradient(net, x, t, ws, grad);
  EXPECT_LT((grad - 2.0 * jte_ref / double(r.size())).cwiseAbs().maxCoeff(),
            1e-9 * grad.cwiseAbs().maxCoeff());
}

INSTANTIATE_TEST_SUITE_P(Shapes, NormalEquations,
                         ::testing::Values(Case{3, {4}, 1, OutputActivation::Linear, 0.0},
                                           Case{3, {4, 3}, 2, OutputActivation::Sigmoid, 0.0},
                                           Case{2, {3}, 3, OutputActivation::Linear, 0.0}));

// Weighted outputs: E_w = 1/(NK) sum_k w_k sum_n e_kn^2 equals the plain loss
// of the targets and outputs scaled by sqrt(w_k) (a second computation), its
// gradient matches finite differences of E_w, and the weighted normal
// equations are those of the sqrt(w)-scaled Jacobian built by differences.
TEST(WeightedLoss, EqualsScaledResidualsWithItsGradientAndNormalEquations) {
  for (const Case& c :
       {Case{3, {4}, 3, OutputActivation::Linear, 0.0}, Case{2, {3, 3}, 2, OutputActivation::Sigmoid, 0.0}}) {
    Mlp net = make_net(c, 21);
    Rng rng(22);
    Eigen::MatrixXd x(c.inputs, 9), t(c.outputs, 9);
    random_fill(x, rng, 0.0, 1.0);
    random_fill(t, rng, 0.0, 1.0);
    Eigen::VectorXd w(c.outputs);
    for (int k = 0; k < c.outputs; ++k) w(k) = 0.25 + 1.5 * k;
    Workspace ws;
    const Eigen::MatrixXd y = net.forward(x);
    const Eigen::MatrixXd e = (y - t).array().colwise() * w.array().sqrt();
    const double expect = e.squaredNorm() / static_cast<double>(t.size());
    EXPECT_NEAR(mse(net, x, t, ws, w), expect, 1e-14 * expect);
    // all weights 1 is the unweighted loss, bit for bit
    EXPECT_EQ(mse(net, x, t, ws, Eigen::VectorXd::Ones(c.outputs)), mse(net, x, t, ws));

    Eigen::VectorXd grad;
    EXPECT_NEAR(mse_gradient(net, x, t, ws, grad, nullptr, w), expect, 1e-14 * expect);
    auto f = [&](const Eigen::VectorXd& p) {
      Mlp m = net;
      m.set_parameters(p);
      Workspace w2;
      return mse(m, x, t, w2, w);
    };
    for (Eigen::Index k = 0; k < net.parameter_count(); ++k)
      EXPECT_LT(relative_error(grad[k], central_difference(f, net.parameters(), k, 1e-4)), 1e-6) << k;

    const Eigen::MatrixXd j = fd_jacobian(net, x);
    Eigen::MatrixXd jw = j;
    Eigen::VectorXd r(x.cols() * c.outputs);
    for (Eigen::Index s = 0; s < x.cols(); ++s)
      for (int k = 0; k < c.outputs; ++k) {
        const double sw = std::sqrt(w(k));
        r(s * c.outputs + k) = sw * (y(k, s) - t(k, s));
        jw.row(s * c.outputs + k) *= sw;
      }
    Eigen::MatrixXd jtj;
    Eigen::VectorXd jte;
    const double sse = normal_equations(net, x, t, 5, jtj, jte, ws, w);
    EXPECT_NEAR(sse, r.squaredNorm(), 1e-12 * r.squaredNorm());
    const Eigen::MatrixXd jtj_ref = jw.transpose() * jw;
    EXPECT_LT((jtj - jtj_ref).cwiseAbs().maxCoeff(), 1e-9 * jtj_ref.cwiseAbs().maxCoeff());
    EXPECT_LT((jte - jw.transpose() * r).cwiseAbs().maxCoeff(), 1e-9 * jte.cwiseAbs().maxCoeff());
    // a weight vector of the wrong length or with a negative weight is refused
    EXPECT_ANY_THROW(mse(net, x, t, ws, Eigen::VectorXd::Ones(c.outputs + 1)));
    EXPECT_ANY_THROW(mse(net, x, t, ws, -Eigen::VectorXd::Ones(c.outputs)));
  }
}

}  // namespace
}  // namespace hydrocast::nn
