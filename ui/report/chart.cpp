// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/chart.hpp"

#include <algorithm>
#include <cmath>

namespace hydrocast::report {
namespace {

void data_extent(const Chart& c, bool x_axis, double& lo, double& hi) {
  lo = INFINITY;
  hi = -INFINITY;
  const bool log = x_axis ? c.x.log : c.y.log;
  for (const Series& s : c.series)
    for (const QPointF& q : s.points) {
      const double v = x_axis ? q.x() : q.y();
      if (!std::isfinite(v) || (log && v <= 0)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
}

const std::vector<QColor>& palette() {
  static const std::vector<QColor> p = {
      QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c), QColor(0xff, 0x7f, 0x0e),
      QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b), QColor(0xe3, 0x77, 0xc2), QColor(0x17, 0xbe, 0xcf)};
  return p;
}

}  // namespace

const std::vector<QColor>& series_palette() { return palette(); }

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> t;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return t;
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (double v = first; v <= hi + step * 1e-9; v += step) t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return t;
}

std::vector<double> log_ticks(double lo, double hi) {
  std::vector<double> t;
  if (!(lo > 0) || !(hi > lo)) return t;
  const int k0 = static_cast<int>(std::floor(std::log10(lo) - 1e-9)),
            k1 = static_cast<int>(std::ceil(std::log10(hi) + 1e-9));
  const bool fine = std::log10(hi / lo) < 3.0;
  for (int k = k0; k <= k1; ++k)
    for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
      const double v = m * std::pow(10.0, k);
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back(v);
    }
  return t;
}

QString tick_label(double v, double step) {
  if (v == 0) return QStringLiteral("0");
  step = std::abs(step);
  const double mag = std::max(std::abs(v), step);
  if (mag >= 1e6 || mag < 1e-4 || !(step > 0)) return QString::number(v, 'g', 4);
  // as many decimals as the step needs (0.25 needs two), none for whole steps
  int dec = 0;
  while (dec < 8 && std::abs(std::round(step * std::pow(10.0, dec)) - step * std::pow(10.0, dec)) >
                        1e-6 * step * std::pow(10.0, dec))
    ++dec;
  return QString::number(v, 'f', dec);
}

Range axis_range(const Chart& c, bool x_axis) {
  const Axis& a = x_axis ? c.x : c.y;
  double lo = 0, hi = 0;
  data_extent(c, x_axis, lo, hi);
  if (c.kind == Chart::Kind::bars && !x_axis && !a.log) lo = std::min(lo, 0.0);
  if (!std::isfinite(lo)) lo = a.log ? 1 : 0, hi = a.log ? 10 : 1;
  if (a.lo) lo = *a.lo;
  if (a.hi) hi = *a.hi;
  if (a.log) {
    if (!a.lo) lo = std::pow(10.0, std::floor(std::log10(lo)));
    if (!a.hi) hi = std::pow(10.0, std::ceil(std::log10(hi)));
    if (hi <= lo) hi = lo * 10;
    return {lo, hi};
  }
  if (c.kind == Chart::Kind::bars && !x_axis && !a.hi && !a.log && hi > lo) hi += (hi - lo) * 0.05;
  if (hi <= lo) {
    const double d = lo == 0 ? 1.0 : std::abs(lo) * 0.05;
    lo -= d, hi += d;
  }
  const double pad = (hi - lo) * 0.04;
  if (!a.lo && !(c.kind == Chart::Kind::bars && lo == 0)) lo -= pad;
  if (!a.hi) hi += pad;
  return {lo, hi};
}

QColor heat_color(double t) {
  t = std::clamp(t, 0.0, 1.0);
  // viridis-like: dark blue -> teal -> green -> yellow (lightness rises)
  static const double stops[5][3] = {{0.267, 0.005, 0.329},
                                     {0.230, 0.322, 0.546},
                                     {0.128, 0.567, 0.551},
                                     {0.369, 0.789, 0.383},
                                     {0.993, 0.906, 0.144}};
  const double s = t * 4.0;
  const int i = std::min(3, static_cast<int>(s));
  const double u = s - i;
  auto mix = [&](int ch) { return stops[i][ch] + (stops[i + 1][ch] - stops[i][ch]) * u; };
  return QColor::fromRgbF(static_cast<float>(mix(0)), static_cast<float>(mix(1)), static_cast<float>(mix(2)));
}

}  // namespace hydrocast::report
