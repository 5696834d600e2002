// SPDX-License-Identifier: GPL-3.0-or-later
#include "eval/dataset.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/enum_names.hpp"
#include "data/campaign_store.hpp"
#include "numeric/line_fit.hpp"
#include "physics/flow_balance.hpp"

namespace hydrocast::eval {

namespace {

StrokeSeries series_of(const Stroke& s) {
  StrokeSeries out;
  out.id = s.id;
  out.condition = s.condition;
  out.scenario = s.scenario;
  const std::size_t n = s.samples.size();
  out.phase.reserve(n);
  for (auto* v : {&out.t, &out.pn, &out.pr, &out.qs, &out.temp, &out.x, &out.x_true}) v->reserve(n);
  for (const Sample& p : s.samples) {
    out.t.push_back(p.t);
    out.pn.push_back(p.measured.pn);
    out.pr.push_back(p.measured.pr);
    out.qs.push_back(p.measured.qs);
    out.temp.push_back(p.measured.temp);
    out.x.push_back(p.measured.x);
    out.x_true.push_back(p.truth.x);
    out.phase.push_back(p.phase);
  }
  return out;
}

void finish(CampaignData& d) {
  if (d.strokes.empty()) throw EvalError("the campaign has no complete strokes");
  double period = 0.0;
  for (const auto& s : d.strokes) {
    if (s.size() < 2) continue;
    const double p = (s.t.back() - s.t.front()) / static_cast<double>(s.size() - 1);
    if (!(p > 0.0) || !std::isfinite(p))
      throw EvalError("stroke " + std::to_string(s.id) + ": sample times are not increasing");
    if (period == 0.0) period = p;
    if (std::abs(p - period) > 1e-3 * period) {
      std::ostringstream o;
      o << "stroke " << s.id << ": sample period " << p << " s differs from " << period
        << " s of the first stroke (a campaign must have one sample rate)";
      throw EvalError(o.str());
    }
  }
  if (period == 0.0) throw EvalError("the campaign's strokes have fewer than 2 samples");
  d.sample_period = period;
  d.has_truth = std::all_of(d.strokes.begin(), d.strokes.end(), [](const StrokeSeries& s) {
    return std::all_of(s.x_true.begin(), s.x_true.end(), [](double v) { return std::isfinite(v); });
  });
}

double at(const std::vector<double>& v, int i) { return v[static_cast<std::size_t>(i)]; }

}  // namespace

CampaignData load_campaign(const std::string& path) {
  CampaignStore store = CampaignStore::open(path);
  if (store.meta("kind").value_or("") == "acceptance")
    throw EvalError(
        "campaign '" + path +
        "' holds an acceptance-test run, not strokes of an experiment protocol (hydrocast-cli acceptance "
        "judges it)");
  CampaignData d;
  const std::string rj = store.rig_json();
  d.rig = rj.empty() ? rig::default_rig() : rig::parse_rig_json(rj);
  d.protocol_json = store.protocol_json();
  store.for_each_stroke(
      [&](const Stroke& s) {
        if (s.status == StrokeStatus::complete) d.strokes.push_back(series_of(s));
      },
      true);
  if (d.strokes.empty()) throw EvalError("campaign '" + path + "' has no complete strokes");
  finish(d);
  return d;
}

CampaignData make_campaign(const std::vector<Stroke>& strokes, const rig::RigConfig& rig) {
  CampaignData d;
  d.rig = rig;
  for (const auto& s : strokes)
    if (s.status == StrokeStatus::complete) d.strokes.push_back(series_of(s));
  finish(d);
  return d;
}

namespace {
constexpr EnumNames<FlowTarget, 3> kFlowTargetNames{{{{FlowTarget::LagShifted, "lag"},
                                                      {FlowTarget::Measured, "measured"},
                                                      {FlowTarget::Theoretical, "theoretical"}}}};
}  // namespace

FlowTarget flow_target_from_string(const std::string& s) {
  return kFlowTargetNames.parse<EvalError>(s, "flow target");
}

const char* to_string(FlowTarget t) { return kFlowTargetNames.name(t).data(); }

int samples_of(double seconds, double period, const char* what) {
  const double n = seconds / period;
  const double r = std::round(n);
  if (!(seconds > 0.0) || r < 1.0 || std::abs(n - r) > 1e-6 * std::max(1.0, r)) {
    std::ostringstream o;
    o << what << " " << seconds << " s is not a whole positive number of sample periods (" << period << " s)";
    throw EvalError(o.str());
  }
  return static_cast<int>(r);
}

std::vector<Row> build_rows(const CampaignData& data, const std::vector<int>& strokes,
                            const RowSettings& rs) {
  const double T = data.sample_period;
  const int h = samples_of(rs.horizon, T, "horizon");
  const int w = samples_of(rs.window, T, "window");
  const int st = samples_of(rs.stride, T, "stride");
  const int back =
      std::max({w, rs.history - 1, static_cast<int>(predict::dx_samples_back(T, rs.window, rs.slope_span))});
  const int ahead = h + std::max(rs.max_lag, rs.lag);
  const double s0 = data.rig.piston_area();
  if (!rs.measured_flow && rs.flow_target != FlowTarget::Theoretical)
    throw EvalError("without flow readings the stage-1 target must be the theoretical flow (eq. 20), not '" +
                    std::string(to_string(rs.flow_target)) + "'");
  std::vector<Row> rows;
  for (int si : strokes) {
    const StrokeSeries& s = data.strokes.at(static_cast<std::size_t>(si));
    const int n = static_cast<int>(s.size());
    for (int i = back; i + ahead < n; i += st) {
      bool ok = true;
      for (int k = i - back; k <= i + ahead && ok; ++k) {
        const double v[5] = {at(s.pn, k), at(s.pr, k), at(s.qs, k), at(s.temp, k), at(s.x, k)};
        for (int c = 0; c < 5; ++c) {
          if (std::isfinite(v[c]) || (c == 2 && !rs.measured_flow)) continue;
          if (rs.skip_nonfinite) {
            ok = false;
            break;
          }
          static const char* names[5] = {"pn", "pr", "qs", "temp", "x"};
          std::ostringstream o;
          o << "stroke " << s.id << ", sample " << k << " (t = " << at(s.t, k) << " s): measured channel "
            << names[c] << " is not a finite number (missing sample?); clean the campaign or train with "
            << "--skip-nonfinite";
          throw EvalError(o.str());
        }
      }
      if (!ok) continue;
      Row r;
      r.stroke = si;
      r.i = i;
      r.f.pn = at(s.pn, i);
      r.f.pr = at(s.pr, i);
      r.f.qs = at(s.qs, i);
      r.f.temp = at(s.temp, i);
      r.f.x = at(s.x, i);
      r.f.dx = predict::dx_feature(s.x.data(), static_cast<std::size_t>(i), T, rs.window, rs.slope_span);
      switch (rs.flow_target) {
        case FlowTarget::LagShifted:
          r.qs0 = at(s.qs, i + rs.lag);
          r.qs1 = at(s.qs, i + h + rs.lag);
          break;
        case FlowTarget::Measured:
          r.qs0 = at(s.qs, i);
          r.qs1 = at(s.qs, i + h);
          break;
        case FlowTarget::Theoretical:
          r.qs0 = physics::theoretical_flow(r.f.dx, s0, rs.window);
          r.qs1 = physics::theoretical_flow(at(s.x, i + h) - at(s.x, i + h - w), s0, rs.window);
          break;
      }
      r.pn1 = at(s.pn, i + h);
      r.pr1 = at(s.pr, i + h);
      r.temp1 = at(s.temp, i + h);
      r.x1 = at(s.x, i + h);
      r.x1_true = at(s.x_true, i + h);
      r.phase = static_cast<std::size_t>(i) < s.phase.size() ? s.phase[static_cast<std::size_t>(i)]
                                                             : Phase::unknown;
      rows.push_back(r);
    }
  }
  return rows;
}

namespace {
// Removes the least-squares line over the index from v.
void detrend(std::vector<double>& v) {
  const numeric::LineFit f = numeric::fit_line(v);
  if (!f.ok()) return;
  for (std::size_t k = 0; k < v.size(); ++k) v[k] -= f.at(static_cast<double>(k));
}
}  // namespace

LagIdentification identify_flow_lag_detail(const CampaignData& data, const std::vector<int>& strokes,
                                           int max_lag, double min_correlation) {
  const double s0 = data.rig.piston_area();
  const double T = data.sample_period;
  LagIdentification out;
  out.best_correlation = -2.0;
  for (int lag = 0; lag <= max_lag; ++lag) {
    double sxy = 0, sxx = 0, syy = 0;
    std::size_t used = 0;
    for (int si : strokes) {
      const StrokeSeries& s = data.strokes.at(static_cast<std::size_t>(si));
      const int n = static_cast<int>(s.size());
      std::vector<double> a, b;
      for (int k = 1; k + 1 + max_lag < n; ++k) {
        const double ql = s0 * (at(s.x, k + 1) - at(s.x, k - 1)) / (2 * T);
        const double q = at(s.qs, k + lag);
        if (!std::isfinite(ql) || !std::isfinite(q)) continue;
        a.push_back(q);
        b.push_back(ql);
      }
      if (a.size() < 3) continue;
      detrend(a);
      detrend(b);
      for (std::size_t k = 0; k < a.size(); ++k) {
        sxy += a[k] * b[k];
        sxx += a[k] * a[k];
        syy += b[k] * b[k];
      }
      used += a.size();
    }
    const double c = (sxx > 0 && syy > 0) ? sxy / std::sqrt(sxx * syy) : 0.0;
    out.correlation.push_back(c);
    if (lag == 0) out.samples = used;
    if (c > out.best_correlation) out.best_correlation = c, out.best_shift = lag;
  }
  out.identifiable = out.best_correlation >= min_correlation;
  out.lag = out.identifiable ? out.best_shift : 0;
  return out;
}

int identify_flow_lag(const CampaignData& data, const std::vector<int>& strokes, int max_lag,
                      double min_correlation) {
  return identify_flow_lag_detail(data, strokes, max_lag, min_correlation).lag;
}

namespace {
StageData make(std::size_t nin, std::size_t nout, std::size_t n, std::vector<std::string> in,
               std::vector<std::string> out, std::vector<int> fixed) {
  StageData d;
  d.x.resize(static_cast<Eigen::Index>(nin), static_cast<Eigen::Index>(n));
  d.y.resize(static_cast<Eigen::Index>(nout), static_cast<Eigen::Index>(n));
  d.in_names = std::move(in);
  d.out_names = std::move(out);
  d.fixed = std::move(fixed);
  return d;
}
}  // namespace

StageData stage1_data(const std::vector<Row>& rows, const RowSettings& rs) {
  StageData d = make(5, 1, rows.size(), {"pn", "T", "dp", "dx", "dt"}, {"Qs"}, {4});
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    const auto c = static_cast<Eigen::Index>(k);
    d.x.col(c) << r.f.pn, r.f.temp, r.f.pn - r.f.pr, r.f.dx, rs.window;
    d.y(0, c) = r.qs0;
  }
  return d;
}

