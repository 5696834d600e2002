// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/chart_render.hpp"

#include <QApplication>
#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QBuffer>
#include <QChart>
#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLocale>
#include <QLogValueAxis>
#include <QPaintDevice>
#include <QPainter>
#include <QScatterSeries>
#include <QSvgGenerator>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hydrocast::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Scene units per device unit when a chart is painted: tick labels of 7.5 pt on a PDF page are 15 px
/// in the chart's scene, a whole pixel size (Qt's text layout measures in whole pixels).
constexpr double kPaperScale = 2.0;

QString axis_title(const Axis& a) { return a.unit.isEmpty() ? a.label : a.label + " [" + a.unit + "]"; }

QColor colour_of(const Chart& c, std::size_t k) {
  const auto& pal = series_palette();
  return c.series[k].color.isValid() ? c.series[k].color : pal[k % pal.size()];
}

/// A font `px` high in the painter's units, whatever the device's resolution.
QFont font_px(const QPainter& p, double px, bool bold = false) {
  QFont f(QStringLiteral("DejaVu Sans"));
  const double dpi = p.device() ? p.device()->logicalDpiY() : 72.0;
  f.setPointSizeF(px * 72.0 / dpi);
  f.setBold(bold);
  return f;
}

/// Where the heat map puts its cells inside `frame`.
QRectF plot_area(const QRectF& frame, double f) {
  return QRectF(frame.left() + f * 8.0, frame.top() + f * 2.6, frame.width() - f * 9.0,
                frame.height() - f * 6.6);
}

void paint_heatmap(QPainter& p, const QRectF& frame, const Chart& c, double fpx) {
  p.setFont(font_px(p, fpx));
  const QFontMetricsF fm(p.font());
  const std::size_t nr = c.rows.size(), nc = c.categories.size();
  if (nr == 0 || nc == 0) return;
  // square-ish cells to the left, colour bar at the right
  const QRectF area = plot_area(frame, fpx);
  const double bar_w = fpx * 1.2, bar_gap = fpx * 6.5;
  const double cell = std::min((area.width() - bar_gap - bar_w - fpx * 3) / static_cast<double>(nc),
                               area.height() / static_cast<double>(nr));
  const QRectF grid(area.left(), area.top(), cell * static_cast<double>(nc), cell * static_cast<double>(nr));
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& r : c.cells)
    for (double v : r)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (hi <= lo) hi = lo + 1;
  for (std::size_t r = 0; r < nr; ++r)
    for (std::size_t k = 0; k < nc; ++k) {
      const double v = r < c.cells.size() && k < c.cells[r].size() ? c.cells[r][k] : kNaN;
      const QRectF rc(grid.left() + cell * static_cast<double>(k), grid.top() + cell * static_cast<double>(r),
                      cell, cell);
      p.setPen(QPen(Qt::white, 0.8));
      p.setBrush(std::isfinite(v) ? heat_color((v - lo) / (hi - lo)) : QColor(240, 240, 240));
      p.drawRect(rc);
      if (std::isfinite(v) && cell > fpx * 3.5) {
        const QColor bg = heat_color((v - lo) / (hi - lo));
        p.setPen(bg.lightnessF() < 0.55 ? Qt::white : Qt::black);
        const QString s = QString::number(v, 'g', 3);
        p.drawText(rc, Qt::AlignCenter, s);
      }
    }
  if (c.marked) {
    const QRectF rc(grid.left() + cell * c.marked->x(), grid.top() + cell * c.marked->y(), cell, cell);
    p.setPen(QPen(Qt::black, fpx * 0.25));
    p.setBrush(Qt::NoBrush);
    p.drawRect(rc.adjusted(1, 1, -1, -1));
  }
  p.setPen(Qt::black);
  for (std::size_t k = 0; k < nc; ++k) {
    const double x = grid.left() + cell * (static_cast<double>(k) + 0.5);
    p.drawText(
        QPointF(x - fm.horizontalAdvance(c.categories[k]) / 2, grid.bottom() + fpx * 0.4 + fm.ascent()),
        c.categories[k]);
  }
  for (std::size_t r = 0; r < nr; ++r) {
    const double y = grid.top() + cell * (static_cast<double>(r) + 0.5);
    p.drawText(QPointF(grid.left() - fpx * 0.6 - fm.horizontalAdvance(c.rows[r]), y + fm.ascent() / 2 - 1),
               c.rows[r]);
  }
  const QString xt = axis_title(c.x), yt = axis_title(c.y);
  p.drawText(QPointF(grid.center().x() - fm.horizontalAdvance(xt) / 2,
                     grid.bottom() + fpx * 1.0 + fm.height() * 1.9),
             xt);
  p.save();
  p.translate(grid.left() - fpx * 5.6, grid.center().y() + fm.horizontalAdvance(yt) / 2);
  p.rotate(-90);
  p.drawText(QPointF(0, 0), yt);
  p.restore();
  // colour bar
  const QRectF bar(grid.right() + fpx * 2, grid.top(), bar_w, grid.height());
  const int steps = 48;
  for (int i = 0; i < steps; ++i) {
    const double t0 = static_cast<double>(i) / steps;
    p.setPen(Qt::NoPen);
    p.setBrush(heat_color(t0 + 0.5 / steps));
    p.drawRect(QRectF(bar.left(), bar.bottom() - bar.height() * (t0 + 1.0 / steps), bar.width(),
                      bar.height() / steps + 0.3));
  }
  p.setPen(QPen(Qt::black, 0.6));
  p.setBrush(Qt::NoBrush);
  p.drawRect(bar);
  const std::vector<double> ticks = nice_ticks(lo, hi, 4);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  for (double v : ticks) {
    const double y = bar.bottom() - (v - lo) / (hi - lo) * bar.height();
    p.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + fpx * 0.4, y));
    p.drawText(QPointF(bar.right() + fpx * 0.6, y + fm.ascent() / 2 - 1), tick_label(v, step));
  }
  if (!c.cell_unit.isEmpty())
    p.drawText(QPointF(bar.left(), bar.bottom() + fpx * 0.5 + fm.ascent()), "[" + c.cell_unit + "]");
}
}  // namespace

