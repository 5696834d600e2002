// SPDX-License-Identifier: GPL-3.0-or-later
#include "predict/runtime_table.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

namespace hydrocast::predict {
namespace {

using Clock = std::chrono::steady_clock;

double clock_overhead_ns() {
  std::vector<double> v(2001);
  for (double& d : v) {
    const auto a = Clock::now();
    const auto b = Clock::now();
    d = std::chrono::duration<double, std::nano>(b - a).count();
  }
  std::nth_element(v.begin(), v.begin() + 1000, v.end());
  return v[1000];
}

}  // namespace

RuntimeTable runtime_table(const Model& m, const std::vector<StrokeGroup>& groups, ExpMode mode) {
  const RealtimePredictor rt(m, mode);
  const double overhead = clock_overhead_ns();
  RuntimeTable table;
  table.horizon_s = m.horizon;
  std::vector<RuntimeRow>& rows = table.rows;
  volatile double sink = 0;
  for (const StrokeGroup& g : groups) {
    std::vector<double> t;
    for (const auto& stroke : g.strokes) {
      for (const Features& f : stroke) {
        const auto a = Clock::now();
        const double x1 = rt.predict(f).x1;
        const auto b = Clock::now();
        sink = sink + x1;
        t.push_back(std::max(0.0, std::chrono::duration<double, std::nano>(b - a).count() - overhead));
      }
    }
    if (t.empty()) throw std::invalid_argument("runtime_table: group '" + g.name + "' has no samples");
    RuntimeRow r;
    r.name = g.name;
    r.predictions = static_cast<long>(t.size());
    std::sort(t.begin(), t.end());
    r.max_ns = t.back();
    r.min_ns = t.front();
    r.median_ns = t[t.size() / 2];
    r.lead_ms = m.horizon * 1e3 - r.max_ns * 1e-6;
    rows.push_back(r);
  }
  (void)sink;
  if (rows.empty()) throw std::invalid_argument("runtime_table: no groups");
  double hi = rows.front().max_ns, lo = hi;
  for (const RuntimeRow& r : rows) {
    hi = std::max(hi, r.max_ns);
    lo = std::min(lo, r.max_ns);
  }
  table.lead_safe_ms = m.horizon * 1e3 - hi * 1e-6;
  table.lead_paper_ms = m.horizon * 1e3 - lo * 1e-6;
  return table;
}

std::string runtime_table_markdown(const RuntimeTable& t) {
  std::string s =
      "| group | predictions | max [ns] | median [ns] | lead time = horizon - max [ms] "
      "|\n|---|---|---|---|---|\n";
  char buf[320];
  for (const RuntimeRow& r : t.rows) {
    std::snprintf(buf, sizeof buf, "| %s | %ld | %.0f | %.0f | %.6f |\n", r.name.c_str(), r.predictions,
                  r.max_ns, r.median_ns, r.lead_ms);
    s += buf;
  }
  std::snprintf(
      buf, sizeof buf,
      "\nLead time (safe, from the largest maximum): %.6f ms; the paper's calculation (from the smallest "
      "entry): %.6f ms; horizon %.6g ms.\n",
      t.lead_safe_ms, t.lead_paper_ms, t.horizon_s * 1e3);
  s += buf;
  return s;
}

}  // namespace hydrocast::predict
