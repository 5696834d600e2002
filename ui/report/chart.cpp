// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/chart.hpp"

#include <QBuffer>
#include <QFontMetricsF>
#include <QPaintDevice>
#include <QPainter>
#include <QPainterPath>
#include <QSvgGenerator>
#include <algorithm>
#include <cmath>
#include <limits>

namespace hydrocast::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

QFont font_px(const QPainter& p, double px, bool bold = false) {
  QFont f(QStringLiteral("DejaVu Sans"));
  const double dpi = p.device() ? p.device()->logicalDpiY() : 72.0;
  f.setPointSizeF(px * 72.0 / dpi);
  f.setBold(bold);
  return f;
}

QString axis_title(const Axis& a) { return a.unit.isEmpty() ? a.label : a.label + " [" + a.unit + "]"; }

// position of value v in [0, 1] along an axis
double frac(double v, const Range& r, bool log) {
  if (log) return (std::log10(v) - std::log10(r.lo)) / (std::log10(r.hi) - std::log10(r.lo));
  return (v - r.lo) / (r.hi - r.lo);
}

void data_extent(const Chart& c, bool x_axis, double& lo, double& hi) {
  lo = INFINITY;
  hi = -INFINITY;
  const bool log = x_axis ? c.x.log : c.y.log;
  for (const Series& s : c.series)
    for (const QPointF& q : s.points) {
      const double v = x_axis ? q.x() : q.y();
      if (!std::isfinite(v) || (log && v <= 0)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
}

const std::vector<QColor>& palette() {
  static const std::vector<QColor> p = {
      QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c), QColor(0xff, 0x7f, 0x0e),
      QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b), QColor(0xe3, 0x77, 0xc2), QColor(0x17, 0xbe, 0xcf)};
  return p;
}

QColor color_of(const Chart& c, std::size_t k) {
  if (c.series[k].color.isValid()) return c.series[k].color;
  return palette()[k % palette().size()];
}

void draw_legend(QPainter& p, const QRectF& plot, const Chart& c, double fpx) {
  if (c.series.size() < 2 && c.kind != Chart::Kind::bars) {
    if (c.series.empty() || c.series[0].name.isEmpty()) return;
  }
  p.setFont(font_px(p, fpx));
  const QFontMetricsF fm(p.font());
  double w = 0;
  for (const Series& s : c.series) w = std::max(w, fm.horizontalAdvance(s.name));
  const double line = fm.height() * 1.15, swatch = fpx * 1.8;
  const double bw = w + swatch + fpx * 1.6, bh = line * static_cast<double>(c.series.size()) + fpx * 0.6;
  QRectF box(plot.right() - bw - fpx * 0.5, plot.top() + fpx * 0.5, bw, bh);
  if (c.kind == Chart::Kind::bars) box.moveLeft(plot.right() + fpx * 0.8);  // beside the plot (see paint)
  if (c.kind == Chart::Kind::xy && !c.series.empty()) {
    // of the four corners, the one that covers the fewest data points
    const Range rx = axis_range(c, true), ry = axis_range(c, false);
    const double m = fpx * 0.5;
    const QRectF corners[4] = {box, QRectF(plot.left() + m, plot.top() + m, bw, bh),
                               QRectF(plot.right() - bw - m, plot.bottom() - bh - m, bw, bh),
                               QRectF(plot.left() + m, plot.bottom() - bh - m, bw, bh)};
    std::size_t best = 0, best_n = std::numeric_limits<std::size_t>::max();
    for (std::size_t k = 0; k < 4; ++k) {
      std::size_t n = 0;
      const QRectF probe = corners[k].adjusted(-m, -m, m, m);
      for (const Series& s : c.series)
        for (const QPointF& q : s.points) {
          if (!std::isfinite(q.x()) || !std::isfinite(q.y()) || (c.x.log && q.x() <= 0) ||
              (c.y.log && q.y() <= 0))
            continue;
          const QPointF d(plot.left() + frac(q.x(), rx, c.x.log) * plot.width(),
                          plot.bottom() - frac(q.y(), ry, c.y.log) * plot.height());
          if (probe.contains(d)) ++n;
        }
      if (n < best_n) best_n = n, best = k;
    }
    box = corners[best];
  }
  p.setPen(QPen(QColor(160, 160, 160), 0.6));
  p.setBrush(QColor(255, 255, 255, 235));
  p.drawRect(box);
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const double y = box.top() + fpx * 0.3 + line * (static_cast<double>(k) + 0.5);
    const QColor col = color_of(c, k);
    const double x0 = box.left() + fpx * 0.5;
    if (c.kind == Chart::Kind::bars) {
      p.setPen(Qt::NoPen);
      p.setBrush(col);
      p.drawRect(QRectF(x0, y - fpx * 0.4, swatch, fpx * 0.8));
    } else {
      if (c.series[k].style != Series::Style::points) {
        p.setPen(QPen(col, fpx * 0.22 * c.series[k].width));
        p.drawLine(QPointF(x0, y), QPointF(x0 + swatch, y));
      }
      if (c.series[k].style != Series::Style::line) {
        p.setPen(Qt::NoPen);
        p.setBrush(col);
        p.drawEllipse(QPointF(x0 + swatch / 2, y), fpx * 0.3, fpx * 0.3);
      }
    }
    p.setPen(Qt::black);
    p.drawText(QPointF(x0 + swatch + fpx * 0.5, y + fm.ascent() / 2 - fm.descent() / 2), c.series[k].name);
  }
}

