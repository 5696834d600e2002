// SPDX-License-Identifier: GPL-3.0-or-later
// Leakage and the cap-side flow balance of the test cylinder (paper eq. 3-4,
// 12-17, 20). SI units: Pa, m^3/s, m, m^2, s.
#pragma once

namespace hydrocast::physics {

/// Eq. 3-4: compressibility flow loss of the cap chamber, Q0 = (V0 + S0*x)/Ee * dpn/dt.
/// The paper writes S0*x, singular at x = 0; the dead volume V0 (hoses, port) is added.
double compressibility_flow_loss(double v0, double s0, double x, double ee, double dpn_dt);

/// Eq. 12: pressure-corrected leakage, qp = q0 * (1 + (pa - pb)/EB).
double pressure_corrected_leakage(double q0, double pa, double pb, double eb);

/// Eq. 13: internal leakage, full form, Q1 = Ks * (pn - pr) * Ka * (1 + (pn - pr)/EB),
/// with Ka the leakage factor of eq. 11 (1/muC) and Ks the geometric seal factor [m^3].
double internal_leakage_full(double ks, double pn, double pr, double ka, double eb);

/// Eq. 14: internal leakage, lumped, Q1 = K1 * (pn - pr).
double internal_leakage(double k1, double pn, double pr);

/// Eq. 15: external leakage, lumped, Q2 = K2 * pr.
double external_leakage(double k2, double pr);

/// Eq. 16 solved for the piston speed:
/// dx/dt = (qA - Q1 - Q2 - (V0 + S0*x)/EB * dpn/dt) / S0.
double piston_speed_from_balance(double qa, double q1, double q2, double v0, double s0, double x, double eb,
                                 double dpn_dt);

/// Eq. 16 as a residual: qA - Q1 - Q2 - (V0 + S0*x)/EB * dpn/dt - S0 * dx/dt (zero when it holds).
double flow_balance_residual(double qa, double q1, double q2, double v0, double s0, double x, double eb,
                             double dpn_dt, double dx_dt);

/// Which pressure change eq. 17's denominator uses.
enum class Eq17PressureTerm {
  change_of_pn,   ///< pn1 - pn0, the change over the step (HydroCast's reading, default)
  paper_literal,  ///< pn - pr at t0, as the paper prints it
};

struct Eq17Inputs {
  double dt = 0.0;   ///< t1 - t0 [s]
  double qa = 0.0;   ///< inlet flow [m^3/s]
  double pn0 = 0.0;  ///< cap pressure at t0 [Pa]
  double pn1 = 0.0;  ///< cap pressure at t1 [Pa]
  double pr0 = 0.0;  ///< rod pressure at t0 [Pa]
  double x0 = 0.0;   ///< displacement at t0 [m]
  double s0 = 0.0;   ///< piston area [m^2]
  double v0 = 0.0;   ///< cap dead volume [m^3] (0: the paper's form)
  double k1 = 0.0;   ///< internal leakage coefficient [m^3/(s*Pa)]
  double k2 = 0.0;   ///< external leakage coefficient [m^3/(s*Pa)]
  double eb = 0.0;   ///< effective bulk modulus [Pa]
  Eq17PressureTerm term = Eq17PressureTerm::change_of_pn;
};

/// Eq. 17, one-step displacement:
/// x1 = (EB*[(t1-t0)(qA - K1*dp - K2*pr) + S0*x0] - V0*dpn) / (S0*EB + S0*dpn),
/// with dp = pn0 - pr0 and dpn = pn1 - pn0 (or, literally, pn0 - pr0 in the
/// denominator). With dpn = 0 it reduces to x0 + dt*(qA - Q1 - Q2)/S0.
double one_step_displacement(const Eq17Inputs& in);

/// Eq. 20: theoretical flow from the displacement, QL = dx * S0 / dt.
double theoretical_flow(double dx, double s0, double dt);

/// Piston area of a bore [m^2].
double piston_area(double bore);
/// Annulus area of a bore with a rod [m^2].
double annulus_area(double bore, double rod);

}  // namespace hydrocast::physics
