// SPDX-License-Identifier: GPL-3.0-or-later
#include "accept/judge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "numeric/line_fit.hpp"
#include "numeric/text.hpp"
#include "numeric/units.hpp"
#include "rig/rig_model.hpp"

namespace hydrocast::accept {

namespace {

/// The samples of a record with t in [t0, t1], as indices [first, last): a record's samples are in time
/// order (one device epoch), so the window is found by bisection, not by a scan.
std::pair<size_t, size_t> time_window(const std::vector<Sample>& s, double t0, double t1) {
  const auto lo = std::lower_bound(s.begin(), s.end(), t0, [](const Sample& x, double t) { return x.t < t; });
  const auto hi = std::upper_bound(lo, s.end(), t1, [](double t, const Sample& x) { return t < x.t; });
  return {static_cast<size_t>(lo - s.begin()), static_cast<size_t>(hi - s.begin())};
}

double mean_of(const std::vector<Sample>& s, Channel c, double t0, double t1) {
  double sum = 0;
  int n = 0;
  const auto [first, last] = time_window(s, t0, t1);
  for (size_t i = first; i < last; ++i) {
    const double v = s[i].measured[c];
    if (std::isfinite(v)) {
      sum += v;
      ++n;
    }
  }
  return n ? sum / n : kNaN;
}

double median_of(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double a) { return !std::isfinite(a); }), v.end());
  if (v.empty()) return kNaN;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// Median of a channel over the last `span` seconds of a record.
double tail_median(const std::vector<Sample>& s, Channel c, double span) {
  if (s.empty()) return kNaN;
  const auto [first, last] = time_window(s, s.back().t - span, s.back().t);
  std::vector<double> v;
  for (size_t i = first; i < last; ++i) v.push_back(s[i].measured[c]);
  return median_of(v);
}

/// Indices of the samples whose measured x lies in [lo, hi].
std::vector<size_t> in_travel(const std::vector<Sample>& s, double lo, double hi) {
  std::vector<size_t> idx;
  for (size_t i = 0; i < s.size(); ++i)
    if (s[i].measured.x >= lo && s[i].measured.x <= hi) idx.push_back(i);
  return idx;
}

/// Least-squares slope of a channel over time across the given samples.
double slope_over(const std::vector<Sample>& s, const std::vector<size_t>& idx, Channel c) {
  const auto f = numeric::fit_line(
      idx.size(), [&](size_t i) { return s[idx[i]].t; }, [&](size_t i) { return s[idx[i]].measured[c]; });
  return f.n >= 2 ? f.slope : kNaN;
}

std::vector<size_t> in_time(const std::vector<Sample>& s, double t0, double t1) {
  const auto [first, last] = time_window(s, t0, t1);
  std::vector<size_t> idx(last - first);
  for (size_t i = first; i < last; ++i) idx[i - first] = i;
  return idx;
}

/// Moving mean of a channel over `span` seconds; its min and max over [t0, t1].
std::pair<double, double> smoothed_range(const std::vector<Sample>& s, Channel c, double t0, double t1,
                                         double span) {
  double lo = 1e300, hi = -1e300;
  const auto idx = in_time(s, t0, t1);
  for (size_t k = 0; k < idx.size(); ++k) {
    const double t = s[idx[k]].t;
    if (t + span > t1) break;
    const double m = mean_of(s, c, t, t + span);
    lo = std::min(lo, m);
    hi = std::max(hi, m);
  }
  return {lo, hi};
}

double mark(const Record& r, const char* name) {
  auto it = r.marks.find(name);
  return it == r.marks.end() ? kNaN : it->second;
}

void decide(StepResult& r) {
  if (!std::isfinite(r.value)) {
    r.pass = false;
    if (r.reason.empty()) r.reason = "no value could be measured";
    return;
  }
  bool ok = false;
  if (r.limit_type == "max") ok = r.value <= r.limit;
  if (r.limit_type == "min") ok = r.value >= r.limit;
  if (r.limit_type == "within") ok = std::abs(r.value - r.nominal) <= r.limit;
  if (!ok && r.reason.empty()) r.reason = "outside the limit";
  r.pass = ok && r.reason.empty();
}