void draw_axes(QPainter& p, const QRectF& plot, const Chart& c, const Range& rx, const Range& ry, double fpx,
               bool x_ticks) {
  p.setFont(font_px(p, fpx));
  const QFontMetricsF fm(p.font());
  const QPen grid(QColor(225, 225, 225), 0.5), tick(Qt::black, 0.7);
  // y ticks
  const std::vector<double> yt = c.y.log ? log_ticks(ry.lo, ry.hi) : nice_ticks(ry.lo, ry.hi);
  const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double v : yt) {
    const double y = plot.bottom() - frac(v, ry, c.y.log) * plot.height();
    p.setPen(grid);
    p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
    p.setPen(tick);
    p.drawLine(QPointF(plot.left() - fpx * 0.4, y), QPointF(plot.left(), y));
    const QString s = tick_label(v, c.y.log ? v : ystep);
    p.drawText(QPointF(plot.left() - fpx * 0.6 - fm.horizontalAdvance(s), y + fm.ascent() / 2 - 1), s);
  }
  if (x_ticks) {
    const std::vector<double> xt = c.x.log ? log_ticks(rx.lo, rx.hi) : nice_ticks(rx.lo, rx.hi, 6);
    const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
    for (double v : xt) {
      const double x = plot.left() + frac(v, rx, c.x.log) * plot.width();
      p.setPen(grid);
      p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
      p.setPen(tick);
      p.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + fpx * 0.4));
      const QString s = tick_label(v, c.x.log ? v : xstep);
      p.drawText(QPointF(x - fm.horizontalAdvance(s) / 2, plot.bottom() + fpx * 0.5 + fm.ascent()), s);
    }
  }
  p.setPen(QPen(Qt::black, 0.8));
  p.setBrush(Qt::NoBrush);
  p.drawRect(plot);
  // axis titles
  const QString xt = axis_title(c.x), yt_s = axis_title(c.y);
  p.drawText(QPointF(plot.center().x() - fm.horizontalAdvance(xt) / 2,
                     plot.bottom() + fpx * 1.0 + fm.height() * 1.9),
             xt);
  p.save();
  // a title longer than the plot is set smaller (down to 70 %), then elided
  const double room = plot.height() + fpx * 1.5;
  QFont yf = p.font();
  double yw = fm.horizontalAdvance(yt_s);
  if (yw > room) {
    yf.setPointSizeF(yf.pointSizeF() * std::max(0.7, room / yw));
    p.setFont(yf);
  }
  const QFontMetricsF fy(p.font());
  const QString yt_fit = fy.elidedText(yt_s, Qt::ElideMiddle, room);
  yw = fy.horizontalAdvance(yt_fit);
  p.translate(plot.left() - fpx * 5.6, plot.center().y() + yw / 2);
  p.rotate(-90);
  p.drawText(QPointF(0, 0), yt_fit);
  p.restore();
}

