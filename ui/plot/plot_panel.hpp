// SPDX-License-Identifier: GPL-3.0-or-later
// The live view's plot: one value axis in one unit against device time, a
// legend, and line series updated by replacing their points. Painted with
// QPainter alone (grid, ticks, labels, polylines): at 1 kHz input and 40
// redraws/s of four panels, Qt Charts' scene graph cost more than the frame
// budget (docs/gui.md, "Live view"). Colours follow the widget's palette.
#pragma once

#include <QColor>
#include <QList>
#include <QPair>
#include <QPointF>
#include <QRect>
#include <QString>
#include <QWidget>
#include <memory>

namespace hydrocast::ui {

class PlotPanel : public QWidget {
  Q_OBJECT
 public:
  PlotPanel(const QString& value_title, QWidget* parent = nullptr);
  ~PlotPanel() override;
  int addSeries(const QString& name, const QColor& color);
  /// Replaces all points of a series (one repaint, no per-point work).
  void setPoints(int series, const QList<QPointF>& points);
  /// The value axis title (quantity and unit).
  void setValueTitle(const QString& title);
  QString valueTitle() const;
  void setXRange(double lo, double hi);
  void setYRange(double lo, double hi);
  double yMin() const;
  double yMax() const;
  double xMin() const;
  double xMax() const;
  /// Labelled vertical markers at these x (the live view's marks).
  void setMarkers(const QList<QPair<double, QString>>& markers);
  /// A crosshair line at x (NaN: none).
  void setCursorX(double x);
  /// x at a horizontal position in this widget.
  double xAt(double px) const;
  /// The horizontal position of x in this widget.
  double pixelOf(double x) const;
  /// The plot area in this widget's coordinates and its width in pixels.
  QRect plotArea() const;
  /// The widget the plot paints on (to count repaints).
  QWidget* canvas() const;

 protected:
  void paintEvent(QPaintEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace hydrocast::ui
