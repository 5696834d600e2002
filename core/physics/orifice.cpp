// SPDX-License-Identifier: GPL-3.0-or-later
#include "physics/orifice.hpp"

#include <cmath>

namespace hydrocast::physics {

double orifice_flow(double cq, double area, double dp, double rho, double dp_transition) {
  return cq * area * std::sqrt(2.0 / rho) * dp /
         std::sqrt(std::sqrt(dp * dp + dp_transition * dp_transition));
}

double series_area(double a1, double a2) {
  if (a1 <= 0.0 || a2 <= 0.0) return 0.0;
  return a1 * a2 / std::sqrt(a1 * a1 + a2 * a2);
}

double orifice_area_for_flow(double cq, double q, double dp, double rho) {
  return q / (cq * std::sqrt(2.0 * dp / rho));
}

}  // namespace hydrocast::physics