class Judge {
 public:
  Judge(const Run& run, const rig::RigConfig& rig) : run_(run), rig_(rig), model_(rig) {}

  StepResult step(const StepPlan& s) {
    StepResult r;
    r.id = s.id;
    const auto recs = run_.records_of(s.id);
    const std::string id(to_string(s.id));
    if (auto it = run_.aborted.find(id); it != run_.aborted.end()) {
      r.reason = it->second;
      return r;
    }
    if (recs.empty()) {
      r.reason = "no records";
      return r;
    }
    r.run = true;
    switch (s.id) {
      case StepId::trial_run:
        trial_run(s, recs, r);
        break;
      case StepId::starting_pressure_extend:
      case StepId::starting_pressure_retract:
        starting_pressure(s, *recs.front(), r);
        break;
      case StepId::proof_pressure:
        proof(s, recs, r);
        break;
      case StepId::internal_leakage:
        leakage(s, r);
        break;
      case StepId::low_pressure_run:
        low_pressure(s, recs, r);
        break;
      case StepId::load_efficiency:
        efficiency(s, recs, r);
        break;
      case StepId::stroke:
        stroke(s, r);
        break;
    }
    decide(r);
    return r;
  }

 private:
  double stroke_len() const { return rig_.cylinder.stroke; }

  void trial_run(const StepPlan& s, const std::vector<const Record*>& recs, StepResult& r) {
    // run in until steady: the change of mean speed and pressure between the last two strokes each way
    r.unit = "%";
    r.limit = s.limit * 100.0;
    r.limit_type = "max";
    double change = 0.0;
    for (const char* dir : {"extend_", "retract_"}) {
      const bool ext = dir[0] == 'e';
      std::vector<std::pair<double, double>> speed_pressure;
      for (const Record* rec : recs) {
        if (rec->part.rfind(dir, 0) != 0) continue;
        const auto& smp = rec->samples;
        double xmin = 1e9, xmax = -1e9;
        for (const auto& x : smp) {
          if (!std::isfinite(x.measured.x)) continue;
          xmin = std::min(xmin, x.measured.x);
          xmax = std::max(xmax, x.measured.x);
        }
        if ((ext && xmax < stroke_len() - 2 * kMm) || (!ext && xmin > 2 * kMm))
          r.reason = rec->part + " was not a full stroke";
        const auto idx = in_travel(smp, 0.1 * stroke_len(), 0.9 * stroke_len());
        const double v = std::abs(slope_over(smp, idx, Channel::x));
        double p = 0;
        for (size_t i : idx) p += ext ? smp[i].measured.pn : smp[i].measured.pr;
        p = idx.empty() ? kNaN : p / static_cast<double>(idx.size());
        r.details.push_back({rec->part + ".speed", v / kMm, "mm/s"});
        r.details.push_back({rec->part + (ext ? ".cap_pressure" : ".rod_pressure"), p / kMPa, "MPa"});
        speed_pressure.emplace_back(v, p);
      }
      const size_t n = speed_pressure.size();
      if (n < 2) continue;
      const auto [v1, p1] = speed_pressure[n - 2];
      const auto [v2, p2] = speed_pressure[n - 1];
      change = std::max({change, std::abs(v2 - v1) / v1, std::abs(p2 - p1) / p1});
    }
    r.value = change * 100.0;
  }

