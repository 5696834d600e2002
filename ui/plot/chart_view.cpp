// SPDX-License-Identifier: GPL-3.0-or-later
#include "plot/chart_view.hpp"

#include <QPaintEvent>
#include <QPainter>
#include <algorithm>

namespace hydrocast::ui {

ChartView::ChartView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(260, 160);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

void ChartView::setChart(report::Chart chart) {
  chart_ = std::move(chart);
  update();
}

void ChartView::setAspect(double a) {
  aspect_ = std::clamp(a, 0.2, 1.5);
  updateGeometry();
}

QSize ChartView::sizeHint() const { return {560, heightForWidth(560)}; }
int ChartView::heightForWidth(int w) const { return std::max(160, static_cast<int>(w * aspect_)); }

void ChartView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  // a chart is a figure: white paper in either theme, like the report's pages
  p.fillRect(rect(), Qt::white);
  const double font_px = std::max(9.0, QFontInfo(font()).pixelSize() * 0.9);
  report::paint(p, QRectF(rect()).adjusted(2, 2, -2, -2), chart_, font_px);
}

}  // namespace hydrocast::ui
