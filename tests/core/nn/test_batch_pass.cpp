// SPDX-License-Identifier: GPL-3.0-or-later
// The blocked full-batch passes of the backpropagation trainer against the
// loss of nn/loss.hpp: the same MSE and gradient to rounding, the same bits
// for any thread count and in the portable and the vectorised build, and
// partial blocks and chunks.
#include <gtest/gtest.h>

#include "nn/batch_pass.hpp"
#include "nn/errors.hpp"
#include "nn/loss.hpp"

namespace hydrocast::nn {
namespace {

struct Shape {
  int inputs;
  std::vector<int> hidden;
  int outputs;
  OutputActivation out;
  int samples;
};

Mlp make_net(const Shape& s, std::uint64_t seed) {
  Mlp net(s.inputs, s.hidden, s.outputs, s.out);
  Rng rng(seed);
  for (Eigen::Index k = 0; k < net.parameter_count(); ++k) net.parameters()[k] = uniform(rng, -1.5, 1.5);
  return net;
}

Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = uniform01(rng);
  return m;
}

class BatchPassShapes : public ::testing::TestWithParam<Shape> {};

TEST_P(BatchPassShapes, MatchesTheLossAndItsGradient) {
  const Shape s = GetParam();
  const Mlp net = make_net(s, 3);
  Rng rng(4);
  const Eigen::MatrixXd x = random_matrix(s.inputs, s.samples, rng);
  const Eigen::MatrixXd t = random_matrix(s.outputs, s.samples, rng);
  Eigen::VectorXd w(s.outputs);
  for (int k = 0; k < s.outputs; ++k) w(k) = 0.5 + k;
  for (const Eigen::VectorXd& weights : {Eigen::VectorXd(), w}) {
    Workspace ws;
    Eigen::VectorXd g_ref;
    const double e_ref = mse_gradient(net, x, t, ws, g_ref, nullptr, weights);
    BatchPass pass(net, x, t, weights);
    Eigen::VectorXd g;
    const double e = pass.mse_gradient(net, g);
    ASSERT_EQ(g.size(), net.parameter_count());
    EXPECT_NEAR(e, e_ref, 1e-13 * e_ref);
    EXPECT_EQ(pass.mse(net), e);
    EXPECT_LT((g - g_ref).cwiseAbs().maxCoeff(), 1e-12 * g_ref.cwiseAbs().maxCoeff());
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, BatchPassShapes,
                         ::testing::Values(Shape{3, {4}, 1, OutputActivation::Linear, 1},
                                           Shape{3, {4}, 1, OutputActivation::Sigmoid, 16},
                                           Shape{5, {13, 13}, 5, OutputActivation::Linear, 2161},
                                           Shape{8, {7}, 1, OutputActivation::Linear, 513},
                                           Shape{6, {4, 5}, 3, OutputActivation::Sigmoid, 1030},
                                           Shape{2, {}, 2, OutputActivation::Linear, 37}));

TEST(BatchPass, SameBitsForAnyThreadCountAndBothBuilds) {
  const Shape s{5, {9, 6}, 5, OutputActivation::Linear, 5000};  // ten chunks, a partial last block
  const Mlp net = make_net(s, 7);
  Rng rng(8);
  const Eigen::MatrixXd x = random_matrix(s.inputs, s.samples, rng);
  const Eigen::MatrixXd t = random_matrix(s.outputs, s.samples, rng);
  BatchPass one(net, x, t, {}, 1);
  Eigen::VectorXd g1;
  const double e1 = one.mse_gradient(net, g1);
  for (int threads : {2, 3, 0}) {
    BatchPass many(net, x, t, {}, threads);
    Eigen::VectorXd g;
    EXPECT_EQ(many.mse_gradient(net, g), e1) << threads << " threads";
    EXPECT_TRUE((g.array() == g1.array()).all()) << threads << " threads";
  }
  BatchPass::allow_vectorised(false);
  EXPECT_FALSE(BatchPass::vectorised());
  Eigen::VectorXd gp;
  const double ep = one.mse_gradient(net, gp);
  BatchPass::allow_vectorised(true);
  EXPECT_EQ(ep, e1);
  EXPECT_TRUE((gp.array() == g1.array()).all());
}

TEST(BatchPass, RefusesDataOrANetworkOfAnotherShape) {
  const Mlp net(3, {4}, 1);
  EXPECT_THROW(BatchPass(net, Eigen::MatrixXd::Zero(2, 10), Eigen::MatrixXd::Zero(1, 10)), TrainingError);
  EXPECT_THROW(BatchPass(net, Eigen::MatrixXd::Zero(3, 0), Eigen::MatrixXd::Zero(1, 0)), TrainingError);
  BatchPass pass(net, Eigen::MatrixXd::Zero(3, 10), Eigen::MatrixXd::Zero(1, 10));
  EXPECT_THROW(pass.mse(Mlp(3, {5}, 1)), ModelError);
}

}  // namespace
}  // namespace hydrocast::nn
