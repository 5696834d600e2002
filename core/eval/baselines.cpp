// SPDX-License-Identifier: GPL-3.0-or-later
#include "eval/baselines.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "numeric/least_squares.hpp"
#include "numeric/line_fit.hpp"
#include "physics/flow_balance.hpp"
#include "rig/rig_model.hpp"

namespace hydrocast::eval {

double kinematic_predict(const StrokeSeries& s, int i, int n, double period, double horizon) {
  if (n < 2 || i - n + 1 < 0) throw EvalError("kinematic fit: not enough samples before t0");
  const std::size_t first = static_cast<std::size_t>(i - n + 1);
  const numeric::LineFit f =
      numeric::fit_line(std::span<const double>(s.x.data() + first, static_cast<std::size_t>(n)));
  return s.x[static_cast<std::size_t>(i)] + f.slope / period * horizon;
}

int fit_kinematic_n(const CampaignData& d, const std::vector<Row>& rows, const std::vector<int>& candidates,
                    double horizon) {
  if (rows.empty()) throw EvalError("kinematic fit: no training rows");
  int best = candidates.front();
  double best_e = INFINITY;
  for (int n : candidates) {
    double e = 0;
    for (const Row& r : rows) {
      const double p =
          kinematic_predict(d.strokes[static_cast<std::size_t>(r.stroke)], r.i, n, d.sample_period, horizon);
      e += (p - r.x1) * (p - r.x1);
    }
    if (e < best_e) best_e = e, best = n;
  }
  return best;
}

Eq17Fit fit_eq17(const CampaignData& d, const std::vector<Row>& rows, const RowSettings& rs) {
  if (rows.size() < 3) throw EvalError("eq. 17 fit: fewer than 3 training rows");
  const double s0 = d.rig.piston_area(), v0 = d.rig.cylinder.dead_volume_cap, h = rs.horizon;
  const auto n = static_cast<Eigen::Index>(rows.size());
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd y(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Row& r = rows[static_cast<std::size_t>(k)];
    y(k) = s0 * (r.x1 - r.f.x) - h * r.f.qs;
    a(k, 0) = -h * (r.f.pn - r.f.pr);
    a(k, 1) = -h * r.f.pr;
    a(k, 2) = -(s0 * r.x1 + v0) * (r.pn1 - r.f.pn);
  }
  const Eigen::VectorXd th = numeric::least_squares(a, y).w;
  Eq17Fit f;
  if (std::isfinite(th(2)) && th(2) > 0 && std::isfinite(th(0)) && std::isfinite(th(1))) {
    f.k1 = th(0);
    f.k2 = th(1);
    f.eb = 1.0 / th(2);
    return f;
  }
  // The rows do not excite the compressibility term enough to identify it
  // (noise gives 1/EB <= 0): EB from the rig file's oil model at the rows'
  // mean cap pressure, and K1, K2 fitted with it held fixed.
  double pn_mean = 0;
  for (const Row& r : rows) pn_mean += r.f.pn / static_cast<double>(rows.size());
  f.eb = rig::RigModel(d.rig).bulk_modulus(pn_mean);
  f.eb_identified = false;
  if (!(f.eb > 0) || !std::isfinite(f.eb))
    throw EvalError("eq. 17 fit: the rig file's bulk modulus is not positive");
  const Eigen::VectorXd y2 = y - a.col(2) / f.eb;
  const Eigen::VectorXd th2 = numeric::least_squares(a.leftCols(2), y2).w;
  if (!std::isfinite(th2(0)) || !std::isfinite(th2(1)))
    throw EvalError("eq. 17 fit: K1 and K2 are not finite");
  f.k1 = th2(0);
  f.k2 = th2(1);
  return f;
}

double eq17_predict(const CampaignData& d, const Row& r, const predict::Baselines& b, const RowSettings& rs) {
  const StrokeSeries& s = d.strokes[static_cast<std::size_t>(r.stroke)];
  const int w = samples_of(rs.window, d.sample_period, "window");
  const double pn_back = s.pn[static_cast<std::size_t>(r.i - w)];
  physics::Eq17Inputs in;
  in.dt = rs.horizon;
  in.qa = r.f.qs;
  in.pn0 = r.f.pn;
  in.pn1 = r.f.pn + (r.f.pn - pn_back) * rs.horizon / rs.window;
  in.pr0 = r.f.pr;
  in.x0 = r.f.x;
  in.s0 = d.rig.piston_area();
  in.v0 = d.rig.cylinder.dead_volume_cap;
  in.k1 = b.eq17_k1;
  in.k2 = b.eq17_k2;
  in.eb = b.eq17_eb;
  return physics::one_step_displacement(in);
}

Oracle::Oracle(const rig::RigConfig& rig) : model_(rig) {
  ks_ = rig.cylinder.k1_ref * model_.viscosity(rig.cylinder.k1_ref_temp, 0.0);
  s0_ = rig.piston_area();
}

double Oracle::predict(const Row& r, double horizon) const {
  // RigModel's relations (rig_model.cpp, flows()) at the measured signals.
  const rig::RigModel& m = model_;
  const auto& c = m.config().cylinder;
  const double pn = r.f.pn, pr = r.f.pr;
  const double mu = m.viscosity(r.f.temp, 0.5 * (pn + pr));
  const double eb = m.bulk_modulus(pn);
  const double q1 = physics::internal_leakage_full(ks_, pn, pr, 1.0 / mu, eb);
  const double q2 = physics::external_leakage(c.k2, pr);
  const double v = physics::piston_speed_from_balance(r.f.qs, q1, q2, c.dead_volume_cap, s0_, r.f.x, eb, 0.0);
  return r.f.x + v * horizon;
}

}  // namespace hydrocast::eval
