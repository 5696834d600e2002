// The thin plotting adapter: one plot with a value axis in one unit against
// device time, a legend, and line series updated by replacing their points.
// The only place that includes Qt Charts (deprecated in later Qt), so that
// the rest of HydroCast does not depend on it.
#pragma once

#include <QColor>
#include <QList>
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
  void setXRange(double lo, double hi);
  void setYRange(double lo, double hi);
  double yMin() const;
  double yMax() const;
  /// The plot area in this widget's coordinates and its width in pixels.
  QRect plotArea() const;
  /// The widget the plot paints on (to count repaints).
  QWidget* canvas() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace hydrocast::ui