StageData stage2_data(const std::vector<Row>& rows, const RowSettings& rs) {
  StageData d =
      make(6, 5, rows.size(), {"pn", "pr", "dp", "T", "Qs", "t1"}, {"pn1", "pr1", "dp1", "T1", "Qs1"}, {5});
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    const auto c = static_cast<Eigen::Index>(k);
    d.x.col(c) << r.f.pn, r.f.pr, r.f.pn - r.f.pr, r.f.temp, r.qs0, rs.horizon;
    d.y.col(c) << r.pn1, r.pr1, r.pn1 - r.pr1, r.temp1, r.qs1;
  }
  return d;
}

StageData stage3_data(const std::vector<Row>& rows, const RowSettings& rs) {
  StageData d = make(8, 1, rows.size(), {"pn1", "pr1", "dp1", "T1", "Qs1", "dpn", "x0", "t1"}, {"x1"}, {7});
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    const auto c = static_cast<Eigen::Index>(k);
    d.x.col(c) << r.pn1, r.pr1, r.pn1 - r.pr1, r.temp1, r.qs1, r.pn1 - r.f.pn, r.f.x, rs.horizon;
    d.y(0, c) = r.x1;
  }
  return d;
}

StageData single_data(const std::vector<Row>& rows, const RowSettings& rs, bool with_flow, bool kinematic) {
  StageData d = with_flow
                    ? make(8, 1, rows.size(), {"pn", "pr", "dp", "T", "qs", "dx", "x0", "t1"}, {"x1"}, {7})
                    : make(7, 1, rows.size(), {"pn", "pr", "dp", "T", "dx", "x0", "t1"}, {"x1"}, {6});
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    const auto c = static_cast<Eigen::Index>(k);
    if (with_flow)
      d.x.col(c) << r.f.pn, r.f.pr, r.f.pn - r.f.pr, r.f.temp, r.f.qs, r.f.dx, r.f.x, rs.horizon;
    else
      d.x.col(c) << r.f.pn, r.f.pr, r.f.pn - r.f.pr, r.f.temp, r.f.dx, r.f.x, rs.horizon;
    d.y(0, c) = r.x1;
  }
  if (kinematic) {
    d.slope_input = with_flow ? 5 : 4;  // dx
    d.slope_gain = kinematic_gain(rs);
  }
  return d;
}

