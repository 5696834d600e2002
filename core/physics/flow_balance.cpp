// SPDX-License-Identifier: GPL-3.0-or-later
#include "physics/flow_balance.hpp"

#include <numbers>

namespace hydrocast::physics {

double compressibility_flow_loss(double v0, double s0, double x, double ee, double dpn_dt) {
  return (v0 + s0 * x) / ee * dpn_dt;
}

double pressure_corrected_leakage(double q0, double pa, double pb, double eb) {
  return q0 * (1.0 + (pa - pb) / eb);
}

double internal_leakage_full(double ks, double pn, double pr, double ka, double eb) {
  const double dp = pn - pr;
  return ks * dp * ka * (1.0 + dp / eb);
}

double internal_leakage(double k1, double pn, double pr) { return k1 * (pn - pr); }

double external_leakage(double k2, double pr) { return k2 * pr; }

double piston_speed_from_balance(double qa, double q1, double q2, double v0, double s0, double x, double eb,
                                 double dpn_dt) {
  return (qa - q1 - q2 - (v0 + s0 * x) / eb * dpn_dt) / s0;
}

double flow_balance_residual(double qa, double q1, double q2, double v0, double s0, double x, double eb,
                             double dpn_dt, double dx_dt) {
  return qa - q1 - q2 - (v0 + s0 * x) / eb * dpn_dt - s0 * dx_dt;
}

double one_step_displacement(const Eq17Inputs& in) {
  const double dp = in.pn0 - in.pr0;
  const double dpn = in.pn1 - in.pn0;
  const double den_dp = in.term == Eq17PressureTerm::change_of_pn ? dpn : dp;
  const double num = in.eb * (in.dt * (in.qa - in.k1 * dp - in.k2 * in.pr0) + in.s0 * in.x0) - in.v0 * dpn;
  return num / (in.s0 * in.eb + in.s0 * den_dp);
}

double theoretical_flow(double dx, double s0, double dt) { return dx * s0 / dt; }

double piston_area(double bore) { return std::numbers::pi / 4.0 * bore * bore; }

double annulus_area(double bore, double rod) { return std::numbers::pi / 4.0 * (bore * bore - rod * rod); }

}  // namespace hydrocast::physics
