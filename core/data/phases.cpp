// SPDX-License-Identifier: GPL-3.0-or-later
#include "data/phases.hpp"

#include <algorithm>
#include <cmath>

#include "numeric/line_fit.hpp"

namespace hydrocast {

std::vector<double> measured_speed(const std::vector<Sample>& s, double window) {
  std::vector<double> v(s.size(), kNaN);
  size_t first = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    while (first < i && s[first].t < s[i].t - window - 1e-9) ++first;
    const numeric::LineFit f = numeric::fit_line(
        i - first + 1, [&](size_t j) { return s[first + j].t - s[i].t; },
        [&](size_t j) { return s[first + j].measured.x; });
    if (f.n >= 3) v[i] = f.slope;
  }
  return v;
}

PhaseMarks marks_from_motion(const std::vector<Sample>& s, const PhaseRule& rule) {
  PhaseMarks m;
  if (s.size() < 3) return m;
  m.t_command = s.front().t;
  const std::vector<double> v = measured_speed(s, rule.speed_window);
  std::vector<double> ref;
  for (size_t i = 0; i < s.size(); ++i)
    if (s[i].t >= m.t_command + rule.speed_window && std::isfinite(v[i])) ref.push_back(v[i]);
  if (ref.empty()) return m;
  std::nth_element(ref.begin(), ref.begin() + static_cast<long>(ref.size() / 2), ref.end());
  const double steady = ref[ref.size() / 2];
  if (!(std::abs(steady) > 0.0)) return m;
  const double tol = rule.speed_tolerance * std::abs(steady);
  if (!std::isfinite(v.back()) || std::abs(v.back()) > tol) return m;  // not at rest at the end
  for (size_t i = s.size(); i-- > 0;) {
    if (std::isfinite(v[i]) && std::abs(v[i] - steady) <= tol) {
      if (i + 1 < s.size()) m.t_close = s[i + 1].t;
      break;
    }
  }
  return m;
}

double label_phases(std::vector<Sample>& s, const PhaseMarks& m, const PhaseRule& rule) {
  for (auto& x : s)
    x.phase = std::isfinite(m.t_command) && x.t < m.t_command ? Phase::unknown : Phase::steady;
  if (s.empty()) return kNaN;
  const std::vector<double> v = measured_speed(s, rule.speed_window);

  // the steady speed: median from the command (plus one window) to the first disturbance or close
  double ref_end = s.back().t;
  if (std::isfinite(m.t_close)) ref_end = std::min(ref_end, m.t_close);
  for (const auto& d : m.disturbances) ref_end = std::min(ref_end, d.onset);
  const double ref_begin = (std::isfinite(m.t_command) ? m.t_command : s.front().t) + rule.speed_window;
  std::vector<double> ref;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i].t >= ref_begin && s[i].t < ref_end && std::isfinite(v[i])) ref.push_back(v[i]);
  }
  double steady = kNaN;
  if (!ref.empty()) {
    std::nth_element(ref.begin(), ref.begin() + static_cast<long>(ref.size() / 2), ref.end());
    steady = ref[ref.size() / 2];
  }

  // startup: from the command until the speed first comes within the tolerance
  if (std::isfinite(m.t_command) && std::isfinite(steady) && std::abs(steady) > 0.0) {
    for (size_t i = 0; i < s.size(); ++i) {
      if (s[i].t < m.t_command) continue;
      if (std::isfinite(v[i]) && std::abs(v[i] - steady) <= rule.speed_tolerance * std::abs(steady)) break;
      s[i].phase = Phase::startup;
    }
  }
  for (const auto& d : m.disturbances) {
    const double end = d.settled + rule.settle_margin;
    for (auto& x : s) {
      if (x.t >= d.onset && x.t <= end) x.phase = Phase::disturbed;
    }
  }
  if (std::isfinite(m.t_close)) {
    for (auto& x : s) {
      if (x.t >= m.t_close) x.phase = Phase::stopping;
    }
  }
  return steady;
}

}  // namespace hydrocast