void paint_xy(QPainter& p, const QRectF& plot, const Chart& c, double fpx) {
  const Range rx = axis_range(c, true), ry = axis_range(c, false);
  draw_axes(p, plot, c, rx, ry, fpx, true);
  p.save();
  p.setClipRect(plot.adjusted(-1, -1, 1, 1));
  auto map = [&](const QPointF& q) {
    return QPointF(plot.left() + frac(q.x(), rx, c.x.log) * plot.width(),
                   plot.bottom() - frac(q.y(), ry, c.y.log) * plot.height());
  };
  auto ok = [&](const QPointF& q) {
    return std::isfinite(q.x()) && std::isfinite(q.y()) && (!c.x.log || q.x() > 0) && (!c.y.log || q.y() > 0);
  };
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const Series& s = c.series[k];
    const QColor col = color_of(c, k);
    if (s.style != Series::Style::points) {
      QPainterPath path;
      bool pen_down = false;
      for (const QPointF& q : s.points) {
        if (!ok(q)) {
          pen_down = false;
          continue;
        }
        if (pen_down) {
          path.lineTo(map(q));
        } else {
          path.moveTo(map(q));
          pen_down = true;
        }
      }
      p.setPen(QPen(col, fpx * 0.2 * s.width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
      p.setBrush(Qt::NoBrush);
      p.drawPath(path);
    }
    if (s.style != Series::Style::line) {
      p.setPen(Qt::NoPen);
      p.setBrush(col);
      const double r = s.style == Series::Style::points ? fpx * 0.22 : fpx * 0.32;
      for (const QPointF& q : s.points)
        if (ok(q)) p.drawEllipse(map(q), r, r);
    }
  }
  p.restore();
  draw_legend(p, plot, c, fpx);
}

void paint_bars(QPainter& p, const QRectF& plot, const Chart& c, double fpx) {
  const Range ry = axis_range(c, false);
  const Range rx{0, 1};
  draw_axes(p, plot, c, rx, ry, fpx, false);
  p.setFont(font_px(p, fpx));
  const QFontMetricsF fm(p.font());
  const std::size_t nc = c.categories.size(), ns = c.series.size();
  if (nc == 0 || ns == 0) return;
  const double group_w = plot.width() / static_cast<double>(nc);
  const double bar_w = group_w * 0.8 / static_cast<double>(ns);
  p.save();
  p.setClipRect(plot);
  for (std::size_t g = 0; g < nc; ++g) {
    for (std::size_t k = 0; k < ns; ++k) {
      if (g >= c.series[k].points.size()) continue;
      const double v = c.series[k].points[g].y();
      if (!std::isfinite(v) || (c.y.log && v <= 0)) continue;
      const double base = c.y.log ? ry.lo : std::max(ry.lo, 0.0);
      const double y0 = plot.bottom() - frac(base, ry, c.y.log) * plot.height();
      const double y1 = plot.bottom() - frac(v, ry, c.y.log) * plot.height();
      const double x =
          plot.left() + group_w * (static_cast<double>(g) + 0.1) + bar_w * static_cast<double>(k);
      p.setPen(Qt::NoPen);
      p.setBrush(color_of(c, k));
      p.drawRect(QRectF(x, std::min(y0, y1), bar_w * 0.92, std::abs(y0 - y1)));
    }
  }
  p.restore();
  p.setPen(Qt::black);
  for (std::size_t g = 0; g < nc; ++g) {
    const double x = plot.left() + group_w * (static_cast<double>(g) + 0.5);
    p.drawText(
        QPointF(x - fm.horizontalAdvance(c.categories[g]) / 2, plot.bottom() + fpx * 0.5 + fm.ascent()),
        c.categories[g]);
  }
  draw_legend(p, plot, c, fpx);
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

const std::vector<QColor>& series_palette() { return palette(); }

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> t;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return t;
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (double v = first; v <= hi + step * 1e-9; v += step) t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return t;
}

std::vector<double> log_ticks(double lo, double hi) {
  std::vector<double> t;
  if (!(lo > 0) || !(hi > lo)) return t;
  const int k0 = static_cast<int>(std::floor(std::log10(lo) - 1e-9)),
            k1 = static_cast<int>(std::ceil(std::log10(hi) + 1e-9));
  const bool fine = std::log10(hi / lo) < 3.0;
  for (int k = k0; k <= k1; ++k)
    for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
      const double v = m * std::pow(10.0, k);
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back(v);
    }
  return t;
}

