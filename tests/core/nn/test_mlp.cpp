// SPDX-License-Identifier: GPL-3.0-or-later
// Mlp: shapes, parameter layout, forward pass against hand computation,
// initialisation determinism, dropout only in training passes.
#include <gtest/gtest.h>

#include <cmath>

#include "nn/errors.hpp"
#include "nn/loss.hpp"
#include "nn/mlp.hpp"

namespace hydrocast::nn {
namespace {

double sig(double z) { return 1.0 / (1.0 + std::exp(-z)); }

TEST(Mlp, ParameterLayoutAndCount) {
  Mlp net(3, {4, 2}, 2);
  EXPECT_EQ(net.layer_count(), 3);
  EXPECT_EQ(net.parameter_count(), 4 * 3 + 4 + 2 * 4 + 2 + 2 * 2 + 2);
  EXPECT_EQ(net.weights_offset(0), 0);
  EXPECT_EQ(net.bias_offset(0), 12);
  EXPECT_EQ(net.weights_offset(1), 16);
  EXPECT_EQ(net.bias_offset(1), 24);
  EXPECT_EQ(net.weights_offset(2), 26);
  // W_l(i, j) sits at offset + i + j * rows.
  net.parameters().setLinSpaced(net.parameter_count(), 0.0, double(net.parameter_count() - 1));
  EXPECT_EQ(net.weights(0)(1, 2), 1 + 2 * 4);
  EXPECT_EQ(net.bias(1)(1), 25);
  EXPECT_EQ(net.weights(2)(0, 1), 26 + 2);
}

TEST(Mlp, RejectsBadShapes) {
  EXPECT_THROW(Mlp(0, {3}, 1), ModelError);
  EXPECT_THROW(Mlp(2, {3, 0}, 1), ModelError);
  EXPECT_THROW(Mlp(2, {3}, 0), ModelError);
  Mlp net(2, {3}, 1);
  EXPECT_THROW(net.set_parameters(Eigen::VectorXd::Zero(3)), ModelError);
  EXPECT_THROW(net.set_dropout(1.0), ModelError);
  EXPECT_THROW(net.forward_one(Eigen::VectorXd::Zero(3)), ModelError);
}

TEST(Mlp, ForwardMatchesHandComputation) {
  // 2-2-1, linear output; values worked out by hand below.
  Mlp net(2, {2}, 1);
  net.weights(0) << 0.5, -1.0, 2.0, 0.25;
  net.bias(0) << 0.1, -0.2;
  net.weights(1) << 1.5, -0.5;
  net.bias(1) << 0.3;
  const double x0 = 0.4, x1 = 0.8;
  const double h0 = sig(0.5 * x0 - 1.0 * x1 + 0.1);   // sig(-0.5)
  const double h1 = sig(2.0 * x0 + 0.25 * x1 - 0.2);  // sig(0.8)
  const double y = 1.5 * h0 - 0.5 * h1 + 0.3;
  Eigen::Vector2d x(x0, x1);
  EXPECT_NEAR(net.forward_one(x)(0), y, 1e-15);
  EXPECT_NEAR(h0, 0.3775406687981454, 1e-15);

  Mlp sig_out(2, {2}, 1, OutputActivation::Sigmoid);
  sig_out.set_parameters(net.parameters());
  EXPECT_NEAR(sig_out.forward_one(x)(0), sig(y), 1e-15);
}

TEST(Mlp, BatchForwardEqualsSingleSample) {
  Mlp net(3, {5, 4}, 2, OutputActivation::Sigmoid);
  net.initialise(InitScheme::Xavier, 11);
  net.bias(0).setConstant(0.2);
  Rng rng(5);
  Eigen::MatrixXd x(3, 7);
  for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] = uniform01(rng);
  const Eigen::MatrixXd y = net.forward(x);
  ASSERT_EQ(y.rows(), 2);
  ASSERT_EQ(y.cols(), 7);
  for (Eigen::Index n = 0; n < x.cols(); ++n) {
    const Eigen::VectorXd yn = net.forward_one(x.col(n));
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(y(k, n), yn(k), 1e-14);
  }
}

TEST(Mlp, InitialisationDeterministicPerSeed) {
  for (InitScheme s : {InitScheme::Uniform01, InitScheme::Xavier, InitScheme::NguyenWidrow}) {
    Mlp a(5, {12}, 1), b(5, {12}, 1), c(5, {12}, 1);
    a.initialise(s, 42);
    b.initialise(s, 42);
    c.initialise(s, 43);
    EXPECT_TRUE(a == b) << to_string(s);
    EXPECT_FALSE(a == c) << to_string(s);
  }
}

TEST(Mlp, Uniform01InitialisationRangeAndFirstDraw) {
  Mlp net(4, {6}, 2);
  net.initialise(InitScheme::Uniform01, 7);
  EXPECT_GE(net.parameters().minCoeff(), 0.0);
  EXPECT_LT(net.parameters().maxCoeff(), 1.0);
  // The first parameter is the first draw of mt19937_64(7) mapped by 2^-53 * (x >> 11).
  std::mt19937_64 g(7);
  EXPECT_EQ(net.parameters()[0], static_cast<double>(g() >> 11) / 9007199254740992.0);
}

TEST(Mlp, NguyenWidrowScalesHiddenRows) {
  Mlp net(4, {9}, 1);
  net.initialise(InitScheme::NguyenWidrow, 3);
  const double beta = 0.7 * std::pow(9.0, 1.0 / 4.0);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(net.weights(0).row(i).norm(), beta, 1e-12);
  EXPECT_LE(net.bias(0).cwiseAbs().maxCoeff(), beta);
}

TEST(Mlp, DropoutOnlyInTrainingPasses) {
  Mlp net(3, {50}, 1);
  net.initialise(InitScheme::Xavier, 1);
  Eigen::MatrixXd x = Eigen::MatrixXd::Constant(3, 40, 0.5);
  x.row(1).setLinSpaced(40, 0.0, 1.0);
  const Eigen::MatrixXd y_plain = net.forward(x);
  net.set_dropout(0.5);
  ASSERT_TRUE(net.has_dropout());
  // Inference: dropout has no effect.
  const Eigen::MatrixXd y_inf = net.forward(x);
  EXPECT_TRUE((y_inf.array() == y_plain.array()).all());
  Workspace ws;
  EXPECT_TRUE((forward_pass(net, x, ws, nullptr).array() == y_plain.array()).all());
  // Training pass: hidden units are zero or scaled by 1/(1-p) = 2.
  Rng rng(9);
  forward_pass(net, x, ws, &rng);
  const Eigen::MatrixXd& h = ws.act[0];
  Eigen::MatrixXd s = net.weights(0) * x;
  s.colwise() += net.bias(0);
  s = s.unaryExpr([](double z) { return sig(z); });
  int zeros = 0;
  for (Eigen::Index k = 0; k < h.size(); ++k) {
    if (h.data()[k] == 0.0) {
      ++zeros;
    } else {
      EXPECT_NEAR(h.data()[k], 2.0 * s.data()[k], 1e-15);
    }
  }
  const double frac = double(zeros) / double(h.size());
  EXPECT_GT(frac, 0.4);  // 2000 Bernoulli(0.5) draws: 0.5 +- 0.011 (1 sigma)
  EXPECT_LT(frac, 0.6);
  EXPECT_FALSE((ws.act.back().array() == y_plain.array()).all());
  // Same seed, same mask; another seed, another mask.
  Rng r1(9), r2(9), r3(10);
  Workspace w1, w2, w3;
  forward_pass(net, x, w1, &r1);
  forward_pass(net, x, w2, &r2);
  forward_pass(net, x, w3, &r3);
  EXPECT_TRUE((w1.act[0].array() == w2.act[0].array()).all());
  EXPECT_FALSE((w1.act[0].array() == w3.act[0].array()).all());
}

}  // namespace
}  // namespace hydrocast::nn
