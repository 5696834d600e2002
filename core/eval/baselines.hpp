// SPDX-License-Identifier: GPL-3.0-or-later
// The baselines every learned HydroCast model must beat (docs/method.md section 4):
//  - kinematic extrapolation: x1 = x0 + v * horizon, v the least-squares slope
//    of the measured displacement over the last N samples (N chosen on
//    training rows by RMSE against the measured x1);
//  - eq. 17 with K1, K2 and EB identified by linear least squares on training
//    rows (see fit_eq17); at prediction the cap pressure at t1 is the linear
//    extrapolation pn0 + (pn0 - pn(t0 - window)) * horizon / window, the only
//    estimate available at t0;
//  - the physics oracle: eq. 16 with the rig file's true relations (K1 from
//    the viscosity at T and the mean chamber pressure as in the twin, the full
//    leakage law of eq. 13, K2, EB(pn), V0), integrated over the horizon from
//    the measured signals at t0 with the measured inlet flow and both
//    pressures held constant. With dpn/dt = 0 the compressibility term
//    vanishes and the integral is exact: x1 = x0 + horizon * (qs - Q1 - Q2) / S0.
#pragma once

#include <memory>
#include <vector>

#include "eval/dataset.hpp"
#include "predict/model.hpp"
#include "rig/rig_model.hpp"

namespace hydrocast::eval {

/// x0 + slope * horizon, slope fitted over samples i-n+1 .. i of the stroke.
double kinematic_predict(const StrokeSeries& s, int i, int n, double period, double horizon);
/// N in candidates with the smallest RMSE against the measured x1 on `rows`.
int fit_kinematic_n(const CampaignData& d, const std::vector<Row>& rows, const std::vector<int>& candidates,
                    double horizon);

struct Eq17Fit {
  double k1 = 0, k2 = 0, eb = 0;
  bool eb_identified = true;  ///< false: EB from the rig file's oil model (see fit_eq17)
};
/// Least squares on rows, linear in (K1, K2, 1/EB):
///   S0 (x1 - x0) - h qs = -h K1 dp - h K2 pr - (S0 x1 + V0) (pn1 - pn0) / EB
/// with measured signals (qs, dp, pr at t0; pn1, x1 measured at t1).
/// When the rows do not identify 1/EB (the fit gives it <= 0, as noise does
/// on strokes without pressure transients), EB is taken from the rig file's
/// oil model at the rows' mean cap pressure and K1, K2 are fitted with it
/// fixed (eb_identified = false).
Eq17Fit fit_eq17(const CampaignData& d, const std::vector<Row>& rows, const RowSettings& rs);
double eq17_predict(const CampaignData& d, const Row& r, const predict::Baselines& b, const RowSettings& rs);

/// The physics oracle (see the header comment).
class Oracle {
 public:
  explicit Oracle(const rig::RigConfig& rig);
  double predict(const Row& r, double horizon) const;

 private:
  rig::RigModel model_;
  double ks_ = 0, s0_ = 0;
};

}  // namespace hydrocast::eval
