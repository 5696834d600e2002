// SPDX-License-Identifier: GPL-3.0-or-later
#include "plot/chart_view.hpp"

#include "report/chart_render.hpp"

#include <QApplication>
#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QClipboard>
#include <QContextMenuEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLegend>
#include <QLegendMarker>
#include <QLocale>
#include <QLogValueAxis>
#include <QMenu>
#include <QMessageBox>
#include <QPainter>
#include <QRubberBand>
#include <QSvgGenerator>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

namespace hydrocast::ui {

namespace {

constexpr double kWheelIn = 0.8;  // one wheel notch towards the user: 80 % of the range
constexpr int kMinBand = 4;       // px: a smaller drag is a click, not a zoom

QString number(double v) { return QLocale().toString(v, 'g', 5); }

/// The factor from a report unit to the displayed one, and the displayed unit's symbol.
std::pair<double, QString> display_unit(const QString& unit, const Units& u) {
  if (unit == QLatin1String("MPa")) return {u.scale(Quantity::pressure) * 1e6, u.symbol(Quantity::pressure)};
  return {1.0, unit};
}

/// The chart in displayed units: points and fixed ranges scaled, unit symbols replaced.
report::Chart in_units(report::Chart c, const Units& u) {
  const auto [fx, sx] = display_unit(c.x.unit, u);
  const auto [fy, sy] = display_unit(c.y.unit, u);
  c.x.unit = sx;
  c.y.unit = sy;
  const bool bars = c.kind == report::Chart::Kind::bars;
  auto scale = [](std::optional<double>& v, double f) {
    if (v) *v *= f;
  };
  if (!bars) scale(c.x.lo, fx), scale(c.x.hi, fx);
  scale(c.y.lo, fy), scale(c.y.hi, fy);
  for (auto& s : c.series)
    for (auto& p : s.points) p = QPointF(bars ? p.x() : p.x() * fx, p.y() * fy);
  return c;
}

bool is_log(const QAbstractAxis* a) { return qobject_cast<const QLogValueAxis*>(a) != nullptr; }

std::pair<double, double> range_of(const QAbstractAxis* a) {
  if (const auto* v = qobject_cast<const QValueAxis*>(a)) return {v->min(), v->max()};
  if (const auto* l = qobject_cast<const QLogValueAxis*>(a)) return {l->min(), l->max()};
  if (const auto* b = qobject_cast<const QBarCategoryAxis*>(a)) return {-0.5, b->count() - 0.5};
  return {0.0, 1.0};
}

/// Position t in [0, 1] of v on an axis from lo to hi, and back.
double to_t(double v, double lo, double hi, bool log) {
  return log ? (std::log(v) - std::log(lo)) / (std::log(hi) - std::log(lo)) : (v - lo) / (hi - lo);
}
double from_t(double t, double lo, double hi, bool log) {
  return log ? std::exp(std::log(lo) + t * (std::log(hi) - std::log(lo))) : lo + t * (hi - lo);
}

QAbstractAxis* axis(const QChart* c, Qt::Orientation o) {
  const auto list = c->axes(o);
  return list.isEmpty() ? nullptr : list.first();
}

/// The report chart's own painter, for the heat map.
class PaintedChart : public QWidget {
 public:
  explicit PaintedChart(QWidget* parent) : QWidget(parent) {}
  report::Chart chart;

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), Qt::white);  // a chart is a figure: white paper in either theme
    const double font_px = std::max(9.0, QFontInfo(font()).pixelSize() * 0.9);
    report::paint(p, QRectF(rect()).adjusted(2, 2, -2, -2), chart, font_px);
  }
};

}  // namespace

/// The Qt Charts view with HydroCast's mouse and keys (see chart_view.hpp).
class PlotView : public QChartView {
 public:
  PlotView(QChart* chart, ChartView* owner) : QChartView(chart, owner), owner_(owner) {
    setRenderHint(QPainter::Antialiasing);
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setRubberBand(QChartView::NoRubberBand);  // our own: a click must not zoom, bars zoom in y only
    band_ = new QRubberBand(QRubberBand::Rectangle, viewport());
  }

