// SPDX-License-Identifier: GPL-3.0-or-later
// Flow through restrictions: turbulent orifices with a laminar region near
// zero pressure drop (so that the flow is smooth for a stiff solver), and
// orifices in series. SI units.
#pragma once

namespace hydrocast::physics {

/// Turbulent orifice q = Cq*A*sqrt(2*dp/rho)*sign(dp), regularised below the
/// transition pressure dp_tr: q = Cq*A*sqrt(2/rho) * dp / (dp^2 + dp_tr^2)^(1/4),
/// which equals the turbulent law for |dp| >> dp_tr and is linear at dp = 0.
double orifice_flow(double cq, double area, double dp, double rho, double dp_transition);

/// Effective area of two orifices in series with the same Cq: 1/A^2 = 1/A1^2 + 1/A2^2.
double series_area(double a1, double a2);

/// Area that passes flow q at pressure drop dp (turbulent law inverted).
double orifice_area_for_flow(double cq, double q, double dp, double rho);

}  // namespace hydrocast::physics
