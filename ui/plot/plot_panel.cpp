// SPDX-License-Identifier: GPL-3.0-or-later
#include "plot/plot_panel.hpp"

#include <QFontMetrics>
#include <QHash>
#include <QPaintEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>
#include <QStaticText>
#include <algorithm>
#include <cmath>
#include <vector>

namespace hydrocast::ui {

namespace {

struct Series {
  QString name;
  QColor color;
  QList<QPointF> points;
};

/// Tick step of about `target` intervals over a span: 1, 2 or 5 times a power of ten.
double nice_step(double span, int target) {
  if (!(span > 0) || !std::isfinite(span)) return 1.0;
  const double raw = span / std::max(1, target);
  const double e = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * e >= raw * 0.999) return m * e;
  return 10.0 * e;
}

/// Decimals that show a tick step exactly (0.25 -> 2, 5 -> 0).
int decimals_for(double step) {
  int d = 0;
  while (d < 6 && std::abs(step * std::pow(10.0, d) - std::round(step * std::pow(10.0, d))) > 1e-6) ++d;
  return d;
}

}  // namespace

struct PlotPanel::Impl {
  QString x_title;
  QString y_title;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  std::vector<Series> series;
  QList<QPair<double, QString>> markers;
  double cursor_x = NAN;
  QPolygonF scratch;
  int label_w = -1;     ///< width of the widest y tick label (font dependent, measured once)
  int legend_w = -1;    ///< width of the longest series name
  double title_w = -1;  ///< width of the value title in bold
  QHash<QString, QStaticText>
      labels;  ///< laid-out tick labels (shaping text is the costliest part of a frame)

  const QStaticText& label(const QString& s, const QFont& f) {
    const QString key = s + QChar(0x1f) + QString::number(f.pointSizeF(), 'f', 2) + (f.bold() ? u'b' : u'n');
    auto it = labels.find(key);
    if (it != labels.end()) return *it;
    if (labels.size() > 400) labels.clear();
    QStaticText t(s);
    t.setTextFormat(Qt::PlainText);
    t.setPerformanceHint(QStaticText::AggressiveCaching);
    t.prepare(QTransform(), f);
    return *labels.insert(key, t);
  }
};

PlotPanel::PlotPanel(const QString& value_title, QWidget* parent)
    : QWidget(parent), d_(std::make_unique<Impl>()) {
  d_->x_title = tr("Device time (s)");
  d_->y_title = value_title;
  setAttribute(Qt::WA_OpaquePaintEvent);
  setBackgroundRole(QPalette::Base);
  setAutoFillBackground(false);
  const QFontMetrics fm(font());
  // two lines of tick labels and titles plus room for the curves
  setMinimumHeight(fm.height() * 4 + 60);
  setMinimumWidth(240);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

PlotPanel::~PlotPanel() = default;

int PlotPanel::addSeries(const QString& name, const QColor& color) {
  d_->series.push_back({name, color, {}});
  d_->legend_w = -1;
  update();
  return static_cast<int>(d_->series.size()) - 1;
}

void PlotPanel::setPoints(int i, const QList<QPointF>& points) {
  d_->series.at(static_cast<size_t>(i)).points = points;
  update(plotArea());
}

void PlotPanel::setValueTitle(const QString& title) {
  d_->y_title = title;
  d_->title_w = -1;
  update();
}
QString PlotPanel::valueTitle() const { return d_->y_title; }
void PlotPanel::setXRange(double lo, double hi) {
  if (!(hi > lo) || (lo == d_->x0 && hi == d_->x1)) return;
  d_->x0 = lo;
  d_->x1 = hi;
  update();
}

void PlotPanel::setYRange(double lo, double hi) {
  if (!(hi > lo) || (lo == d_->y0 && hi == d_->y1)) return;
  d_->y0 = lo;
  d_->y1 = hi;
  update();
}

double PlotPanel::yMin() const { return d_->y0; }
double PlotPanel::yMax() const { return d_->y1; }
double PlotPanel::xMin() const { return d_->x0; }
double PlotPanel::xMax() const { return d_->x1; }

void PlotPanel::setMarkers(const QList<QPair<double, QString>>& m) {
  if (m == d_->markers) return;
  d_->markers = m;
  update(plotArea());
}

void PlotPanel::setCursorX(double x) {
  if (x == d_->cursor_x || (std::isnan(x) && std::isnan(d_->cursor_x))) return;
  d_->cursor_x = x;
  update(plotArea());
}

double PlotPanel::xAt(double px) const {
  const QRect a = plotArea();
  return d_->x0 + (px - a.left()) * (d_->x1 - d_->x0) / std::max(1, a.width());
}

double PlotPanel::pixelOf(double x) const {
  const QRect a = plotArea();
  return a.left() + (x - d_->x0) * a.width() / (d_->x1 - d_->x0);
}

QRect PlotPanel::plotArea() const {
  const QFontMetrics fm(font());
  if (d_->label_w < 0) d_->label_w = fm.horizontalAdvance(QStringLiteral("-0000.0"));
  const int label_w = d_->label_w;
  const int left = fm.height() + 6 + label_w + 4;  // y title (rotated), tick labels
  const int bottom = fm.height() * 2 + 8;          // tick labels, x title
  const int top = fm.height() / 2 + 2, right = 10;
  return QRect(QPoint(left, top), QPoint(width() - 1 - right, height() - 1 - bottom));
}

QWidget* PlotPanel::canvas() const { return const_cast<PlotPanel*>(this); }

void PlotPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::FontChange || e->type() == QEvent::LanguageChange) {
    d_->labels.clear();
    d_->label_w = d_->legend_w = -1;
    d_->title_w = -1;
  }
  if (e->type() == QEvent::LanguageChange) d_->x_title = tr("Device time (s)");
  QWidget::changeEvent(e);
}

