// SPDX-License-Identifier: GPL-3.0-or-later
#include "nn/weight_schedule.hpp"

#include <algorithm>
#include <cmath>

#include "common/enum_names.hpp"

namespace hydrocast::nn {

namespace {
constexpr EnumNames<WeightSchedule, 4> kWeightScheduleNames{{{{WeightSchedule::Constant, "constant"},
                                                              {WeightSchedule::Linear, "linear"},
                                                              {WeightSchedule::Sigmoid, "sigmoid"},
                                                              {WeightSchedule::Exponential, "exponential"}}}};
}  // namespace

std::string_view to_string(WeightSchedule s) { return kWeightScheduleNames.name(s); }

double omega_sigmoid(double t, double t_max, double w_max, double w_min) {
  return w_min + (w_max - w_min) / (1.0 + std::exp(10.0 * t / t_max - 5.0));
}

double omega_linear(double t, double t_max, double w_max, double w_min) {
  const double u = std::clamp(t / t_max, 0.0, 1.0);
  return w_max - (w_max - w_min) * u;
}

double omega_exponential(double t, double t_max, double w_max, double w_min) {
  const double u = std::clamp(t / t_max, 0.0, 1.0);
  return w_max * std::pow(w_min / w_max, u);
}

double omega(WeightSchedule s, double t, double t_max, double w_max, double w_min) {
  switch (s) {
    case WeightSchedule::Constant:
      return 1.0;
    case WeightSchedule::Linear:
      return omega_linear(t, t_max, w_max, w_min);
    case WeightSchedule::Sigmoid:
      return omega_sigmoid(t, t_max, w_max, w_min);
    case WeightSchedule::Exponential:
      return omega_exponential(t, t_max, w_max, w_min);
  }
  return 1.0;
}

}  // namespace hydrocast::nn
