#include "plot/plot_panel.hpp"

#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <vector>

namespace hydrocast::ui {

struct PlotPanel::Impl {
  QChart* chart = nullptr;
  QChartView* view = nullptr;
  QValueAxis* ax = nullptr;
  QValueAxis* ay = nullptr;
  std::vector<QLineSeries*> series;
};

PlotPanel::PlotPanel(const QString& value_title, QWidget* parent)
    : QWidget(parent), d_(std::make_unique<Impl>()) {
  d_->chart = new QChart();
  d_->chart->setAnimationOptions(QChart::NoAnimation);
  d_->chart->setMargins(QMargins(4, 2, 4, 2));
  d_->chart->setBackgroundRoundness(0);
  d_->chart->legend()->setAlignment(Qt::AlignRight);
  QFont f = font();
  f.setPointSizeF(std::max(9.0, f.pointSizeF()));
  d_->chart->legend()->setFont(f);
  d_->ax = new QValueAxis();
  d_->ay = new QValueAxis();
  d_->ax->setTitleText(tr("Device time (s)"));
  d_->ay->setTitleText(value_title);
  d_->ax->setLabelFormat(QStringLiteral("%.1f"));
  d_->ay->setLabelFormat(QStringLiteral("%.1f"));
  d_->ax->setLabelsFont(f);
  d_->ay->setLabelsFont(f);
  QFont tf = f;
  tf.setBold(true);
  d_->ax->setTitleFont(tf);
  d_->ay->setTitleFont(tf);
  d_->ax->setTickCount(6);
  d_->ay->setTickCount(5);
  d_->chart->addAxis(d_->ax, Qt::AlignBottom);
  d_->chart->addAxis(d_->ay, Qt::AlignLeft);
  d_->view = new QChartView(d_->chart, this);
  d_->view->setRenderHint(QPainter::Antialiasing, false);
  d_->view->setMinimumHeight(120);
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addWidget(d_->view);
}

PlotPanel::~PlotPanel() = default;

int PlotPanel::addSeries(const QString& name, const QColor& color) {
  auto* s = new QLineSeries();
  s->setName(name);
  QPen pen(color);
  pen.setWidthF(2.0);
  s->setPen(pen);
  d_->chart->addSeries(s);
  s->attachAxis(d_->ax);
  s->attachAxis(d_->ay);
  d_->series.push_back(s);
  return static_cast<int>(d_->series.size()) - 1;
}

void PlotPanel::setPoints(int i, const QList<QPointF>& points) {
  d_->series.at(static_cast<size_t>(i))->replace(points);
}
void PlotPanel::setXRange(double lo, double hi) { d_->ax->setRange(lo, hi); }
void PlotPanel::setYRange(double lo, double hi) {
  if (lo != d_->ay->min() || hi != d_->ay->max()) d_->ay->setRange(lo, hi);
}
double PlotPanel::yMin() const { return d_->ay->min(); }
double PlotPanel::yMax() const { return d_->ay->max(); }

QRect PlotPanel::plotArea() const {
  const QRectF r = d_->chart->plotArea();
  const QPoint tl = d_->view->mapTo(this, d_->view->mapFromScene(r.topLeft()));
  const QPoint br = d_->view->mapTo(this, d_->view->mapFromScene(r.bottomRight()));
  return QRect(tl, br);
}

QWidget* PlotPanel::canvas() const { return d_->view->viewport(); }

}  // namespace hydrocast::ui