 protected:
  void wheelEvent(QWheelEvent* e) override {
    if (owner_->wheel_needs_focus_ && !hasFocus() && !(e->modifiers() & Qt::ControlModifier)) {
      e->ignore();  // the page scrolls
      return;
    }
    const int steps = e->angleDelta().y() / 120;
    if (steps == 0) return;
    owner_->zoomAbout(owner_->valueAt(e->position()), std::pow(kWheelIn, steps));
    e->accept();
  }
  bool onPlot(QPointF pos) const {
    return chart()->mapToScene(chart()->plotArea()).boundingRect().contains(mapToScene(pos.toPoint()));
  }
  void mousePressEvent(QMouseEvent* e) override {
    setFocus();
    if (!onPlot(e->position())) {
      QChartView::mousePressEvent(e);  // the legend and the axes get their clicks
      return;
    }
    if (e->button() == Qt::MiddleButton ||
        (e->button() == Qt::LeftButton && (e->modifiers() & Qt::ControlModifier))) {
      panning_ = true;
      last_ = e->position();
      setCursor(Qt::ClosedHandCursor);
    } else if (e->button() == Qt::LeftButton) {
      origin_ = e->position().toPoint();
      band_->setGeometry(QRect(origin_, QSize()));
      band_->show();
    }
    e->accept();
  }
  void mouseMoveEvent(QMouseEvent* e) override {
    if (panning_) {
      owner_->panFrom(last_, e->position());
      last_ = e->position();
    } else if (band_->isVisible()) {
      band_->setGeometry(QRect(origin_, e->position().toPoint()).normalized());
    }
    owner_->updateCursor(e->position(), true);
    e->accept();
  }
  void mouseReleaseEvent(QMouseEvent* e) override {
    if (!panning_ && !band_->isVisible()) {
      QChartView::mouseReleaseEvent(e);
      return;
    }
    if (panning_) {
      panning_ = false;
      unsetCursor();
    } else if (band_->isVisible() && e->button() == Qt::LeftButton) {
      band_->hide();
      const QPointF o(origin_), q = e->position();
      if (std::abs(q.x() - o.x()) >= kMinBand && std::abs(q.y() - o.y()) >= kMinBand) {
        const QPointF a = owner_->valueAt({std::min(o.x(), q.x()), std::max(o.y(), q.y())}),
                      b = owner_->valueAt({std::max(o.x(), q.x()), std::min(o.y(), q.y())});
        ChartView::Ranges n = owner_->ranges();
        if (owner_->shown_.kind != report::Chart::Kind::bars) n.x_lo = a.x(), n.x_hi = b.x();
        n.y_lo = a.y(), n.y_hi = b.y();
        owner_->setRanges(n);
      }
    }
    e->accept();
  }
  void mouseDoubleClickEvent(QMouseEvent* e) override {
    band_->hide();
    owner_->resetZoom();
    e->accept();
  }
  void keyPressEvent(QKeyEvent* e) override {
    const QRectF plot = chart()->plotArea();
    switch (e->key()) {
      case Qt::Key_Home:
        owner_->resetZoom();
        break;
      case Qt::Key_Plus:
      case Qt::Key_Equal:
        owner_->zoomAbout(owner_->valueAt(plot.center()), kWheelIn);
        break;
      case Qt::Key_Minus:
        owner_->zoomAbout(owner_->valueAt(plot.center()), 1.0 / kWheelIn);
        break;
      case Qt::Key_Left:
        owner_->pan({plot.width() * 0.1, 0});
        break;
      case Qt::Key_Right:
        owner_->pan({-plot.width() * 0.1, 0});
        break;
      case Qt::Key_Up:
        owner_->pan({0, plot.height() * 0.1});
        break;
      case Qt::Key_Down:
        owner_->pan({0, -plot.height() * 0.1});
        break;
      default:
        QChartView::keyPressEvent(e);
        return;
    }
    e->accept();
  }
  void resizeEvent(QResizeEvent* e) override {
    QChartView::resizeEvent(e);
    report::fit_axis_titles(chart(), owner_->font());
  }
  void leaveEvent(QEvent* e) override {
    owner_->updateCursor({}, false);
    QChartView::leaveEvent(e);
  }
  void contextMenuEvent(QContextMenuEvent* e) override {
    QMenu* m = owner_->makeMenu(this);
    m->setAttribute(Qt::WA_DeleteOnClose);
    m->popup(e->globalPos());
    e->accept();
  }
  void drawForeground(QPainter* p, const QRectF& rect) override {
    QChartView::drawForeground(p, rect);
    if (!owner_->cursor_on_ || owner_->readout_.isEmpty()) return;
    const QRectF plot = chart()->mapToScene(chart()->plotArea()).boundingRect();
    const double x = mapToScene(owner_->positionOf({owner_->cursor_x_, 0}).toPoint()).x();
    p->save();
    p->setPen(QPen(QColor(0x55, 0x55, 0x55), 0, Qt::DashLine));
    p->drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    const QFontMetricsF fm(font());
    const QStringList lines = owner_->readout_.split('\n');
    double w = 0;
    for (const QString& l : lines) w = std::max(w, fm.horizontalAdvance(l));
    const double h = fm.height() * lines.size() + 6;
    // the box on the side of the line with room for it
    const double left = x + 8 + w + 8 < plot.right() ? x + 8 : x - 8 - w - 8;
    const QRectF box(left, plot.top() + 4, w + 8, h);
    p->setPen(QColor(0x88, 0x88, 0x88));
    p->setBrush(QColor(255, 255, 255, 225));
    p->drawRect(box);
    p->setPen(Qt::black);
    for (int i = 0; i < lines.size(); ++i)
      p->drawText(QPointF(box.left() + 4, box.top() + 3 + fm.ascent() + fm.height() * i), lines[i]);
    p->restore();
  }

