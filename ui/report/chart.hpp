// SPDX-License-Identifier: GPL-3.0-or-later
// The chart description HydroCast's charts are made from: line and scatter
// plots with axes, units and a legend, grouped bars, and a heat map for the
// stage-2 node-pair table, with the axis ranges and tick values they show.
// Plain data: report/chart_render.hpp draws it (on Qt Charts) for the screen,
// the report's PDF and SVG pages and images alike.
#pragma once

#include <QColor>
#include <QPointF>
#include <QString>
#include <optional>
#include <vector>

namespace hydrocast::report {

/// Series colours, in the order series are given them. Saturated colours
/// that nothing else in a chart uses (axes and text are black and grey), so
/// a rendered chart can be searched for them.
const std::vector<QColor>& series_palette();

struct Axis {
  QString label;  ///< quantity, e.g. "displacement"
  QString unit;   ///< shown as "label [unit]"; empty for dimensionless
  bool log = false;
  std::optional<double> lo, hi;  ///< fixed range; otherwise from the data
};

struct Series {
  enum class Style { line, points, line_points };
  QString name;
  std::vector<QPointF> points;
  Style style = Style::line;
  QColor color;        ///< invalid: the palette's next colour
  double width = 1.0;  ///< line width relative to the chart's
};

struct Chart {
  enum class Kind { xy, bars, heatmap };
  Kind kind = Kind::xy;
  QString id;     ///< stable identifier (HTML element id)
  QString title;  ///< drawn above the plot
  Axis x, y;
  std::vector<Series> series;  ///< xy: curves; bars: one series per group member, y per category
  /// bars: category names along x (series[k].points[c].y() is the bar's value);
  /// heatmap: column names along x.
  std::vector<QString> categories;
  /// heatmap: row names along y and the cells [row][column] (NaN: empty).
  std::vector<QString> rows;
  std::vector<std::vector<double>> cells;
  QString cell_unit;              ///< heatmap colour-bar unit
  std::optional<QPointF> marked;  ///< heatmap: (column, row) of a cell to outline
};

/// "Nice" tick values covering [lo, hi] with about `target` intervals
/// (steps 1, 2, 5 times a power of ten), every tick inside [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target = 5);
/// Decades 10^k inside [lo, hi] (both > 0), with 2 and 5 times them when
/// the range spans fewer than three decades.
std::vector<double> log_ticks(double lo, double hi);
/// A tick label: shortest of %g forms that keeps the ticks apart.
QString tick_label(double v, double step);

/// The data range an axis shows (padded, or the fixed range).
struct Range {
  double lo = 0, hi = 1;
};
Range axis_range(const Chart& c, bool x_axis);

/// Heat-map colour of t in [0, 1] (dark blue .. yellow), monotone in lightness.
QColor heat_color(double t);

}  // namespace hydrocast::report
