// SPDX-License-Identifier: GPL-3.0-or-later
// The full-batch passes of the backpropagation trainer on data that stays
// the same for the whole run (the training and the validation set of
// train_backprop): the MSE of loss.hpp and its gradient, blocked for the
// cache and vectorised.
//
// The data are repacked once, in blocks of kBlock samples with each
// feature's samples side by side, so that every operation of a layer runs
// over four samples at a time. A block goes through the whole network
// (forward, output error, backward) while it is in the first-level cache;
// the gradient's sums over samples are kept in four lanes per parameter and
// reduced at the end of each chunk of kChunkBlocks blocks; the chunks' sums
// are added in chunk order. The logistic is 1 / (1 + logistic_exp(-z)), the
// function of Mlp::forward_one, four lanes at a time.
//
// The order of every sum depends on the number of samples only, never on the
// threads, and no product is fused with an addition: the AVX2 build of the
// kernel (chosen at run time where the processor has it) and the portable
// build give the same bits. Against the Eigen passes of loss.hpp the sums
// run in another order (differences of the order of the rounding error).
#pragma once

#include <Eigen/Core>
#include <memory>

#include "nn/mlp.hpp"

namespace hydrocast::nn {

class BatchPass {
 public:
  static constexpr int kBlock = 16;  ///< samples per block
  static constexpr int kChunkBlocks =
      32;  ///< blocks per chunk: the unit of the partial sums and of the threads

  /// Packs x (inputs x samples), t (outputs x samples) and the outputs'
  /// weights w (empty: all 1) for networks of `net`'s shape. `threads`
  /// (0: all cores) share the chunks of each pass. Throws TrainingError on
  /// shapes that do not fit the network or on no samples.
  BatchPass(const Mlp& net, const Eigen::Ref<const Eigen::MatrixXd>& x,
            const Eigen::Ref<const Eigen::MatrixXd>& t, const Eigen::VectorXd& w = {}, int threads = 1);
  ~BatchPass();
  BatchPass(const BatchPass&) = delete;
  BatchPass& operator=(const BatchPass&) = delete;

  /// E at net's parameters (inference mode: no dropout). `net` must have the
  /// shape the pass was made for (ModelError otherwise).
  double mse(const Mlp& net);
  /// E and dE/dp (grad resized to parameter_count()), no dropout.
  double mse_gradient(const Mlp& net, Eigen::VectorXd& grad);

  Eigen::Index size() const;
  int threads() const;
  /// True when the vectorised (AVX2) build of the kernel runs on this processor.
  static bool vectorised();
  /// false: every pass runs the portable build, also where AVX2 is there
  /// (to compare the two builds); true (default): the best one.
  static void allow_vectorised(bool allow);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hydrocast::nn