 private:
  ChartView* owner_;
  QRubberBand* band_;
  QPoint origin_;
  QPointF last_;
  bool panning_ = false;
};

ChartView::ChartView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(260, 160);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  auto* l = new QVBoxLayout(this);
  l->setContentsMargins(0, 0, 0, 0);
  rebuild();
}

ChartView::~ChartView() = default;

QColor ChartView::colour_of(std::size_t k) const {
  const auto& pal = report::series_palette();
  return shown_.series[k].color.isValid() ? shown_.series[k].color : pal[k % pal.size()];
}

QChart* ChartView::qchart() const { return view_ ? view_->chart() : nullptr; }

void ChartView::setChart(report::Chart chart) {
  chart_ = std::move(chart);
  rebuild();
}

void ChartView::setUnits(const Units& u) {
  units_ = u;
  rebuild();
}

void ChartView::setAspect(double a) {
  aspect_ = std::clamp(a, 0.2, 1.5);
  updateGeometry();
}

QSize ChartView::sizeHint() const { return {560, heightForWidth(560)}; }
int ChartView::heightForWidth(int w) const { return std::max(160, static_cast<int>(w * aspect_)); }

void ChartView::rebuild() {
  shown_ = in_units(chart_, units_);
  parts_.clear();
  hidden_.assign(shown_.series.size(), false);
  sorted_.clear();
  for (const auto& s : shown_.series)
    sorted_.push_back(std::is_sorted(s.points.begin(), s.points.end(),
                                     [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); }));
  readout_.clear();
  cursor_on_ = false;
  if (shown_.kind == report::Chart::Kind::heatmap) {
    if (view_) view_->deleteLater();
    view_ = nullptr;
    if (!painted_) {
      painted_ = new PaintedChart(this);
      layout()->addWidget(painted_);
    }
    static_cast<PaintedChart*>(painted_)->chart = shown_;
    painted_->update();
    return;
  }
  if (painted_) painted_->deleteLater();
  painted_ = nullptr;

  report::QtChart built = report::build_qchart(shown_, font());
  QChart* c = built.chart;
  parts_ = std::move(built.parts);

  // a click on a legend entry hides or shows its series
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const auto markers = c->legend()->markers(parts_[k].front());
    const QString name = shown_.series[k].name;
    for (auto* m : markers) {
      if (shown_.kind == report::Chart::Kind::bars && m->label() != name) continue;
      connect(m, &QLegendMarker::clicked, this, [this, name, k] { setSeriesVisible(name, hidden_[k]); });
    }
  }

  if (view_) {
    QChart* old = view_->chart();
    view_->setChart(c);
    delete old;
  } else {
    view_ = new PlotView(c, this);
    layout()->addWidget(view_);
  }
  home_ = ranges();
  emit rangesChanged();
}

