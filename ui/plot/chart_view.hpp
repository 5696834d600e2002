// SPDX-License-Identifier: GPL-3.0-or-later
// A widget showing one report chart (report/chart.hpp): the training view's
// CV curves and pair map and the results view's figures are the report's
// charts, drawn by the same paint() as the PDF and HTML.
#pragma once

#include <QWidget>

#include "report/chart.hpp"

namespace hydrocast::ui {

class ChartView : public QWidget {
  Q_OBJECT
 public:
  explicit ChartView(QWidget* parent = nullptr);
  void setChart(report::Chart chart);
  const report::Chart& chart() const { return chart_; }
  /// Height / width the view prefers (the report's chart_height).
  void setAspect(double a);
  QSize sizeHint() const override;
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int w) const override;

 protected:
  void paintEvent(QPaintEvent* e) override;

 private:
  report::Chart chart_;
  double aspect_ = 0.5;
};

}  // namespace hydrocast::ui