  void starting_pressure(const StepPlan& s, const Record& rec, StepResult& r) {
    const bool ext = s.id == StepId::starting_pressure_extend;
    const Channel port = ext ? Channel::pn : Channel::pr, other = ext ? Channel::pr : Channel::pn;
    const double a_port = ext ? rig_.piston_area() : rig_.annulus_area();
    const double a_other = ext ? rig_.annulus_area() : rig_.piston_area();
    r.unit = "MPa";
    r.limit = s.limit / kMPa;
    r.limit_type = "max";
    // first movement: the 50 ms moving mean of the displacement advances by more than `motion` within
    // 0.1 s (a creep of a few micrometres per second before breakaway does not count); the pressures at
    // that moment from a line fitted to the ramp before it
    const auto& smp = rec.samples;
    const double t_ramp = mark(rec, "ramp_start");
    constexpr double kWindow = 0.1, kMean = 0.05;
    double t_on = kNaN;
    for (const auto& x : smp) {
      if (x.t < t_ramp + kWindow + kMean) continue;
      const double now = mean_of(smp, Channel::x, x.t - kMean, x.t);
      const double before = mean_of(smp, Channel::x, x.t - kWindow - kMean, x.t - kWindow);
      if (std::abs(now - before) > s.motion) {
        t_on = x.t - kWindow;
        break;
      }
    }
    if (!std::isfinite(t_on)) {
      double pmax = 0;
      for (const auto& x : smp) pmax = std::max(pmax, x.measured[port]);
      r.reason = "no movement up to " + format_printf("%.3f MPa", pmax / kMPa);
      return;
    }
    const auto ramp = in_time(smp, std::max(t_ramp, t_on - 1.0), t_on);
    auto at_onset = [&](Channel c) {
      const auto f = numeric::fit_line(
          ramp.size(), [&](size_t i) { return smp[ramp[i]].t - t_on; },
          [&](size_t i) { return smp[ramp[i]].measured[c]; });
      return f.n >= 2 ? f.intercept : kNaN;
    };
    const double p = at_onset(port), q = at_onset(other);
    const double net = p - q * a_other / a_port;
    r.value = p / kMPa;
    r.details = {{"first_movement_s", t_on - t_ramp, "s"},
                 {"opposite_pressure", q / kMPa, "MPa"},
                 {"net_pressure", net / kMPa, "MPa"},
                 {"breakaway_force", net * a_port, "N"}};
  }

  void proof(const StepPlan& s, const std::vector<const Record*>& recs, StepResult& r) {
    const double target = s.factor * run_.plan.rated_pressure;
    r.unit = "MPa";
    r.limit = s.limit / kMPa;
    r.limit_type = "max";
    double worst = 0.0;
    for (const Record* rec : recs) {
      const Channel port = rec->part == "extended" ? Channel::pn : Channel::pr;
      const double h0 = mark(*rec, "hold_start"), h1 = mark(*rec, "hold_end");
      const double p0 = mean_of(rec->samples, port, h0, h0 + 0.2);
      const double pm = mean_of(rec->samples, port, h0, h1);
      const auto [plo, phi] = smoothed_range(rec->samples, port, h0, h1, 0.1);
      const auto [xlo, xhi] = smoothed_range(rec->samples, Channel::x, h0, h1, 0.1);
      (void)phi;
      const double drop = p0 - plo, moved = xhi - xlo;
      worst = std::max(worst, drop);
      r.details.push_back({rec->part + ".mean_pressure", pm / kMPa, "MPa"});
      r.details.push_back({rec->part + ".pressure_drop", drop / kMPa, "MPa"});
      r.details.push_back({rec->part + ".movement", moved / kMm, "mm"});
      if (!(pm >= 0.97 * target))
        r.reason = rec->part + ": the proof pressure " + format_printf("%.2f MPa", target / kMPa) +
                   " was not reached";
      if (!(moved <= s.limit2))
        r.reason =
            rec->part + ": the piston moved " + format_printf("%.3f mm", moved / kMm) + " during the hold";
    }
    r.details.push_back({"proof_pressure", target / kMPa, "MPa"});
    r.details.push_back({"hold", s.hold, "s"});
    const std::string key = std::string(to_string(s.id)) + ".external_leakage";
    if (auto it = run_.answers.find(key); it != run_.answers.end()) {
      const double drops = std::atof(it->second.c_str());
      r.details.push_back({"external_leakage", drops, "drops"});
      if (drops > 0) r.reason = "external leakage seen (" + it->second + " drops)";
    }
    r.value = worst / kMPa;
  }

