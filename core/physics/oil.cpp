// SPDX-License-Identifier: GPL-3.0-or-later
#include "physics/oil.hpp"

#include <cmath>

namespace hydrocast::physics {

double compressibility(double volume, double volume_change, double pressure_change) {
  return -volume_change / (volume * pressure_change);
}

double bulk_modulus_from_compressibility(double beta) { return 1.0 / beta; }

double bulk_modulus_entrained_air(double p_gauge, double el, double air_fraction, double kappa) {
  if (air_fraction <= 0.0) return el;
  const double pabs = p_gauge + kAtmosphere;
  const double ratio = kAtmosphere / pabs;
  const double air_term =
      ((1.0 - air_fraction) / air_fraction * std::pow(ratio, -1.0 / kappa) + 1.0) * kappa * pabs;
  return 1.0 / (1.0 / el + 1.0 / air_term);
}

double air_fraction_at(double p_gauge, double air_fraction, double kappa) {
  if (air_fraction <= 0.0) return 0.0;
  const double pabs = p_gauge + kAtmosphere;
  // air volume per unit volume of mixture at atmosphere: eps; oil: 1 - eps
  const double v_air = air_fraction * std::pow(kAtmosphere / pabs, 1.0 / kappa);
  return v_air / (v_air + (1.0 - air_fraction));
}

double bulk_modulus_mixture(double p_gauge, double el, double air_fraction, double kappa) {
  const double xa = air_fraction_at(p_gauge, air_fraction, kappa);
  const double pabs = p_gauge + kAtmosphere;
  return 1.0 / ((1.0 - xa) / el + xa / (kappa * pabs));
}

double thermal_expansion_coefficient(double volume, double volume_change, double temperature_change) {
  return volume_change / (volume * temperature_change);
}

double thermal_volume_change(double volume, double alpha_v, double temperature_change) {
  return alpha_v * volume * temperature_change;
}

double viscosity_temperature(double mu0, double lambda, double t, double t0) {
  return mu0 * std::exp(-lambda * (t - t0));
}

double viscosity_pressure(double mu1, double alpha, double p) { return mu1 * std::exp(alpha * p); }

double viscosity_air(double mu2, double air_percent) { return mu2 * (1.0 + 0.015 * air_percent); }

double viscosity_combined(double mu3, double air_percent, double alpha, double p, double lambda, double t,
                          double t0) {
  return mu3 * (1.0 + 0.015 * air_percent) * std::exp(alpha * p - lambda * (t - t0));
}

double leakage_factor(double mu_c) { return 1.0 / mu_c; }

}  // namespace hydrocast::physics