QString tick_label(double v, double step) {
  if (v == 0) return QStringLiteral("0");
  step = std::abs(step);
  const double mag = std::max(std::abs(v), step);
  if (mag >= 1e6 || mag < 1e-4 || !(step > 0)) return QString::number(v, 'g', 4);
  // as many decimals as the step needs (0.25 needs two), none for whole steps
  int dec = 0;
  while (dec < 8 && std::abs(std::round(step * std::pow(10.0, dec)) - step * std::pow(10.0, dec)) >
                        1e-6 * step * std::pow(10.0, dec))
    ++dec;
  return QString::number(v, 'f', dec);
}

Range axis_range(const Chart& c, bool x_axis) {
  const Axis& a = x_axis ? c.x : c.y;
  double lo = 0, hi = 0;
  data_extent(c, x_axis, lo, hi);
  if (c.kind == Chart::Kind::bars && !x_axis && !a.log) lo = std::min(lo, 0.0);
  if (!std::isfinite(lo)) lo = a.log ? 1 : 0, hi = a.log ? 10 : 1;
  if (a.lo) lo = *a.lo;
  if (a.hi) hi = *a.hi;
  if (a.log) {
    if (!a.lo) lo = std::pow(10.0, std::floor(std::log10(lo)));
    if (!a.hi) hi = std::pow(10.0, std::ceil(std::log10(hi)));
    if (hi <= lo) hi = lo * 10;
    return {lo, hi};
  }
  if (c.kind == Chart::Kind::bars && !x_axis && !a.hi && !a.log && hi > lo) hi += (hi - lo) * 0.05;
  if (hi <= lo) {
    const double d = lo == 0 ? 1.0 : std::abs(lo) * 0.05;
    lo -= d, hi += d;
  }
  const double pad = (hi - lo) * 0.04;
  if (!a.lo && !(c.kind == Chart::Kind::bars && lo == 0)) lo -= pad;
  if (!a.hi) hi += pad;
  return {lo, hi};
}

QRectF plot_area(const QRectF& frame, double f) {
  return QRectF(frame.left() + f * 8.0, frame.top() + f * 2.6, frame.width() - f * 9.0,
                frame.height() - f * 6.6);
}

void paint(QPainter& p, const QRectF& frame, const Chart& c, double fpx) {
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setRenderHint(QPainter::TextAntialiasing, true);
  p.setFont(font_px(p, fpx * 1.15, true));
  p.setPen(Qt::black);
  const QFontMetricsF fm(p.font());
  p.drawText(QPointF(frame.left() + fpx * 0.5, frame.top() + fm.ascent() + fpx * 0.2), c.title);
  const QRectF plot = plot_area(frame, fpx);
  switch (c.kind) {
    case Chart::Kind::xy:
      paint_xy(p, plot, c, fpx);
      break;
    case Chart::Kind::bars: {
      // the legend goes to the right of the bars, outside the plot
      p.setFont(font_px(p, fpx));
      const QFontMetricsF lf(p.font());
      double w = 0;
      for (const Series& s : c.series) w = std::max(w, lf.horizontalAdvance(s.name));
      paint_bars(p, plot.adjusted(0, 0, -(w + fpx * 4.2), 0), c, fpx);
      break;
    }
    case Chart::Kind::heatmap:
      paint_heatmap(p, frame, c, fpx);
      break;
  }
  p.restore();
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

QColor heat_color(double t) {
  t = std::clamp(t, 0.0, 1.0);
  // viridis-like: dark blue -> teal -> green -> yellow (lightness rises)
  static const double stops[5][3] = {{0.267, 0.005, 0.329},
                                     {0.230, 0.322, 0.546},
                                     {0.128, 0.567, 0.551},
                                     {0.369, 0.789, 0.383},
                                     {0.993, 0.906, 0.144}};
  const double s = t * 4.0;
  const int i = std::min(3, static_cast<int>(s));
  const double u = s - i;
  auto mix = [&](int ch) { return stops[i][ch] + (stops[i + 1][ch] - stops[i][ch]) * u; };
  return QColor::fromRgbF(static_cast<float>(mix(0)), static_cast<float>(mix(1)), static_cast<float>(mix(2)));
}

}  // namespace hydrocast::report