  void leakage(const StepPlan& s, StepResult& r) {
    r.unit = "mL/min";
    r.limit = s.limit / kMlMin;
    r.limit_type = "max";
    const double s0 = rig_.piston_area();
    double worst = kNaN;
    if (const Record* rec = run_.record(s.id, "decay")) {
      // q = C |dpn/dt|, C = (V0 + S0 x) / EB(p) + S0^2 / k_stop: the oil's and the end stop's compliance
      const auto& smp = rec->samples;
      const double t_shut = mark(*rec, "shut") + 0.05;
      const double p_shut = mean_of(smp, Channel::pn, t_shut, t_shut + 0.02);
      double t_end = t_shut + s.measure;
      for (const auto& x : smp)
        if (x.t > t_shut && x.measured.pn < 0.8 * p_shut) {
          t_end = std::min(t_end, x.t);
          break;
        }
      const auto idx = in_time(smp, t_shut, t_end);
      const double slope = slope_over(smp, idx, Channel::pn);
      const double p = mean_of(smp, Channel::pn, t_shut, t_end),
                   pr = mean_of(smp, Channel::pr, t_shut, t_end);
      const double x = mean_of(smp, Channel::x, t_shut, t_end);
      const double cap = (rig_.cylinder.dead_volume_cap + s0 * x) / model_.bulk_modulus(p) +
                         s0 * s0 / rig_.end_stops.stiffness;
      const double q = cap * std::abs(slope);
      r.details.push_back({"decay.leakage", q / kMlMin, "mL/min"});
      r.details.push_back({"decay.cap_pressure", p / kMPa, "MPa"});
      r.details.push_back({"decay.pressure_difference", (p - pr) / kMPa, "MPa"});
      r.details.push_back({"decay.coefficient", q / (p - pr), "m3/(s*Pa)"});
      r.details.push_back({"decay.window", t_end - t_shut, "s"});
      worst = q;
    }
    if (const Record* rec = run_.record(s.id, "settle")) {
      // creep under load with the cap side blocked: q = S0 |dx/dt|
      const auto& smp = rec->samples;
      const double t0 = mark(*rec, "measure_start"), t1 = mark(*rec, "measure_end");
      const double v = slope_over(smp, in_time(smp, t0, t1), Channel::x);
      const double p = mean_of(smp, Channel::pn, t0, t1), pr = mean_of(smp, Channel::pr, t0, t1);
      const double q = s0 * std::abs(v);
      r.details.push_back({"settle.leakage", q / kMlMin, "mL/min"});
      r.details.push_back({"settle.cap_pressure", p / kMPa, "MPa"});
      r.details.push_back({"settle.pressure_difference", (p - pr) / kMPa, "MPa"});
      r.details.push_back({"settle.coefficient", q / (p - pr), "m3/(s*Pa)"});
      r.details.push_back({"settle.creep_speed", v / kMm, "mm/s"});
      worst = std::isfinite(worst) ? std::max(worst, q) : q;
    }
    r.value = worst / kMlMin;
  }

  void low_pressure(const StepPlan& s, const std::vector<const Record*>& recs, StepResult& r) {
    // the speed over 50 ms windows every 10 ms across the middle 80 % of the stroke; crawling when its
    // coefficient of variation passes the limit
    r.unit = "%";
    r.limit = s.limit * 100.0;
    r.limit_type = "max";
    double worst = 0.0;
    for (const Record* rec : recs) {
      const auto& smp = rec->samples;
      const auto idx = in_travel(smp, 0.1 * stroke_len(), 0.9 * stroke_len());
      if (idx.size() < 10) {
        r.reason = rec->part + ": the piston stalled";
        continue;
      }
      const double t0 = smp[idx.front()].t, t1 = smp[idx.back()].t;
      double sum = 0, sum2 = 0;
      int n = 0;
      for (double t = t0; t + 0.05 <= t1; t += 0.01) {
        const double v = slope_over(smp, in_time(smp, t, t + 0.05), Channel::x);
        if (!std::isfinite(v)) continue;
        sum += v;
        sum2 += v * v;
        ++n;
      }
      const double mean = n ? sum / n : kNaN;
      const double cv = n > 1 ? std::sqrt(std::max(sum2 / n - mean * mean, 0.0)) / std::abs(mean) : kNaN;
      r.details.push_back({rec->part + ".mean_speed", mean / kMm, "mm/s"});
      r.details.push_back({rec->part + ".speed_cv", cv * 100.0, "%"});
      worst = std::max(worst, cv);
    }
    r.value = worst * 100.0;
    if (r.value > r.limit) r.reason = "crawling: the speed varies by more than the limit";
  }