ChartView::Ranges ChartView::ranges() const {
  Ranges r;
  if (!view_) return r;
  std::tie(r.x_lo, r.x_hi) = range_of(axis(view_->chart(), Qt::Horizontal));
  std::tie(r.y_lo, r.y_hi) = range_of(axis(view_->chart(), Qt::Vertical));
  return r;
}

void ChartView::setRanges(const Ranges& r) {
  if (!view_) return;
  QChart* c = view_->chart();
  if (shown_.kind != report::Chart::Kind::bars)
    report::set_axis_range(axis(c, Qt::Horizontal), r.x_lo, r.x_hi);
  report::set_axis_range(axis(c, Qt::Vertical), r.y_lo, r.y_hi);
  if (cursor_on_) readout_ = readoutAt(cursor_x_);
  view_->viewport()->update();
  emit rangesChanged();
}

void ChartView::resetZoom() { setRanges(home_); }

void ChartView::showX(double lo, double hi) {
  if (!view_ || shown_.kind != report::Chart::Kind::xy || !(hi > lo)) return;
  double ylo = INFINITY, yhi = -INFINITY;
  for (std::size_t k = 0; k < shown_.series.size(); ++k) {
    if (k < hidden_.size() && hidden_[k]) continue;
    for (const QPointF& p : shown_.series[k].points)
      if (p.x() >= lo && p.x() <= hi && std::isfinite(p.y()))
        ylo = std::min(ylo, p.y()), yhi = std::max(yhi, p.y());
  }
  Ranges r = ranges();
  r.x_lo = lo, r.x_hi = hi;
  if (ylo <= yhi) {
    const bool log = is_log(axis(view_->chart(), Qt::Vertical));
    if (log) {
      r.y_lo = ylo / 1.1, r.y_hi = yhi * 1.1;
    } else {
      const double pad = yhi > ylo ? 0.05 * (yhi - ylo) : std::max(1e-9, 0.05 * std::abs(ylo));
      r.y_lo = ylo - pad, r.y_hi = yhi + pad;
    }
  }
  setRanges(r);
}

void ChartView::zoomAbout(QPointF v, double f) {
  if (!view_ || !(f > 0)) return;
  const QChart* c = view_->chart();
  Ranges r = ranges();
  auto zoom = [f](double& lo, double& hi, double at, bool log) {
    const double t = std::clamp(to_t(at, lo, hi, log), 0.0, 1.0);
    if (log) {
      const double a = std::log(lo), b = std::log(hi), m = a + t * (b - a);
      lo = std::exp(m - (m - a) * f), hi = std::exp(m + (b - m) * f);
    } else {
      const double m = lo + t * (hi - lo);
      lo = m - (m - lo) * f, hi = m + (hi - m) * f;
    }
  };
  const bool lx = is_log(axis(c, Qt::Horizontal)), ly = is_log(axis(c, Qt::Vertical));
  const QPointF at = positionOf(v);
  if (shown_.kind != report::Chart::Kind::bars) zoom(r.x_lo, r.x_hi, v.x(), lx);
  zoom(r.y_lo, r.y_hi, v.y(), ly);
  setRanges(r);
  pin(v, at);
}

