// SPDX-License-Identifier: GPL-3.0-or-later
// The one renderer of HydroCast's charts, for the screen and for paper: a
// chart description (report/chart.hpp) becomes a Qt Charts QChart, which the
// desktop app shows in its interactive ChartView and the report paints on
// its PDF pages (vector), its HTML's inline SVG and into images. The stage-2
// node-pair heat map is painted with QPainter: Qt Charts has no series for a
// matrix of cells. Needs a QApplication (Qt Charts is built on Qt Widgets'
// graphics view); the offscreen platform will do.
#pragma once

#include <QByteArray>
#include <QFont>
#include <QImage>
#include <QRectF>
#include <vector>

#include "report/chart.hpp"

class QAbstractAxis;
class QAbstractSeries;
class QChart;
class QPainter;

namespace hydrocast::report {

/// A chart on Qt Charts and, per chart series, the Qt series that draw it
/// (a line with NaN gaps is drawn as several; a bar chart's series share one QBarSeries).
struct QtChart {
  QChart* chart = nullptr;  ///< owned by the caller (or the view or scene it is given to)
  std::vector<std::vector<QAbstractSeries*>> parts;
};

/// Builds the chart as given (its units are not converted). `font` is the
/// tick-label font (the title is bold and 15 % larger); `scale` multiplies
/// line widths, marker sizes and margins (a chart built larger than it is
/// drawn keeps whole-pixel fonts).
QtChart build_qchart(const Chart& c, const QFont& font, double scale = 1.0);

/// Sets a value or log axis to [lo, hi]; a value axis gets ticks at 1, 2 or 5
/// times a power of ten (report::nice_ticks). Empty or non-finite ranges are ignored.
void set_axis_range(QAbstractAxis* axis, double lo, double hi);

/// An axis title longer than its axis gets a smaller font (down to about 65 % of `font`) before Qt
/// Charts would cut it short; call after the chart has its size.
void fit_axis_titles(QChart* chart, const QFont& font);

/// Draws the chart into `frame` in the painter's current coordinates, with
/// tick labels font_px high in those units; returns where the plot area
/// (the axes' rectangle) is. Throws std::logic_error without a QApplication.
QRectF paint(QPainter& p, const QRectF& frame, const Chart& c, double font_px = 9.0);

/// The chart as an SVG document (text stays text), width x height in px.
QByteArray to_svg(const Chart& c, int width, int height);
/// The chart as an image (white background).
QImage to_image(const Chart& c, int width, int height);

}  // namespace hydrocast::report
