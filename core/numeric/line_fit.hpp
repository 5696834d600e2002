// SPDX-License-Identifier: GPL-3.0-or-later
// The least-squares straight line of HydroCast, written once (header only,
// no dependency, allocation-free: the predictor's dx feature uses it too).
//
// NaN policy of every least-squares fit (also numeric/least_squares.hpp): a
// point with a non-finite coordinate is left out, and the fit says how many
// points it used; with fewer than two usable points, or all x equal, the
// slope and intercept are NaN. Sums are centred on the means (two passes),
// so a line far from the origin (a displacement of 200 mm moving by
// micrometres) loses no digits to cancellation.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

namespace hydrocast::numeric {

struct LineFit {
  double slope = std::numeric_limits<double>::quiet_NaN();
  double intercept = std::numeric_limits<double>::quiet_NaN();  ///< value at x = 0
  std::size_t n = 0;                                            ///< points used
  bool ok() const { return std::isfinite(slope); }
  double at(double x) const { return intercept + slope * x; }
};

/// y = intercept + slope x through the points (x(i), y(i)), i in [0, n).
template <class XAt, class YAt>
LineFit fit_line(std::size_t n, const XAt& x, const YAt& y) {
  LineFit f;
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = x(i), b = y(i);
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    mx += a;
    my += b;
    ++f.n;
  }
  if (f.n < 2) return f;
  mx /= static_cast<double>(f.n);
  my /= static_cast<double>(f.n);
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = x(i), b = y(i);
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    sxy += (a - mx) * (b - my);
    sxx += (a - mx) * (a - mx);
  }
  if (!(sxx > 0.0)) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  return f;
}

inline LineFit fit_line(std::span<const double> x, std::span<const double> y) {
  return fit_line(
      x.size() < y.size() ? x.size() : y.size(), [&](std::size_t i) { return x[i]; },
      [&](std::size_t i) { return y[i]; });
}

/// y over its index 0, 1, ..., n - 1.
inline LineFit fit_line(std::span<const double> y) {
  return fit_line(
      y.size(), [](std::size_t i) { return static_cast<double>(i); }, [&](std::size_t i) { return y[i]; });
}

}  // namespace hydrocast::numeric