void ChartView::pin(QPointF v, QPointF at) {
  // new tick labels can move the plot area by a few pixels: shift the ranges so that `v` is under `at`
  const QChart* c = view_->chart();
  const bool lx = is_log(axis(c, Qt::Horizontal)), ly = is_log(axis(c, Qt::Vertical));
  auto shift = [](double& lo, double& hi, double want, double got, bool log) {
    if (log) {
      const double f = want / got;
      lo *= f, hi *= f;
    } else {
      lo += want - got, hi += want - got;
    }
  };
  for (int i = 0; i < 3; ++i) {
    const QPointF now = valueAt(at);
    if (now == v) return;  // in place: no further re-layout
    Ranges s = ranges();
    if (shown_.kind != report::Chart::Kind::bars) shift(s.x_lo, s.x_hi, v.x(), now.x(), lx);
    shift(s.y_lo, s.y_hi, v.y(), now.y(), ly);
    setRanges(s);
  }
}

void ChartView::panFrom(QPointF from, QPointF to) {
  if (!view_) return;
  const QPointF grabbed = valueAt(from);
  pan(to - from);
  pin(grabbed, to);
}

void ChartView::pan(QPointF px) {
  if (!view_) return;
  const QChart* c = view_->chart();
  const QRectF plot = c->plotArea();
  if (plot.width() <= 0 || plot.height() <= 0) return;
  Ranges r = ranges();
  auto shift = [](double& lo, double& hi, double dt, bool log) {
    const double a = to_t(lo, lo, hi, log) - dt, b = to_t(hi, lo, hi, log) - dt;
    const double nlo = from_t(a, lo, hi, log), nhi = from_t(b, lo, hi, log);
    lo = nlo, hi = nhi;
  };
  // dragging right moves the data right: the range goes left
  if (shown_.kind != report::Chart::Kind::bars)
    shift(r.x_lo, r.x_hi, px.x() / plot.width(), is_log(axis(c, Qt::Horizontal)));
  shift(r.y_lo, r.y_hi, -px.y() / plot.height(), is_log(axis(c, Qt::Vertical)));
  setRanges(r);
}

QPointF ChartView::valueAt(QPointF pos) const {
  if (!view_) return {};
  const QChart* c = view_->chart();
  const QRectF plot = c->mapToScene(c->plotArea()).boundingRect();
  const QPointF s = view_->transform().inverted().map(pos) + view_->mapToScene(QPoint(0, 0));
  const Ranges r = ranges();
  const double tx = (s.x() - plot.left()) / plot.width(), ty = (plot.bottom() - s.y()) / plot.height();
  return {from_t(tx, r.x_lo, r.x_hi, is_log(axis(c, Qt::Horizontal))),
          from_t(ty, r.y_lo, r.y_hi, is_log(axis(c, Qt::Vertical)))};
}

QPointF ChartView::positionOf(QPointF v) const {
  if (!view_) return {};
  const QChart* c = view_->chart();
  const QRectF plot = c->mapToScene(c->plotArea()).boundingRect();
  const Ranges r = ranges();
  const double tx = to_t(v.x(), r.x_lo, r.x_hi, is_log(axis(c, Qt::Horizontal))),
               ty = to_t(v.y(), r.y_lo, r.y_hi, is_log(axis(c, Qt::Vertical)));
  return view_->transform().map(QPointF(plot.left() + tx * plot.width(), plot.bottom() - ty * plot.height()) -
                                view_->mapToScene(QPoint(0, 0)));
}