double noise_sd(const std::vector<const std::vector<double>*>& series) {
  std::vector<double> d2;
  for (const auto* s : series)
    for (std::size_t i = 1; i + 1 < s->size(); ++i) {
      const double v = (*s)[i + 1] - 2.0 * (*s)[i] + (*s)[i - 1];
      if (std::isfinite(v)) d2.push_back(v);
    }
  if (d2.empty()) return 0.0;
  auto mean_square = [&](double clip) {
    double sum = 0;
    std::size_t n = 0;
    for (double v : d2)
      if (std::abs(v) <= clip) sum += v * v, ++n;
    return n ? sum / static_cast<double>(n) : 0.0;
  };
  const double ms = mean_square(INFINITY);
  return std::sqrt(mean_square(5.0 * std::sqrt(ms)) / 6.0);
}

bool has_flow_readings(const CampaignData& data) {
  return std::any_of(data.strokes.begin(), data.strokes.end(), [](const StrokeSeries& s) {
    return std::any_of(s.qs.begin(), s.qs.end(), [](double q) { return std::isfinite(q); });
  });
}

Eigen::VectorXd stage2_target_noise(const CampaignData& data, const std::vector<int>& strokes,
                                    const RowSettings& rs) {
  std::vector<std::vector<double>> dp(strokes.size()), ql(strokes.size());
  std::vector<const std::vector<double>*> pn, pr, dps, temp, qs;
  const double s0 = data.rig.piston_area();
  const int w = samples_of(rs.window, data.sample_period, "window");
  for (std::size_t k = 0; k < strokes.size(); ++k) {
    const StrokeSeries& s = data.strokes[static_cast<std::size_t>(strokes[k])];
    pn.push_back(&s.pn);
    pr.push_back(&s.pr);
    temp.push_back(&s.temp);
    for (std::size_t i = 0; i < s.size(); ++i) dp[k].push_back(s.pn[i] - s.pr[i]);
    dps.push_back(&dp[k]);
    if (rs.flow_target == FlowTarget::Theoretical) {
      for (std::size_t i = static_cast<std::size_t>(w); i < s.size(); ++i)
        ql[k].push_back(
            physics::theoretical_flow(s.x[i] - s.x[i - static_cast<std::size_t>(w)], s0, rs.window));
      qs.push_back(&ql[k]);
    } else {
      qs.push_back(&s.qs);
    }
  }
  Eigen::VectorXd n(5);
  n << noise_sd(pn), noise_sd(pr), noise_sd(dps), noise_sd(temp), noise_sd(qs);
  return n;
}

