// SPDX-License-Identifier: GPL-3.0-or-later
// Leakage, the flow balance and the one-step displacement of eq. 17.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "physics/flow_balance.hpp"
#include "physics/friction.hpp"
#include "physics/orifice.hpp"

using namespace hydrocast::physics;

TEST(Areas, BoreAndRod) {
  EXPECT_NEAR(piston_area(0.05), 1.9634954e-3, 1e-9);
  EXPECT_NEAR(annulus_area(0.05, 0.028), std::numbers::pi / 4 * (0.0025 - 0.000784), 1e-12);
}

TEST(Leakage, LumpedAndFull) {
  EXPECT_DOUBLE_EQ(internal_leakage(2e-13, 10e6, 0.2e6), 2e-13 * 9.8e6);
  EXPECT_DOUBLE_EQ(external_leakage(1e-14, 0.2e6), 2e-9);
  // full form with Ka = 1/mu and Ks = K1 * mu gives the lumped form times (1 + dp/EB)
  const double mu = 0.04, k1 = 2e-13, eb = 1.2e9;
  const double q = internal_leakage_full(k1 * mu, 10e6, 0.2e6, 1.0 / mu, eb);
  EXPECT_NEAR(q, k1 * 9.8e6 * (1.0 + 9.8e6 / eb), 1e-20);
  EXPECT_NEAR(pressure_corrected_leakage(1e-6, 10e6, 0.0, 1e9), 1.01e-6, 1e-18);
  // leakage grows with the pressure difference
  EXPECT_GT(internal_leakage_full(k1 * mu, 12e6, 0.2e6, 1.0 / mu, eb), q);
}

TEST(FlowBalance, SpeedAndResidual) {
  const double s0 = piston_area(0.05);
  const double qa = 1e-4, q1 = 2e-6, q2 = 1e-9, v0 = 1e-4, x = 0.1, eb = 1.2e9, dpdt = 2e6;
  const double v = piston_speed_from_balance(qa, q1, q2, v0, s0, x, eb, dpdt);
  // by hand: compression (1e-4 + 1.9635e-4)/1.2e9 * 2e6 = 4.9391e-7
  const double comp = (v0 + s0 * x) / eb * dpdt;
  EXPECT_NEAR(comp, 4.93916e-7, 1e-11);
  EXPECT_NEAR(v, (qa - q1 - q2 - comp) / s0, 1e-15);
  EXPECT_NEAR(flow_balance_residual(qa, q1, q2, v0, s0, x, eb, dpdt, v), 0.0, 1e-18);
  EXPECT_NEAR(compressibility_flow_loss(v0, s0, x, eb, dpdt), comp, 1e-18);
}

TEST(Eq17, ReducesToKinematicsWithoutPressureChange) {
  Eq17Inputs in;
  in.dt = 0.1;
  in.qa = 1e-4;
  in.pn0 = in.pn1 = 5e6;
  in.pr0 = 0.2e6;
  in.x0 = 0.05;
  in.s0 = piston_area(0.05);
  in.v0 = 1e-4;
  in.k1 = 2e-13;
  in.k2 = 1e-14;
  in.eb = 1.2e9;
  const double q1 = in.k1 * (in.pn0 - in.pr0), q2 = in.k2 * in.pr0;
  EXPECT_NEAR(one_step_displacement(in), in.x0 + in.dt * (in.qa - q1 - q2) / in.s0, 1e-15);
}

TEST(Eq17, AgreesWithTheBalanceIntegratedOverTheStep) {
  // eq. 16 with the compression term evaluated at x1 gives eq. 17 exactly:
  // S0 (x1 - x0) = dt (qA - Q1 - Q2) - (V0 + S0 x1)/EB * dpn
  Eq17Inputs in;
  in.dt = 0.1;
  in.qa = 8e-5;
  in.pn0 = 4e6;
  in.pn1 = 6e6;
  in.pr0 = 0.2e6;
  in.x0 = 0.12;
  in.s0 = piston_area(0.05);
  in.v0 = 1e-4;
  in.k1 = 2e-13;
  in.k2 = 1e-14;
  in.eb = 1.0e9;
  const double x1 = one_step_displacement(in);
  const double lhs = in.s0 * (x1 - in.x0);
  const double rhs = in.dt * (in.qa - in.k1 * (in.pn0 - in.pr0) - in.k2 * in.pr0) -
                     (in.v0 + in.s0 * x1) / in.eb * (in.pn1 - in.pn0);
  EXPECT_NEAR(lhs, rhs, 1e-18);
  // rising pressure stores oil: the piston moves less than without it
  Eq17Inputs flat = in;
  flat.pn1 = flat.pn0;
  EXPECT_LT(x1, one_step_displacement(flat));
  // the paper's literal form uses pn - pr in the denominator
  Eq17Inputs lit = in;
  lit.v0 = 0.0;
  lit.term = Eq17PressureTerm::paper_literal;
  const double num = lit.eb * (lit.dt * (lit.qa - lit.k1 * 3.8e6 - lit.k2 * 0.2e6) + lit.s0 * lit.x0);
  EXPECT_NEAR(one_step_displacement(lit), num / (lit.s0 * lit.eb + lit.s0 * 3.8e6), 1e-15);
}

TEST(TheoreticalFlow, Eq20) { EXPECT_NEAR(theoretical_flow(0.005, 1.9635e-3, 0.1), 9.8175e-5, 1e-12); }

TEST(Orifice, TurbulentFarFromZeroAndLinearAtZero) {
  const double cq = 0.67, a = 5e-6, rho = 870;
  const double dp = 2e6;
  EXPECT_NEAR(orifice_flow(cq, a, dp, rho, 1e3) / (cq * a * std::sqrt(2 * dp / rho)), 1.0, 1e-6);
  EXPECT_NEAR(orifice_flow(cq, a, -dp, rho, 1e3), -orifice_flow(cq, a, dp, rho, 1e3), 1e-18);
  EXPECT_DOUBLE_EQ(orifice_flow(cq, a, 0.0, rho, 1e3), 0.0);
  const double q = orifice_flow(cq, a, dp, rho, 0.0);
  EXPECT_NEAR(orifice_area_for_flow(cq, q, dp, rho), a, 1e-15);
  EXPECT_NEAR(series_area(3e-6, 4e-6), 2.4e-6, 1e-15);
}

TEST(Friction, StribeckShape) {
  StribeckParams p;
  // far above vs: Coulomb + viscous
  EXPECT_NEAR(stribeck_friction(p, 0.1), 300.0 + 3e3 * 0.1, 1e-6);
  // just above zero: close to the static force
  EXPECT_NEAR(stribeck_friction(p, 1e-3), 360.0 * std::exp(0.0) - 60.0 * (1 - std::exp(-0.01)) + 3.0, 1.0);
  EXPECT_DOUBLE_EQ(stribeck_friction(p, -0.05), -stribeck_friction(p, 0.05));
}
