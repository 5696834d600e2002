// SPDX-License-Identifier: GPL-3.0-or-later
#include "physics/friction.hpp"

#include <cmath>

namespace hydrocast::physics {

double stribeck_friction(const StribeckParams& p, double v) {
  const double fc = p.coulomb;
  const double fs = p.coulomb * p.static_ratio;
  const double r = v / p.stribeck_velocity;
  return (fc + (fs - fc) * std::exp(-r * r)) * std::tanh(v / p.smoothing_velocity) + p.viscous * v;
}

}  // namespace hydrocast::physics