void check_not_constant(const StageData& d, const std::string& stage) {
  if (d.x.cols() == 0) throw EvalError(stage + ": no rows (strokes too short for the horizon and window?)");
  for (Eigen::Index r = 0; r < d.x.rows(); ++r) {
    if (std::find(d.fixed.begin(), d.fixed.end(), static_cast<int>(r)) != d.fixed.end()) continue;
    if (d.x.row(r).maxCoeff() == d.x.row(r).minCoeff()) {
      std::ostringstream o;
      o << stage << ": input '" << d.in_names[static_cast<std::size_t>(r)] << "' is constant (" << d.x(r, 0)
        << ") over the training data; a measured channel must vary to be min-max scaled "
        << "(check the sensor, or train on a campaign where it varies)";
      throw EvalError(o.str());
    }
  }
  for (Eigen::Index r = 0; r < d.y.rows(); ++r) {
    if (d.y.row(r).maxCoeff() == d.y.row(r).minCoeff()) {
      std::ostringstream o;
      o << stage << ": target '" << d.out_names[static_cast<std::size_t>(r)] << "' is constant (" << d.y(r, 0)
        << ") over the training data; a measured channel must vary to be min-max scaled";
      throw EvalError(o.str());
    }
  }
}

}  // namespace hydrocast::eval
