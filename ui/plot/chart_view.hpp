// SPDX-License-Identifier: GPL-3.0-or-later
// A chart of the analysis views (the training view's CV curves, the results
// view's figures, the seal-wear trend) on Qt Charts, from the same chart
// description the report draws (report/chart.hpp). Interactive: the wheel
// zooms about the cursor, a left drag zooms to its rectangle, a middle drag
// (or Ctrl + left drag) and the arrow keys pan, a double click or Home resets;
// a crosshair reads out x and every visible series' value with units; a click
// on a legend entry hides or shows its series; the context menu copies the
// chart or saves it as PNG or SVG. Pressures given in MPa are shown in the
// user's unit (MPa or bar). The stage-2 node-pair heat map stays painted by
// the report's renderer: Qt Charts has no series for a matrix of cells.
#pragma once

#include <QPointF>
#include <QString>
#include <QWidget>
#include <vector>

#include "report/chart.hpp"
#include "settings/units.hpp"

class QChart;
class QChartView;
class QMenu;
class QXYSeries;
class QAbstractSeries;

namespace hydrocast::ui {

class ChartView : public QWidget {
  Q_OBJECT
 public:
  /// The ranges the axes show (in displayed units; bars: x is the category index).
  struct Ranges {
    double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  };

  explicit ChartView(QWidget* parent = nullptr);
  ~ChartView() override;
  void setChart(report::Chart chart);
  const report::Chart& chart() const { return chart_; }
  /// The units axes in MPa are shown in (the chart is rebuilt).
  void setUnits(const Units& u);
  /// In a scrolling page: the wheel zooms only once the chart has focus (a click), or with Ctrl held;
  /// otherwise it scrolls the page.
  void setWheelNeedsFocus(bool on) { wheel_needs_focus_ = on; }
  /// Height / width the view prefers (the report's chart_height).
  void setAspect(double a);
  QSize sizeHint() const override;
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int w) const override;

  /// The Qt Charts view (nullptr for a heat map, which is painted).
  QChartView* chartView() const { return view_; }
  QChart* qchart() const;
  Ranges ranges() const;
  /// The ranges the chart opened with (reset goes back to them).
  Ranges homeRanges() const { return home_; }
  void setRanges(const Ranges& r);
  /// Zooms by `factor` (< 1 in) about the point at `value` (displayed units), keeping it in place.
  void zoomAbout(QPointF value, double factor);
  void resetZoom();
  /// Shows x from lo to hi (displayed units) and fits y to the visible series' points there (xy charts).
  void showX(double lo, double hi);
  /// Value under a viewport position (displayed units).
  QPointF valueAt(QPointF viewport_pos) const;
  /// Viewport position of a value.
  QPointF positionOf(QPointF value) const;
  /// The crosshair's read-out at a displayed x: "x label = v unit" and each visible series' value there.
  QString readoutAt(double x) const;
  /// The read-out the crosshair shows now (empty when the cursor is off the plot).
  QString readout() const { return readout_; }
  /// A series of the chart by its name (its first part when NaN split it); nullptr if none.
  QAbstractSeries* seriesNamed(const QString& name) const;
  bool seriesVisible(const QString& name) const;
  /// Shows or hides every part of the named series (what a click on its legend entry does).
  void setSeriesVisible(const QString& name, bool visible);
  /// The chart as an image of the view's size (white background, no crosshair).
  QImage image() const;
  /// Saves PNG or SVG by the extension; false (and a message in `error`) when it cannot.
  bool save(const QString& path, QString* error = nullptr) const;
  void copyToClipboard() const;
  /// The context menu (copy, save PNG/SVG, reset zoom).
  QMenu* makeMenu(QWidget* parent);

 signals:
  void rangesChanged();

 private:
  friend class PlotView;
  void rebuild();
  void updateCursor(QPointF viewport_pos, bool inside);
  void pan(QPointF pixels);
  /// A drag: the value under `from` ends under `to`.
  void panFrom(QPointF from, QPointF to);
  void pin(QPointF value, QPointF at);
  /// The colour series k is drawn in (its own, or the report's palette).
  QColor colour_of(std::size_t k) const;

  report::Chart chart_;  ///< as given (SI-like report units)
  report::Chart shown_;  ///< in displayed units
  Units units_;
  double aspect_ = 0.5;
  QChartView* view_ = nullptr;
  QWidget* painted_ = nullptr;
  /// The Qt series of each chart series (a line with gaps is several).
  std::vector<std::vector<QAbstractSeries*>> parts_;
  std::vector<bool> hidden_;  ///< per chart series: hidden through its legend entry
  std::vector<bool> sorted_;  ///< per chart series: its points in x order (the read-out interpolates)
  Ranges home_;
  QString readout_;
  double cursor_x_ = 0;
  bool cursor_on_ = false;
  bool wheel_needs_focus_ = false;
};

}  // namespace hydrocast::ui