void set_axis_range(QAbstractAxis* a, double lo, double hi) {
  if (!a || !(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return;
  if (auto* v = qobject_cast<QValueAxis*>(a)) {
    v->setRange(lo, hi);
    // about eight intervals along x, five up y (a plot is wider than it is tall)
    const auto t = nice_ticks(lo, hi, a->orientation() == Qt::Horizontal ? 8 : 5);
    if (t.size() >= 2) {
      v->setTickType(QValueAxis::TicksDynamic);
      v->setTickAnchor(t.front());
      v->setTickInterval(t[1] - t[0]);
      v->setLabelFormat(QStringLiteral("%.6g"));  // with a precision: Qt Charts localises only "%.Ng"
    }
  }
  if (auto* l = qobject_cast<QLogValueAxis*>(a)) l->setRange(lo, hi);
}

QtChart build_qchart(const Chart& c, const QFont& font, double scale) {
  QtChart out;
  auto* ch = new QChart;
  out.chart = ch;
  ch->setAnimationOptions(QChart::NoAnimation);
  ch->setTheme(QChart::ChartThemeLight);  // a chart is a figure: white paper in either theme
  ch->setDropShadowEnabled(false);        // a shadow would be a raster image on paper
  ch->setBackgroundRoundness(0);
  ch->setBackgroundPen(Qt::NoPen);
  ch->setBackgroundBrush(Qt::white);
  const int m = static_cast<int>(std::lround(4 * scale));
  ch->setMargins(QMargins(m, m, m, m));
  ch->setTitle(c.title);
  // tick labels in the user's number format (a decimal comma in German), without group separators
  QLocale loc;
  loc.setNumberOptions(QLocale::OmitGroupSeparator);
  ch->setLocale(loc);
  ch->setLocalizeNumbers(true);
  QFont title = font;
  title.setBold(true);
  if (title.pixelSize() > 0)
    title.setPixelSize(static_cast<int>(std::lround(title.pixelSize() * 1.15)));
  else
    title.setPointSizeF(title.pointSizeF() * 1.15);
  ch->setTitleFont(title);
  ch->legend()->setAlignment(Qt::AlignBottom);
  ch->legend()->setFont(font);
  ch->legend()->setVisible(c.series.size() > 1 || c.kind == Chart::Kind::bars ||
                           (!c.series.empty() && !c.series[0].name.isEmpty()));

  auto make_log = [] {
    auto* l = new QLogValueAxis;
    l->setLabelFormat(QStringLiteral("%.6g"));  // with a precision: Qt Charts localises only "%.Ng"
    l->setMinorTickCount(-1);
    return l;
  };
  QAbstractAxis* ax = nullptr;
  QAbstractAxis* ay = nullptr;
  if (c.kind == Chart::Kind::bars) {
    auto* cats = new QBarCategoryAxis;
    for (const QString& s : c.categories) cats->append(s);
    ax = cats;
  } else if (c.x.log) {
    ax = make_log();
  } else {
    ax = new QValueAxis;
  }
  ay = c.y.log ? static_cast<QAbstractAxis*>(make_log()) : new QValueAxis;
  ch->addAxis(ax, Qt::AlignBottom);
  ch->addAxis(ay, Qt::AlignLeft);
  for (QAbstractAxis* a : {ax, ay}) {
    // after addAxis: the theme sets its own fonts and pens when an axis is added
    a->setLabelsFont(font);
    a->setTitleFont(font);
    a->setLinePen(QPen(QColor(130, 130, 130), scale));
    a->setGridLinePen(QPen(QColor(225, 225, 225), scale));
    a->setLabelsColor(Qt::black);
    a->setTitleBrush(Qt::black);
  }
  ax->setTitleText(axis_title(c.x));
  ay->setTitleText(axis_title(c.y));

  if (c.kind == Chart::Kind::bars) {
    auto* bars = new QBarSeries;
    for (std::size_t k = 0; k < c.series.size(); ++k) {
      const auto& s = c.series[k];
      auto* set = new QBarSet(s.name);
      std::vector<double> v(c.categories.size(), 0.0);
      for (const QPointF& p : s.points) {
        const auto i = static_cast<std::size_t>(std::lround(p.x()));
        if (i < v.size() && std::isfinite(p.y())) v[i] = p.y();
      }
      for (double y : v) set->append(y);
      set->setColor(colour_of(c, k));
      set->setBorderColor(set->color());
      bars->append(set);
    }
    ch->addSeries(bars);
    bars->attachAxis(ax);
    bars->attachAxis(ay);
    out.parts.assign(c.series.size(), {bars});
  } else {
    for (std::size_t k = 0; k < c.series.size(); ++k) {
      const auto& s = c.series[k];
      const QColor col = colour_of(c, k);
      std::vector<QAbstractSeries*> group;
      QXYSeries* cur = nullptr;
      auto begin_part = [&] {
        if (s.style == Series::Style::points) {
          auto* sc = new QScatterSeries;
          sc->setMarkerSize(6.0 * scale);
          sc->setBorderColor(col);
          cur = sc;
        } else {
          cur = new QLineSeries;
          cur->setPen(QPen(col, 1.6 * s.width * scale));
          cur->setPointsVisible(s.style == Series::Style::line_points);
        }
        cur->setColor(col);
        cur->setName(s.name);
        group.push_back(cur);
      };
      for (const QPointF& p : s.points) {
        const bool ok = std::isfinite(p.x()) && std::isfinite(p.y()) && (!c.x.log || p.x() > 0) &&
                        (!c.y.log || p.y() > 0);
        if (!ok) {
          cur = nullptr;  // a gap: the line goes on in a new part
          continue;
        }
        if (!cur) begin_part();
        cur->append(p);
      }
      if (group.empty()) begin_part();
      for (auto* g : group) {
        ch->addSeries(g);
        g->attachAxis(ax);
        g->attachAxis(ay);
      }
      out.parts.push_back(group);
    }
  }
  const auto rx = axis_range(c, true), ry = axis_range(c, false);
  if (c.kind != Chart::Kind::bars) set_axis_range(ax, rx.lo, rx.hi);
  set_axis_range(ay, ry.lo, ry.hi);
  // one legend entry per chart series: the parts after the first have none
  for (const auto& group : out.parts)
    for (std::size_t j = 1; j < group.size(); ++j)
      for (auto* mk : ch->legend()->markers(group[j])) mk->setVisible(false);
  return out;
}

void fit_axis_titles(QChart* ch, const QFont& font) {
  const auto axes = ch->axes();
  for (QAbstractAxis* a : axes) a->setTitleFont(font);
  if (ch->layout()) ch->layout()->activate();
  for (int shrink = 0; shrink < 4; ++shrink) {
    bool cut = false;
    for (QAbstractAxis* a : axes) {
      const QRectF plot = ch->plotArea();
      const double room = a->orientation() == Qt::Vertical ? plot.height() : plot.width();
      if (QFontMetricsF(a->titleFont()).horizontalAdvance(a->titleText()) <= room) continue;
      QFont tf = a->titleFont();
      if (tf.pixelSize() > 0)
        tf.setPixelSize(std::max(1, static_cast<int>(std::lround(tf.pixelSize() * 0.9))));
      else
        tf.setPointSizeF(tf.pointSizeF() * 0.9);
      a->setTitleFont(tf);
      cut = true;
    }
    if (!cut) break;
    if (ch->layout()) ch->layout()->activate();
  }
}

QRectF paint(QPainter& p, const QRectF& frame, const Chart& c, double fpx) {
  if (c.kind == Chart::Kind::heatmap) {
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setRenderHint(QPainter::TextAntialiasing, true);
    p.setFont(font_px(p, fpx * 1.15, true));
    p.setPen(Qt::black);
    const QFontMetricsF fm(p.font());
    p.drawText(QPointF(frame.left() + fpx * 0.5, frame.top() + fm.ascent() + fpx * 0.2), c.title);
    paint_heatmap(p, frame, c, fpx);
    p.restore();
    return plot_area(frame, fpx);
  }
  if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
    throw std::logic_error("drawing a chart needs a QApplication (Qt Charts)");
  const double s = kPaperScale;
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setPixelSize(std::max(1, static_cast<int>(std::lround(fpx * s))));
  QtChart q = build_qchart(c, f, s);
  QGraphicsScene scene;
  scene.addItem(q.chart);  // the scene deletes it
  const QRectF src(0, 0, frame.width() * s, frame.height() * s);
  scene.setSceneRect(src);
  q.chart->setGeometry(src);
  fit_axis_titles(q.chart, f);
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setRenderHint(QPainter::TextAntialiasing, true);
  scene.render(&p, frame, src, Qt::IgnoreAspectRatio);
  p.restore();
  const QRectF plot = q.chart->plotArea();
  return {frame.left() + plot.left() / s, frame.top() + plot.top() / s, plot.width() / s, plot.height() / s};
}

QByteArray to_svg(const Chart& c, int width, int height) {
  QBuffer buf;
  buf.open(QIODevice::WriteOnly);
  QSvgGenerator gen;
  gen.setOutputDevice(&buf);
  gen.setSize(QSize(width, height));
  gen.setViewBox(QRect(0, 0, width, height));
  gen.setResolution(72);
  gen.setTitle(c.title.toHtmlEscaped());  // QSvgGenerator writes the title as it is
  gen.setDescription(QStringLiteral("HydroCast chart"));
  {
    QPainter p(&gen);
    p.fillRect(QRectF(0, 0, width, height), Qt::white);
    paint(p, QRectF(0, 0, width, height), c, 11.0);
  }
  return buf.data();
}

QImage to_image(const Chart& c, int width, int height) {
  QImage img(width, height, QImage::Format_RGB32);
  img.setDotsPerMeterX(2835);  // 72 dpi: font sizes in px equal points
  img.setDotsPerMeterY(2835);
  img.fill(Qt::white);
  QPainter p(&img);
  paint(p, QRectF(0, 0, width, height), c, 11.0);
  return img;
}

}  // namespace hydrocast::report
