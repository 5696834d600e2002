// SPDX-License-Identifier: GPL-3.0-or-later
#include "predict/model.hpp"

#include <algorithm>
#include <cmath>

namespace hydrocast::predict {

std::size_t dx_samples_back(double period, double window, double slope_span) {
  const auto w = static_cast<std::size_t>(std::max(1L, std::lround(window / period)));
  if (!(slope_span > 0.0)) return w;
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(slope_span / period)));
}

double dx_feature(const double* x, std::size_t i, double period, double window, double slope_span) {
  return dx_feature_of([x](std::size_t j) { return x[j]; }, i, period, window, slope_span);
}

int RegimeRule::regime(const Features& f) const {
  double v = f.pn;
  if (variable == "T") {
    v = f.temp;
  } else if (variable == "qs") {
    v = f.qs;
  }
  if (v < thresholds[0]) return 0;
  if (v < thresholds[1]) return 1;
  return 2;
}

}  // namespace hydrocast::predict
