// SPDX-License-Identifier: GPL-3.0-or-later
// Charts of the HydroCast report, drawn with QPainter alone (no Widgets, no
// Qt Charts): line and scatter plots with axes, ticks, units and a legend,
// grouped bars, and a heat map for the stage-2 node-pair table. The same
// paint() call draws into a PDF page (vector), an SVG document or an image.
#pragma once

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <optional>
#include <vector>

class QPainter;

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

/// Where paint() puts the plot area inside `frame` (same device units).
QRectF plot_area(const QRectF& frame, double font_px);

/// Draws the chart into `frame` in the painter's current coordinates;
/// font_px is the size of the tick labels in those units.
void paint(QPainter& p, const QRectF& frame, const Chart& c, double font_px = 9.0);

/// The chart as an SVG document (text stays text), width x height in px.
QByteArray to_svg(const Chart& c, int width, int height);
/// The chart as an image (white background).
QImage to_image(const Chart& c, int width, int height);

/// Heat-map colour of t in [0, 1] (dark blue .. yellow), monotone in lightness.
QColor heat_color(double t);

}  // namespace hydrocast::report
