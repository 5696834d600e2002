// SPDX-License-Identifier: GPL-3.0-or-later
#include "accept/trend.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "eval/baselines.hpp"
#include "eval/dataset.hpp"

namespace hydrocast::accept {

namespace {

/// eq. 17's K1 and K2 by least squares over the rows of ordinary extension strokes (eval::fit_eq17).
void fit_eq17_on(const std::vector<Stroke>& strokes, const rig::RigConfig& rig, TrendPoint& p) {
  if (strokes.empty()) return;
  try {
    const eval::CampaignData d = eval::make_campaign(strokes, rig);
    std::vector<int> all(d.strokes.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    eval::RowSettings rs;
    rs.skip_nonfinite = true;
    const auto rows = eval::build_rows(d, all, rs);
    if (rows.size() < 10) return;
    const eval::Eq17Fit f = eval::fit_eq17(d, rows, rs);
    p.eq17_k1 = f.k1;
    p.eq17_k2 = f.k2;
    p.eq17_strokes = static_cast<int>(d.strokes.size());
  } catch (const eval::EvalError&) {
    // too short or irregular strokes: no eq. 17 figures for this campaign
  }
}

}  // namespace

TrendPoint trend_point(const std::string& path) {
  const CampaignStore store = CampaignStore::open(path);
  TrendPoint p;
  p.campaign = std::filesystem::path(path).filename().string();
  const std::string rj = store.rig_json();
  const rig::RigConfig rig = rj.empty() ? rig::default_rig() : rig::parse_rig_json(rj);
  std::vector<Stroke> ordinary;
  if (const auto run = load_run(store)) {
    p.serial = run->info.serial;
    p.date = run->info.date;
    const Verdict v = judge(*run, rig);
    if (const auto* s = v.find(StepId::internal_leakage)) p.leakage_limit = s->limit;
    if (const auto* s = v.find(StepId::starting_pressure_extend)) p.start_extend_limit = s->limit;
    if (const auto* s = v.find(StepId::starting_pressure_retract)) p.start_retract_limit = s->limit;
    if (const auto* s = v.find(StepId::internal_leakage); s && s->run) {
      p.leakage = s->value;
      p.leakage_coeff = std::isfinite(s->detail("settle.coefficient")) ? s->detail("settle.coefficient")
                                                                       : s->detail("decay.coefficient");
    }
    if (const auto* s = v.find(StepId::starting_pressure_extend); s && s->run) p.start_extend = s->value;
    if (const auto* s = v.find(StepId::starting_pressure_retract); s && s->run) p.start_retract = s->value;
    // the ordinary strokes of an acceptance run: its extensions against the load-efficiency loads
    for (const Record* r : run->records_of(StepId::load_efficiency)) {
      Stroke s;
      s.condition = r->condition;
      s.status = StrokeStatus::complete;
      for (const auto& x : r->samples)
        if (x.measured.x > 0.05 * rig.cylinder.stroke && x.measured.x < 0.95 * rig.cylinder.stroke)
          s.samples.push_back(x);
      if (s.samples.size() > 50) ordinary.push_back(std::move(s));
    }
  } else {
    p.serial = store.meta("cylinder_serial").value_or("");
    p.date = store.meta("date").value_or("");
    store.for_each_stroke([&](const Stroke& s) {
      if (s.status == StrokeStatus::complete) ordinary.push_back(s);
    });
  }
  fit_eq17_on(ordinary, rig, p);
  return p;
}

Trend seal_trend(std::vector<TrendPoint> points, const TrendOptions& opt) {
  Trend t;
  for (const auto& p : points) {
    if (p.serial.empty()) continue;
    if (t.serial.empty()) t.serial = p.serial;
    if (p.serial != t.serial)
      throw PlanError("serial", "campaign '" + p.campaign + "' is of cylinder '" + p.serial + "', not '" +
                                    t.serial + "'");
  }
  std::stable_sort(points.begin(), points.end(),
                   [](const TrendPoint& a, const TrendPoint& b) { return a.date < b.date; });
  struct Fig {
    const char* name;
    double TrendPoint::*member;
    double TrendPoint::*limit;  ///< nullptr: no limit
  };
  const Fig figs[] = {
      {"internal_leakage", &TrendPoint::leakage, &TrendPoint::leakage_limit},
      {"starting_pressure_extend", &TrendPoint::start_extend, &TrendPoint::start_extend_limit},
      {"starting_pressure_retract", &TrendPoint::start_retract, &TrendPoint::start_retract_limit},
      {"eq17_k1", &TrendPoint::eq17_k1, nullptr}};
  // the limit of a figure: the newest campaign's plan that has one
  auto limit_of = [&](const Fig& f) {
    if (!f.limit) return kNaN;
    for (size_t j = points.size(); j-- > 0;)
      if (std::isfinite(points[j].*f.limit)) return points[j].*f.limit;
    return kNaN;
  };
  for (size_t i = 0; i < points.size(); ++i) {
    const TrendPoint& p = points[i];
    for (const Fig& f : figs) {
      const double v = p.*f.member;
      if (!std::isfinite(v)) continue;
      const double lim = limit_of(f);
      char b[200];
      if (std::isfinite(lim) && v > lim) {
        std::snprintf(b, sizeof b, "%.4g above the limit %.4g", v, lim);
        t.warnings.push_back({p.campaign, f.name, b});
      }
      for (size_t j = i; j-- > 0;) {
        const double prev = points[j].*f.member;
        if (!std::isfinite(prev)) continue;
        const double change = (v - prev) / std::abs(prev);
        if (std::abs(change) > opt.max_change) {
          std::snprintf(b, sizeof b, "changed by %+.0f %% since %s", change * 100.0,
                        points[j].campaign.c_str());
          t.warnings.push_back({p.campaign, f.name, b});
        }
        break;
      }
    }
  }
  t.points = std::move(points);
  return t;
}

std::string trend_to_json(const Trend& t) {
  using nlohmann::json;
  auto num = [](double d) { return std::isfinite(d) ? json(d) : json(nullptr); };
  json pts = json::array();
  for (const auto& p : t.points)
    pts.push_back({{"campaign", p.campaign},
                   {"date", p.date},
                   {"internal_leakage_mL_min", num(p.leakage)},
                   {"leakage_coefficient_m3_per_s_Pa", num(p.leakage_coeff)},
                   {"starting_pressure_extend_MPa", num(p.start_extend)},
                   {"starting_pressure_retract_MPa", num(p.start_retract)},
                   {"eq17_k1_m3_per_s_Pa", num(p.eq17_k1)},
                   {"eq17_k2_m3_per_s_Pa", num(p.eq17_k2)},
                   {"eq17_strokes", p.eq17_strokes}});
  json w = json::array();
  for (const auto& x : t.warnings)
    w.push_back({{"campaign", x.campaign}, {"figure", x.figure}, {"message", x.message}});
  return json{{"serial", t.serial}, {"points", pts}, {"warnings", w}}.dump();
}

}  // namespace hydrocast::accept
