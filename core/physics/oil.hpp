// SPDX-License-Identifier: GPL-3.0-or-later
// Oil properties: compressibility, bulk modulus with entrained air, thermal
// expansion and viscosity (paper eq. 1-2, 5-11). SI units: Pa (gauge unless
// said), m^3, degC, Pa*s.
#pragma once

namespace hydrocast::physics {

inline constexpr double kAtmosphere = 101325.0;  ///< absolute pressure of the atmosphere [Pa]

/// Eq. 1: compressibility beta = -dV / (V * dp) [1/Pa].
double compressibility(double volume, double volume_change, double pressure_change);

/// Eq. 2: bulk modulus E = 1 / beta [Pa].
double bulk_modulus_from_compressibility(double beta);

/// Effective bulk modulus of oil with entrained air (AAU / Nykanen form, docs/rig.md):
/// EB(p) = 1 / (1/El + 1/( ((1-eps)/eps * (pa/(p+pa))^(-1/kappa) + 1) * kappa * (p+pa) ))
/// with p gauge pressure, eps the air volume fraction at atmosphere (0..1),
/// El the pure-oil bulk modulus, kappa the polytropic exponent (1.4 adiabatic).
/// With eps = 0 it returns El.
double bulk_modulus_entrained_air(double p_gauge, double el, double air_fraction, double kappa = 1.4);

/// Alternative mixture law (docs/method.md): 1/EB = (1 - xa)/El + xa/(kappa * P), with
/// xa the air volume fraction at absolute pressure P = p + pa compressed
/// polytropically from its atmospheric share eps.
double bulk_modulus_mixture(double p_gauge, double el, double air_fraction, double kappa = 1.4);

/// Volume fraction of entrained air at gauge pressure p, compressed
/// polytropically from eps at atmosphere (the air share of the mixture).
double air_fraction_at(double p_gauge, double air_fraction, double kappa = 1.4);

/// Eq. 5-6: volumetric thermal expansion coefficient alpha_V = dV / (V * dT) [1/K].
double thermal_expansion_coefficient(double volume, double volume_change, double temperature_change);

/// Eq. 5-6 solved for the volume change: dV = alpha_V * V * dT [m^3].
double thermal_volume_change(double volume, double alpha_v, double temperature_change);

/// Eq. 7: viscosity against temperature, mu = mu0 * exp(-lambda * (T - T0)).
double viscosity_temperature(double mu0, double lambda, double t, double t0);

/// Eq. 8: viscosity against pressure (Barus), mu = mu1 * exp(alpha * p).
double viscosity_pressure(double mu1, double alpha, double p);

/// Eq. 9: viscosity against entrained air in percent, mu = mu2 * (1 + 0.015 * B).
double viscosity_air(double mu2, double air_percent);

/// Eq. 10: combined law, muC = mu3 * (1 + 0.015 * B) * exp(alpha * p - lambda * (T - T0)).
double viscosity_combined(double mu3, double air_percent, double alpha, double p, double lambda, double t,
                          double t0);

/// Eq. 11: leakage factor Ka = 1 / muC [1/(Pa*s)].
double leakage_factor(double mu_c);

}  // namespace hydrocast::physics