QString ChartView::readoutAt(double x) const {
  QStringList lines;
  const QString yu = shown_.y.unit.isEmpty() ? QString() : QStringLiteral(" ") + shown_.y.unit;
  if (shown_.kind == report::Chart::Kind::bars) {
    const long i = std::lround(x);
    if (i < 0 || i >= static_cast<long>(shown_.categories.size())) return {};
    lines << shown_.categories[static_cast<std::size_t>(i)];
    for (std::size_t k = 0; k < shown_.series.size(); ++k) {
      if (k < hidden_.size() && hidden_[k]) continue;
      for (const QPointF& p : shown_.series[k].points)
        if (std::lround(p.x()) == i)
          lines << shown_.series[k].name + QStringLiteral(": ") + number(p.y()) + yu;
    }
    return lines.join('\n');
  }
  const QString xu = shown_.x.unit.isEmpty() ? QString() : QStringLiteral(" ") + shown_.x.unit;
  lines << shown_.x.label + QStringLiteral(" = ") + number(x) + xu;
  for (std::size_t k = 0; k < shown_.series.size(); ++k) {
    if (k < hidden_.size() && hidden_[k]) continue;
    const auto& pts = shown_.series[k].points;
    if (pts.empty()) continue;
    double y = NAN;
    if (sorted_[k] && shown_.series[k].style != report::Series::Style::points) {
      // on a line: interpolated between the neighbours (none across a gap or outside the data)
      const auto it =
          std::lower_bound(pts.begin(), pts.end(), x, [](const QPointF& p, double v) { return p.x() < v; });
      if (it != pts.end() && it->x() == x) {
        y = it->y();
      } else if (it != pts.begin() && it != pts.end()) {
        const QPointF a = *(it - 1), b = *it;
        y = a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
      }
    } else {
      // points: the one nearest in x
      double best = INFINITY;
      for (const QPointF& p : pts)
        if (std::isfinite(p.y()) && std::abs(p.x() - x) < best) best = std::abs(p.x() - x), y = p.y();
    }
    if (std::isfinite(y)) lines << shown_.series[k].name + QStringLiteral(": ") + number(y) + yu;
  }
  return lines.join('\n');
}

void ChartView::updateCursor(QPointF pos, bool inside) {
  bool on = false;
  if (inside && view_) {
    const QChart* c = view_->chart();
    const QRectF plot = c->mapToScene(c->plotArea()).boundingRect();
    on = plot.contains(view_->mapToScene(pos.toPoint()));
  }
  cursor_on_ = on;
  if (on) {
    cursor_x_ = valueAt(pos).x();
    readout_ = readoutAt(cursor_x_);
  } else {
    readout_.clear();
  }
  if (view_) view_->viewport()->update();
}

QAbstractSeries* ChartView::seriesNamed(const QString& name) const {
  for (std::size_t k = 0; k < shown_.series.size() && k < parts_.size(); ++k)
    if (shown_.series[k].name == name) return parts_[k].front();
  return nullptr;
}

bool ChartView::seriesVisible(const QString& name) const {
  for (std::size_t k = 0; k < shown_.series.size() && k < hidden_.size(); ++k)
    if (shown_.series[k].name == name) return !hidden_[k];
  return false;
}

void ChartView::setSeriesVisible(const QString& name, bool visible) {
  if (!view_) return;
  QChart* c = view_->chart();
  for (std::size_t k = 0; k < shown_.series.size() && k < parts_.size(); ++k) {
    if (shown_.series[k].name != name) continue;
    hidden_[k] = !visible;
    if (shown_.kind == report::Chart::Kind::bars) {
      // a bar set cannot be hidden alone: it is drawn clear, and left out of the read-out
      auto* bars = static_cast<QBarSeries*>(parts_[k].front());
      QBarSet* set = bars->barSets().value(static_cast<int>(k));
      const QColor col = colour_of(k);
      if (set) {
        set->setColor(visible ? col : QColor(Qt::transparent));
        set->setBorderColor(visible ? col : QColor(Qt::transparent));
      }
      for (auto* m : c->legend()->markers(bars))
        if (m->label() == name) m->setLabelBrush(visible ? QBrush(Qt::black) : QBrush(Qt::gray));
    } else {
      for (auto* s : parts_[k]) s->setVisible(visible);
      // a hidden series keeps its legend entry, greyed, to be clicked again
      for (auto* m : c->legend()->markers(parts_[k].front())) {
        m->setVisible(true);
        m->setLabelBrush(visible ? QBrush(Qt::black) : QBrush(Qt::gray));
      }
      for (std::size_t j = 1; j < parts_[k].size(); ++j)
        for (auto* m : c->legend()->markers(parts_[k][j])) m->setVisible(false);
    }
  }
  if (cursor_on_) readout_ = readoutAt(cursor_x_);
  view_->viewport()->update();
}