  void efficiency(const StepPlan& s, const std::vector<const Record*>& recs, StepResult& r) {
    // force of the load cylinder at its relief setting against cap pressure x piston area, over the load
    // range; judged at the highest load (the rated pressure)
    r.unit = "%";
    r.limit = s.limit * 100.0;
    r.limit_type = "min";
    double at_top = kNaN, top = -1.0;
    for (const Record* rec : recs) {
      const auto idx = in_travel(rec->samples, 0.2 * stroke_len(), 0.8 * stroke_len());
      double p = 0;
      for (size_t i : idx) p += rec->samples[i].measured.pn;
      p /= std::max<double>(1.0, static_cast<double>(idx.size()));
      const double eta = rec->condition.load_pa * rig_.load_area() / (p * rig_.piston_area());
      r.details.push_back({format_printf("at_%.1f_MPa", rec->condition.load_pa / kMPa), eta * 100.0, "%"});
      if (rec->condition.load_pa > top) top = rec->condition.load_pa, at_top = eta;
    }
    r.value = at_top * 100.0;
  }

  void stroke(const StepPlan& s, StepResult& r) {
    r.unit = "mm";
    r.limit = s.limit / kMm;
    r.limit_type = "within";
    r.nominal = stroke_len() / kMm;
    const Record* ext = run_.record(s.id, "extend");
    const Record* ret = run_.record(s.id, "retract");
    if (!ext || !ret) {
      r.reason = "needs a retracted and an extended record";
      return;
    }
    const double xe = tail_median(ext->samples, Channel::x, 0.3),
                 xr = tail_median(ret->samples, Channel::x, 0.3);
    r.details = {{"extended", xe / kMm, "mm"}, {"retracted", xr / kMm, "mm"}};
    r.value = (xe - xr) / kMm;
  }

  const Run& run_;
  const rig::RigConfig& rig_;
  rig::RigModel model_;
};

}  // namespace

double StepResult::detail(const std::string& key) const {
  for (const auto& f : details)
    if (f.key == key) return f.value;
  return kNaN;
}

const StepResult* Verdict::find(StepId id) const {
  for (const auto& s : steps)
    if (s.id == id) return &s;
  return nullptr;
}

Verdict judge(const Run& run, const rig::RigConfig& rig) {
  Verdict v;
  Judge j(run, rig);
  v.pass = !run.plan.steps.empty();
  for (const auto& s : run.plan.steps) {
    v.steps.push_back(j.step(s));
    v.pass = v.pass && v.steps.back().pass;
  }
  return v;
}

std::string verdict_to_json(const Run& run, const Verdict& v) {
  using nlohmann::json;
  auto num = [](double d) { return std::isfinite(d) ? json(d) : json(nullptr); };
  json steps = json::object();
  for (const auto& s : v.steps) {
    json d = json::object();
    for (const auto& f : s.details) d[f.key] = {{"value", num(f.value)}, {"unit", f.unit}};
    json o = {{"value", num(s.value)},      {"unit", s.unit}, {"limit", num(s.limit)},
              {"limit_type", s.limit_type}, {"pass", s.pass}, {"run", s.run},
              {"reason", s.reason},         {"details", d}};
    if (std::isfinite(s.nominal)) o["nominal"] = s.nominal;
    steps[std::string(to_string(s.id))] = o;
  }
  const json j = {{"pass", v.pass},
                  {"steps", steps},
                  {"plan", run.plan.id},
                  {"serial", run.info.serial},
                  {"operator", run.info.operator_name},
                  {"date", run.info.date},
                  {"rig", run.info.rig_id},
                  {"temperature_C", run.plan.temperature}};
  return j.dump();
}

}  // namespace hydrocast::accept
