// SPDX-License-Identifier: GPL-3.0-or-later
// Seal friction of the cylinder pair: Stribeck curve with viscous part,
// smoothed through zero speed (tanh) so the equations stay differentiable.
#pragma once

namespace hydrocast::physics {

struct StribeckParams {
  double coulomb = 300.0;            ///< Fc [N]
  double static_ratio = 1.2;         ///< Fs / Fc
  double stribeck_velocity = 0.01;   ///< vs [m/s]
  double viscous = 3e3;              ///< b [N*s/m]
  double smoothing_velocity = 2e-5;  ///< v_eps of the tanh through zero [m/s]
};

/// F = (Fc + (Fs - Fc) * exp(-(v/vs)^2)) * tanh(v/v_eps) + b*v, opposing motion when subtracted.
double stribeck_friction(const StribeckParams& p, double v);

}  // namespace hydrocast::physics