QImage ChartView::image() const {
  if (!view_) {
    QImage img(size(), QImage::Format_ARGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    report::paint(p, QRectF(img.rect()).adjusted(2, 2, -2, -2), shown_,
                  std::max(9.0, QFontInfo(font()).pixelSize() * 0.9));
    return img;
  }
  const QSize sz = view_->viewport()->size();
  QImage img(sz, QImage::Format_ARGB32);
  img.fill(Qt::white);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing);
  view_->scene()->render(&p, QRectF(img.rect()), view_->mapToScene(view_->viewport()->rect()).boundingRect());
  return img;
}

bool ChartView::save(const QString& path, QString* error) const {
  const QString ext = QFileInfo(path).suffix().toLower();
  if (ext == QLatin1String("svg")) {
    QSvgGenerator gen;
    gen.setFileName(path);
    const QSize sz = view_ ? view_->viewport()->size() : size();
    gen.setSize(sz);
    gen.setViewBox(QRect(QPoint(0, 0), sz));
    gen.setResolution(72);                       // one SVG user unit per pixel, as the report's charts
    gen.setTitle(shown_.title.toHtmlEscaped());  // QSvgGenerator writes the title as it is
    gen.setDescription(QStringLiteral("HydroCast chart"));
    QPainter p;
    if (!p.begin(&gen)) {
      if (error) *error = tr("Cannot write %1").arg(path);
      return false;
    }
    p.fillRect(QRect(QPoint(0, 0), sz), Qt::white);
    if (view_)
      view_->scene()->render(&p, QRectF(QPoint(0, 0), sz),
                             view_->mapToScene(view_->viewport()->rect()).boundingRect());
    else
      report::paint(p, QRectF(QPoint(0, 0), sz).adjusted(2, 2, -2, -2), shown_, 9.0);
    return p.end();
  }
  if (ext != QLatin1String("png")) {
    if (error) *error = tr("Save as .png or .svg: %1").arg(path);
    return false;
  }
  if (!image().save(path, "PNG")) {
    if (error) *error = tr("Cannot write %1").arg(path);
    return false;
  }
  return true;
}

void ChartView::copyToClipboard() const { QApplication::clipboard()->setImage(image()); }

QMenu* ChartView::makeMenu(QWidget* parent) {
  auto* m = new QMenu(parent);
  m->addAction(tr("Copy chart"), this, &ChartView::copyToClipboard);
  auto save_as = [this](const QString& filter, const QString& ext) {
    QString f = QFileDialog::getSaveFileName(
        this, tr("Save chart"), (chart_.id.isEmpty() ? QStringLiteral("chart") : chart_.id) + ext, filter);
    if (f.isEmpty()) return;
    if (QFileInfo(f).suffix().isEmpty()) f += ext;
    QString err;
    if (!save(f, &err)) QMessageBox::warning(this, tr("Save chart"), err);
  };
  m->addAction(tr("Save as PNG\u2026"), this,
               [save_as] { save_as(tr("PNG image (*.png)"), QStringLiteral(".png")); });
  m->addAction(tr("Save as SVG\u2026"), this,
               [save_as] { save_as(tr("SVG drawing (*.svg)"), QStringLiteral(".svg")); });
  m->addSeparator();
  m->addAction(tr("Reset zoom (Home)"), this, &ChartView::resetZoom)->setEnabled(view_ != nullptr);
  return m;
}

}  // namespace hydrocast::ui
