// SPDX-License-Identifier: GPL-3.0-or-later
// The nonlinear adaptive decreasing weight omega(t) of the paper's section 4
// (eq. 26), applied by train_backprop as a factor on the learning rate:
// the step at iteration t is learning_rate * omega(t).
//
// The printed equation lost its operators; HydroCast reads it as a sigmoid
// decay from omega_max to omega_min over t_max iterations:
//   omega_sigmoid(t) = omega_min + (omega_max - omega_min) / (1 + exp(10 t / t_max - 5)),
// which is 0.5 (omega_max + omega_min) at t = t_max / 2 and within 0.7 % of
// (omega_max - omega_min) of either end at t = 0 and t = t_max.
// The default bounds are omega_max = 0.9 and omega_min = 0.4, the values used
// for linearly and nonlinearly decreasing inertia weights in the adaptive
// inertia-weight (particle swarm) literature the paper's wording follows.
#pragma once

#include <string_view>

namespace hydrocast::nn {

inline constexpr double kOmegaMax = 0.9;
inline constexpr double kOmegaMin = 0.4;

enum class WeightSchedule {
  Constant,     ///< omega = 1: plain gradient descent at the learning rate
  Linear,       ///< omega_max - (omega_max - omega_min) t / t_max
  Sigmoid,      ///< omega_sigmoid (the paper preset)
  Exponential,  ///< omega_max (omega_min / omega_max)^(t / t_max)
};

std::string_view to_string(WeightSchedule s);

double omega_sigmoid(double t, double t_max, double w_max, double w_min);
double omega_linear(double t, double t_max, double w_max, double w_min);
double omega_exponential(double t, double t_max, double w_max, double w_min);
/// Dispatches on `s`; t is clamped to [0, t_max] for the linear and
/// exponential forms (the sigmoid is defined for every t).
double omega(WeightSchedule s, double t, double t_max, double w_max, double w_min);

}  // namespace hydrocast::nn
