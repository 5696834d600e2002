// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/report_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "eval/baselines.hpp"
#include "eval/pipeline.hpp"
#include "numeric/line_fit.hpp"

namespace hydrocast::report {
namespace {

/// Least-squares slope of y over x (0 for fewer than two points).
double ls_slope(const std::vector<double>& x, const std::vector<double>& y, std::size_t a, std::size_t b) {
  if (b <= a) return 0.0;
  const numeric::LineFit f = numeric::fit_line(std::span<const double>(x.data() + a, b - a),
                                               std::span<const double>(y.data() + a, b - a));
  return f.ok() ? f.slope : 0.0;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

/// Predictions of every model on rows, through the functions evaluate_model uses.
Predictions predict_rows(const eval::CampaignData& data, const predict::Model& m, std::vector<eval::Row> rows,
                         const eval::RowSettings& rs) {
  Predictions p;
  p.rows = std::move(rows);
  if (p.rows.empty()) return p;
  p.by_model["cascade"] = eval::cascade_batch(m.cascade, p.rows, rs);
  if (m.has_ensemble) p.by_model["ensemble"] = eval::ensemble_batch(m.ensemble, p.rows, rs);
  if (m.has_single_bp) p.by_model["single_bp"] = eval::single_batch(m.single_bp, p.rows, rs);
  const eval::Oracle oracle(data.rig);
  for (const eval::Row& r : p.rows) {
    p.by_model["kinematic"].push_back(
        eval::kinematic_predict(data.strokes[static_cast<std::size_t>(r.stroke)], r.i,
                                m.baselines.kinematic_n, data.sample_period, rs.horizon));
    if (!rs.measured_flow) continue;  // eq. 17 and the oracle read the measured flow
    p.by_model["eq17"].push_back(eval::eq17_predict(data, r, m.baselines, rs));
    p.by_model["oracle"].push_back(oracle.predict(r, rs.horizon));
  }
  return p;
}

std::vector<StrokeCharacteristic> stroke_characteristics(const eval::CampaignData& data) {
  const double s0 = data.rig.piston_area();
  std::vector<StrokeCharacteristic> pts;
  for (const auto& st : data.strokes) {
    const std::size_t n = st.size();
    if (n < 20) continue;
    // the middle 60 % of the stroke: past the start transient, before the end
    const std::size_t a = n / 5, b = n - n / 5;
    const double v = ls_slope(st.t, st.x, a, b);
    std::vector<double> pn(st.pn.begin() + static_cast<std::ptrdiff_t>(a),
                           st.pn.begin() + static_cast<std::ptrdiff_t>(b));
    std::vector<double> dp, qs;
    for (std::size_t i = a; i < b; ++i) dp.push_back(st.pn[i] - st.pr[i]), qs.push_back(st.qs[i]);
    const double q = median_of(qs);
    if (!std::isfinite(v) || !std::isfinite(q)) continue;
    pts.push_back({median_of(pn), median_of(dp), v, q - s0 * v, st.condition.flow_m3s, st.condition.temp_c});
  }
  return pts;
}

}  // namespace hydrocast::report