void PlotPanel::paintEvent(QPaintEvent* event) {
  QPainter p(this);
  const QPalette& pal = palette();
  const QRect area = plotArea();
  const QColor text = pal.color(QPalette::WindowText);
  // opaque colours only: the raster engine blends translucent spans on its
  // thread pool, which costs more in wake-ups than it saves at this size
  const QColor base = pal.color(QPalette::Base), mid = pal.color(QPalette::Mid);
  const QColor grid =
      QColor::fromRgbF(0.6f * base.redF() + 0.4f * mid.redF(), 0.6f * base.greenF() + 0.4f * mid.greenF(),
                       0.6f * base.blueF() + 0.4f * mid.blueF());
  const QColor window = pal.color(QPalette::Window);
  p.fillRect(QRect(0, 0, width(), area.top()), window);
  p.fillRect(QRect(0, area.bottom() + 1, width(), height() - area.bottom() - 1), window);
  p.fillRect(QRect(0, area.top(), area.left(), area.height()), window);
  p.fillRect(QRect(area.right() + 1, area.top(), width() - area.right() - 1, area.height()), window);
  p.fillRect(area, pal.color(QPalette::Base));
  (void)event;
  const QFontMetrics fm(font());
  const double sx = area.width() / (d_->x1 - d_->x0);
  const double sy = area.height() / (d_->y1 - d_->y0);
  const auto px = [&](double x) { return area.left() + (x - d_->x0) * sx; };
  const auto py = [&](double y) { return area.bottom() - (y - d_->y0) * sy; };

  // grid and tick labels
  const double xs = nice_step(d_->x1 - d_->x0, std::max(2, area.width() / 110));
  const double ys = nice_step(d_->y1 - d_->y0, std::max(2, area.height() / 35));
  const int xd = decimals_for(xs), yd = decimals_for(ys);
  p.setFont(font());
  for (double v = std::ceil(d_->x0 / xs) * xs; v <= d_->x1 + 1e-9 * xs; v += xs) {
    const int x = static_cast<int>(std::lround(px(v)));
    p.fillRect(QRect(x, area.top(), 1, area.height()), grid);
    p.setPen(text);
    const QStaticText& t = d_->label(QString::number(v, 'f', xd), font());
    p.drawStaticText(QPointF(x - t.size().width() / 2, area.bottom() + 3), t);
  }
  for (double v = std::ceil(d_->y0 / ys) * ys; v <= d_->y1 + 1e-9 * ys; v += ys) {
    const int y = static_cast<int>(std::lround(py(v)));
    p.fillRect(QRect(area.left(), y, area.width(), 1), grid);
    p.setPen(text);
    const QStaticText& t = d_->label(QString::number(std::abs(v) < 1e-12 * ys ? 0.0 : v, 'f', yd), font());
    p.drawStaticText(QPointF(area.left() - 4 - t.size().width(), y - t.size().height() / 2), t);
  }
  // axis titles
  QFont tf = font();
  tf.setBold(true);
  p.setFont(tf);
  const QStaticText& xt = d_->label(d_->x_title, tf);
  p.drawStaticText(QPointF(area.center().x() - xt.size().width() / 2, height() - xt.size().height() - 2), xt);
  {
    // the value title runs up the left edge, centred on the widget; in a short
    // panel its font shrinks until it fits (never below 70 %)
    QFont yf = tf;
    const double room = height() - 4.0;
    if (d_->title_w < 0) d_->title_w = QFontMetricsF(tf).horizontalAdvance(d_->y_title);
    const double w = d_->title_w;
    if (w > room && w > 0) yf.setPointSizeF(std::max(0.7, room / w) * tf.pointSizeF());
    const QStaticText& yt = d_->label(d_->y_title, yf);
    p.save();
    p.setFont(yf);
    p.translate(2, height() / 2.0);
    p.rotate(-90);
    p.drawStaticText(QPointF(-yt.size().width() / 2, 0), yt);
    p.restore();
  }
  p.setFont(font());
  p.setPen(QPen(text, 1));
  p.drawRect(area.adjusted(0, 0, -1, -1));

  // series, clipped to the plot area
  p.save();
  p.setClipRect(area.adjusted(1, 1, -1, -1));
  for (const Series& s : d_->series) {
    if (s.points.size() < 2) continue;
    d_->scratch.resize(s.points.size());
    for (qsizetype k = 0; k < s.points.size(); ++k)
      d_->scratch[k] = QPointF(px(s.points[k].x()), py(s.points[k].y()));
    // two cosmetic 1 px polylines one pixel apart: the look of a 2 px line on
    // the raster engine's fast line path (a 2 px pen goes through the stroker,
    // several times slower for a thousand-point trace)
    QPen pen(s.color, 0);
    pen.setCosmetic(true);
    p.setPen(pen);
    p.drawPolyline(d_->scratch);
    p.translate(0, 1);
    p.drawPolyline(d_->scratch);
    p.translate(0, -1);
  }
  // marks (labelled, dashed) and the crosshair
  for (const auto& [mx, label] : d_->markers) {
    if (mx < d_->x0 || mx > d_->x1) continue;
    const int x = static_cast<int>(std::lround(px(mx)));
    p.setPen(QPen(QColor(0xff, 0x7f, 0x0e), 0, Qt::DashLine));
    p.drawLine(x, area.top(), x, area.bottom());
    p.setPen(text);
    const QStaticText& t = d_->label(label, font());
    p.drawStaticText(QPointF(x + 3, area.top() + 2), t);
  }
  if (std::isfinite(d_->cursor_x) && d_->cursor_x >= d_->x0 && d_->cursor_x <= d_->x1) {
    const int x = static_cast<int>(std::lround(px(d_->cursor_x)));
    p.fillRect(QRect(x, area.top(), 1, area.height()), text);
  }
  p.restore();

  // legend, top right inside the plot area
  if (d_->legend_w < 0) {
    d_->legend_w = 0;
    for (const Series& s : d_->series) d_->legend_w = std::max(d_->legend_w, fm.horizontalAdvance(s.name));
  }
  const int lw = d_->legend_w;
  if (!d_->series.empty() && lw > 0) {
    const int row = fm.height() + 2;
    const QRect box(area.right() - lw - 34, area.top() + 4, lw + 28,
                    row * static_cast<int>(d_->series.size()) + 4);
    p.fillRect(box, base);
    p.setPen(QPen(grid, 1));
    p.drawRect(box);
    int y = box.top() + 2;
    for (const Series& s : d_->series) {
      p.fillRect(QRect(box.left() + 4, y + row / 2 - 2, 16, 4), s.color);
      p.setPen(text);
      const QStaticText& t = d_->label(s.name, font());
      p.drawStaticText(QPointF(box.left() + 24, y + (row - t.size().height()) / 2), t);
      y += row;
    }
  }
}

}  // namespace hydrocast::ui
