// SPDX-License-Identifier: GPL-3.0-or-later
// omega(t): hand values at t = 0, t_max / 2, t_max and monotonic decrease.
#include <gtest/gtest.h>

#include "nn/weight_schedule.hpp"

namespace hydrocast::nn {
namespace {

TEST(WeightSchedule, SigmoidHandValues) {
  // omega = 0.4 + 0.5 / (1 + exp(10 t / 2000 - 5)), t_max = 2000.
  // t = 0:    0.4 + 0.5 / (1 + e^-5) = 0.4 + 0.5 / 1.006737947 = 0.896653575
  // t = 1000: 0.4 + 0.5 / (1 + e^0)  = 0.65
  // t = 2000: 0.4 + 0.5 / (1 + e^5)  = 0.4 + 0.5 / 149.4131591 = 0.403346425
  EXPECT_NEAR(omega_sigmoid(0, 2000, 0.9, 0.4), 0.896653575, 1e-9);
  EXPECT_NEAR(omega_sigmoid(1000, 2000, 0.9, 0.4), 0.65, 1e-15);
  EXPECT_NEAR(omega_sigmoid(2000, 2000, 0.9, 0.4), 0.403346425, 1e-9);
  EXPECT_EQ(kOmegaMax, 0.9);
  EXPECT_EQ(kOmegaMin, 0.4);
  // Other t_max: the shape scales with it.
  EXPECT_NEAR(omega_sigmoid(50, 100, 1.0, 0.0), 0.5, 1e-15);
}

TEST(WeightSchedule, OtherFormsHandValues) {
  EXPECT_NEAR(omega_linear(0, 2000, 0.9, 0.4), 0.9, 1e-15);
  EXPECT_NEAR(omega_linear(1000, 2000, 0.9, 0.4), 0.65, 1e-15);
  EXPECT_NEAR(omega_linear(2000, 2000, 0.9, 0.4), 0.4, 1e-15);
  EXPECT_NEAR(omega_exponential(0, 2000, 0.9, 0.4), 0.9, 1e-15);
  EXPECT_NEAR(omega_exponential(1000, 2000, 0.9, 0.4), 0.6, 1e-15);  // sqrt(0.9 * 0.4)
  EXPECT_NEAR(omega_exponential(2000, 2000, 0.9, 0.4), 0.4, 1e-15);
  EXPECT_EQ(omega(WeightSchedule::Constant, 700, 2000, 0.9, 0.4), 1.0);
  EXPECT_EQ(omega(WeightSchedule::Sigmoid, 700, 2000, 0.9, 0.4), omega_sigmoid(700, 2000, 0.9, 0.4));
  EXPECT_EQ(omega(WeightSchedule::Linear, 700, 2000, 0.9, 0.4), omega_linear(700, 2000, 0.9, 0.4));
  EXPECT_EQ(omega(WeightSchedule::Exponential, 700, 2000, 0.9, 0.4), omega_exponential(700, 2000, 0.9, 0.4));
}

TEST(WeightSchedule, DecreasesMonotonicallyWithinBounds) {
  for (WeightSchedule s : {WeightSchedule::Linear, WeightSchedule::Sigmoid, WeightSchedule::Exponential}) {
    double prev = omega(s, 0, 2000, 0.9, 0.4);
    for (int t = 1; t <= 2000; ++t) {
      const double w = omega(s, t, 2000, 0.9, 0.4);
      EXPECT_LT(w, prev) << to_string(s) << " t=" << t;
      EXPECT_LE(w, 0.9);
      EXPECT_GE(w, 0.4);
      prev = w;
    }
  }
}

}  // namespace
}  // namespace hydrocast::nn
