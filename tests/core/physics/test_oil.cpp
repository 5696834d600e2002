// SPDX-License-Identifier: GPL-3.0-or-later
// Oil properties against published values (docs/rig.md's bulk-modulus table) and
// hand calculations.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/oil.hpp"

using namespace hydrocast::physics;

TEST(BulkModulus, EntrainedAirMatchesPublishedTable) {
  // docs/rig.md: El 750 MPa, 0.7 % air: about 20 MPa at 0 bar, 460 MPa at 10 bar, 720 MPa at 50 bar
  const double el = 750e6, eps = 0.007;
  EXPECT_NEAR(bulk_modulus_entrained_air(0.0, el, eps) / 1e6, 20.0, 1.0);
  EXPECT_NEAR(bulk_modulus_entrained_air(10e5, el, eps) / 1e6, 460.0, 10.0);
  EXPECT_NEAR(bulk_modulus_entrained_air(50e5, el, eps) / 1e6, 720.0, 10.0);
}

TEST(BulkModulus, HandValueAtTenBar) {
  // by hand: pabs = 1.101325e6; (pa/pabs)^(-1/1.4) = 10.86923^0.714286 = 5.49721
  const double pabs = 10e5 + kAtmosphere;
  const double r = std::pow(pabs / kAtmosphere, 1.0 / 1.4);
  const double air = ((1 - 0.007) / 0.007 * r + 1.0) * 1.4 * pabs;
  const double expect = 1.0 / (1.0 / 750e6 + 1.0 / air);
  EXPECT_NEAR(bulk_modulus_entrained_air(10e5, 750e6, 0.007), expect, expect * 1e-12);
  EXPECT_NEAR(r, 5.49721, 1e-4);
}

TEST(BulkModulus, NoAirIsPureOilAndRisesWithPressure) {
  EXPECT_DOUBLE_EQ(bulk_modulus_entrained_air(5e6, 1.5e9, 0.0), 1.5e9);
  double prev = 0.0;
  for (double p = 0.0; p <= 30e6; p += 0.5e6) {
    const double e = bulk_modulus_entrained_air(p, 1.5e9, 0.005);
    EXPECT_GT(e, prev) << "at " << p;
    EXPECT_LT(e, 1.5e9);
    prev = e;
  }
  // more air, softer oil
  EXPECT_LT(bulk_modulus_entrained_air(1e6, 1.5e9, 0.01), bulk_modulus_entrained_air(1e6, 1.5e9, 0.005));
}

TEST(BulkModulus, MixtureLawAgreesAtHighPressureAndIsPure) {
  EXPECT_DOUBLE_EQ(bulk_modulus_mixture(1e6, 1.5e9, 0.0), 1.5e9);
  // at 20 MPa the air is nearly dissolved by compression: both laws near El
  const double a = bulk_modulus_mixture(20e6, 1.5e9, 0.005),
               b = bulk_modulus_entrained_air(20e6, 1.5e9, 0.005);
  EXPECT_NEAR(a / b, 1.0, 0.05);
  // the air fraction at atmosphere is eps
  EXPECT_NEAR(air_fraction_at(0.0, 0.005), 0.005, 1e-12);
  EXPECT_LT(air_fraction_at(10e6, 0.005), 0.0005);
}

TEST(Compressibility, DefinitionAndInverse) {
  // 1 L compressed by 10 mL under 15 MPa: beta = 0.01/15e6 = 6.667e-10 1/Pa, E = 1.5 GPa
  const double beta = compressibility(1e-3, -1e-5, 15e6);
  EXPECT_NEAR(beta, 6.6667e-10, 1e-14);
  EXPECT_NEAR(bulk_modulus_from_compressibility(beta), 1.5e9, 1.0);
}

TEST(ThermalExpansion, RoundTrip) {
  // 10 L heated 10 K with 6.2e-4 1/K expands by 62 mL
  EXPECT_NEAR(thermal_volume_change(10e-3, 6.2e-4, 10.0), 62e-6, 1e-12);
  EXPECT_NEAR(thermal_expansion_coefficient(10e-3, 62e-6, 10.0), 6.2e-4, 1e-15);
}

TEST(Viscosity, TemperaturePressureAirByHand) {
  // VG46 at 40 degC 0.040 Pa s; at 50 degC with lambda 0.025: 0.040 * e^-0.25 = 0.031152
  EXPECT_NEAR(viscosity_temperature(0.040, 0.025, 50.0, 40.0), 0.0311520, 1e-6);
  // Barus at 10 MPa with alpha 2.5e-8: e^0.25 = 1.284025
  EXPECT_NEAR(viscosity_pressure(0.040, 2.5e-8, 10e6), 0.0513610, 1e-6);
  EXPECT_NEAR(viscosity_air(0.040, 0.5), 0.0403, 1e-12);
  // combined equals the product of the three
  const double c = viscosity_combined(0.040, 0.5, 2.5e-8, 10e6, 0.025, 50.0, 40.0);
  EXPECT_NEAR(c, 0.040 * 1.0075 * std::exp(0.25 - 0.25), 1e-12);
  EXPECT_NEAR(leakage_factor(c), 1.0 / c, 1e-12);
}

TEST(Viscosity, Monotonic) {
  double prev = 1e9;
  for (double t = 0; t <= 100; t += 5) {
    const double mu = viscosity_combined(0.04, 0.5, 2.5e-8, 5e6, 0.025, t, 40.0);
    EXPECT_LT(mu, prev);
    prev = mu;
  }
  prev = 0;
  for (double p = 0; p <= 30e6; p += 1e6) {
    const double mu = viscosity_combined(0.04, 0.5, 2.5e-8, p, 0.025, 40.0, 40.0);
    EXPECT_GT(mu, prev);
    prev = mu;
  }
}
