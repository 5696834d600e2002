// SPDX-License-Identifier: GPL-3.0-or-later
// Writers of the HydroCast report: one self-contained HTML file (charts as
// inline SVG, tables as HTML tables) and an A4 PDF laid out page by page
// with QPainter on a QPdfWriter (charts as vectors, text as text).
#include <QCoreApplication>
#include <QFile>
#include <QFontMetricsF>
#include <QPageLayout>
#include <QPainter>
#include <QPdfWriter>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "report/chart_render.hpp"
#include "report/report.hpp"
#include "report/report_writer.hpp"

namespace hydrocast::report {
namespace {

namespace fs = std::filesystem;

QString esc(const QString& s) { return s.toHtmlEscaped(); }

QByteArray svg_element(const Chart& c, double aspect) {
  const int w = 860, h = static_cast<int>(std::lround(w * aspect));
  QByteArray svg = to_svg(c, w, h);
  const int at = svg.indexOf("<svg");
  if (at > 0) svg.remove(0, at);
  return svg;
}

/// Temporary next to `out`; rename over `out` when complete.
struct AtomicFile {
  fs::path out, tmp;
  explicit AtomicFile(fs::path o) : out(std::move(o)) {
    tmp = out;
    tmp += ".part";
    const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
      throw ReportError("--out '" + out.string() + "': folder '" + dir.string() + "' does not exist");
  }
  void commit() {
    std::error_code ec;
    fs::rename(tmp, out, ec);
    if (ec) {
      fs::remove(tmp, ec);
      throw ReportError("cannot write '" + out.string() + "': " + ec.message());
    }
  }
  ~AtomicFile() {
    std::error_code ec;
    fs::remove(tmp, ec);
  }
};

const char* kCss =
    R"(body{font-family:'DejaVu Sans',Arial,sans-serif;font-size:14px;color:#111;max-width:980px;margin:24px auto;padding:0 16px}
h1{font-size:26px;margin-bottom:4px}h2{font-size:19px;border-bottom:1px solid #bbb;padding-bottom:3px;margin-top:32px}
table{border-collapse:collapse;margin:10px 0 16px 0;font-size:12.5px}caption{text-align:left;font-weight:bold;padding:4px 0}
th,td{border:1px solid #ccc;padding:3px 7px}th{background:#eee;text-align:left}td.n{text-align:right;font-variant-numeric:tabular-nums}
td.strong{font-weight:bold}tr:nth-child(even) td{background:#f8f8f8}figure{margin:12px 0 18px 0}
figure svg{width:100%;height:auto;max-width:900px;display:block}figcaption{font-size:12px;color:#444}
dl.facts{display:grid;grid-template-columns:max-content auto;gap:2px 14px;font-size:13px}dl.facts dt{color:#555}dl.facts dd{margin:0}
)";

}  // namespace

QByteArray html_text(const Report& r) {
  QByteArray o;
  auto add = [&](const QString& s) { o += s.toUtf8(); };
  o += "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"";
  add(esc(r.language));
  o += "\">\n<head>\n<meta charset=\"utf-8\"/>\n";
  add("<title>" + esc(r.title) + "</title>\n");
  o += "<style>";
  o += kCss;
  o += "</style>\n</head>\n<body>\n";
  add("<header id=\"title\"><h1>" + esc(r.title) + "</h1>\n<dl class=\"facts\">\n");
  for (const auto& [k, v] : r.facts) add("<dt>" + esc(k) + "</dt><dd>" + esc(v) + "</dd>\n");
  o += "</dl></header>\n<nav id=\"contents\"><ol>\n";
  for (const auto& s : r.sections) add("<li><a href=\"#" + esc(s.id) + "\">" + esc(s.title) + "</a></li>\n");
  o += "</ol></nav>\n";
  for (const auto& s : r.sections) {
    add("<section id=\"" + esc(s.id) + "\">\n<h2>" + esc(s.title) + "</h2>\n");
    for (const auto& b : s.blocks) {
      switch (b.kind) {
        case Block::Kind::paragraph:
          add("<p>" + esc(b.text) + "</p>\n");
          break;
        case Block::Kind::table: {
          const Table& t = b.table;
          add("<table id=\"" + esc(t.id) + "\">\n<caption>" + esc(t.caption) + "</caption>\n<thead><tr>");
          for (const auto& h : t.header) add("<th>" + esc(h) + "</th>");
          o += "</tr></thead>\n<tbody>\n";
          for (const auto& row : t.rows) {
            o += "<tr>";
            for (const Cell& c : row) {
              QString cls = c.value ? "n" : "";
              if (c.strong) cls += cls.isEmpty() ? "strong" : " strong";
              QString attrs;
              if (!cls.isEmpty()) attrs += " class=\"" + cls + "\"";
              if (c.value) attrs += " data-value=\"" + QString::number(*c.value, 'g', 17) + "\"";
              if (!c.key.isEmpty())
                attrs += " data-source=\"" + esc(c.source) + "\" data-key=\"" + esc(c.key) + "\"";
              add("<td" + attrs + ">" + esc(c.text) + "</td>");
            }
            o += "</tr>\n";
          }
          o += "</tbody>\n</table>\n";
          break;
        }
        case Block::Kind::chart:
          add("<figure id=\"chart-" + esc(b.chart.id) + "\" data-kind=\"" +
              (b.chart.kind == Chart::Kind::xy ? "xy"
                                               : (b.chart.kind == Chart::Kind::bars ? "bars" : "heatmap")) +
              "\" data-series=\"" + QString::number(b.chart.series.size()) + "\">\n");
          o += svg_element(b.chart, b.chart_height);
          add("\n<figcaption>" + esc(b.chart.title) + "</figcaption>\n</figure>\n");
          break;
      }
    }
    o += "</section>\n";
  }
  add("<footer><p>HydroCast " + esc(r.version) + ", " + esc(r.created_utc) +
      "</p></footer>\n</body>\n</html>\n");
  return o;
}

void write_html(const Report& r, const fs::path& out) {
  AtomicFile af(out);
  QFile f(QString::fromStdString(af.tmp.string()));
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
    throw ReportError("cannot write '" + out.string() + "': " + f.errorString().toStdString());
  const QByteArray text = html_text(r);
  if (f.write(text) != text.size() || !f.flush())
    throw ReportError("cannot write '" + out.string() + "': " + f.errorString().toStdString());
  f.close();
  af.commit();
}

// --- PDF -----------------------------------------------------------------------

namespace {

struct Fonts {
  QFont title, heading, body, caption, cell, cell_bold, footer;
};

QFont make_font(double pt, bool bold = false, bool italic = false) {
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setPointSizeF(pt);
  f.setBold(bold);
  f.setItalic(italic);
  return f;
}

/// One thing placed on a page.
struct Item {
  enum class Kind { title, heading, paragraph, caption, table_rows, chart };
  Kind kind;
  double y = 0, h = 0;
  const Section* section = nullptr;
  const Block* block = nullptr;
  std::size_t row0 = 0, row1 = 0;  ///< table rows [row0, row1)
};

struct TableGeometry {
  std::vector<double> widths;
  std::vector<double> row_heights;  ///< per body row
  double header_height = 0;
};

constexpr double kPad = 3.0;

TableGeometry table_geometry(const Table& t, const Fonts& f, QPaintDevice* dev, double width) {
  const QFontMetricsF fm(f.cell, dev), fb(f.cell_bold, dev);
  const std::size_t nc = t.header.size();
  std::vector<double> natural(nc, 0.0);
  for (std::size_t k = 0; k < nc; ++k) natural[k] = fb.horizontalAdvance(t.header[k]) + 2 * kPad + 1;
  for (const auto& row : t.rows)
    for (std::size_t k = 0; k < std::min(nc, row.size()); ++k)
      natural[k] =
          std::max(natural[k], (row[k].strong ? fb : fm).horizontalAdvance(row[k].text) + 2 * kPad + 1);
  double total = 0;
  for (double w : natural) total += w;
  TableGeometry g;
  g.widths = natural;
  if (total > width) {
    // narrow the columns by their slack over their longest word, in proportion; they wrap
    std::vector<double> least(nc, 0.0);
    auto longest_word = [&](const QString& s, const QFontMetricsF& m) {
      double w = 0;
      for (const QString& word : s.split(' ', Qt::SkipEmptyParts)) w = std::max(w, m.horizontalAdvance(word));
      return w + 2 * kPad + 1;
    };
    for (std::size_t k = 0; k < nc; ++k) least[k] = longest_word(t.header[k], fb);
    for (const auto& row : t.rows)
      for (std::size_t k = 0; k < std::min(nc, row.size()); ++k)
        least[k] = std::max(least[k], longest_word(row[k].text, row[k].strong ? fb : fm));
    double slack = 0, sum_least = 0;
    for (std::size_t k = 0; k < nc; ++k) slack += natural[k] - least[k], sum_least += least[k];
    const double excess = total - width;
    for (std::size_t k = 0; k < nc; ++k)
      g.widths[k] = slack >= excess ? natural[k] - (natural[k] - least[k]) * excess / slack
                                    : least[k] * width / sum_least;
  }
  auto height_of = [&](const QString& s, const QFontMetricsF& m, double w) {
    return m.boundingRect(QRectF(0, 0, w - 2 * kPad, 1e6), Qt::TextWordWrap, s).height() + 2 * kPad - 1;
  };
  for (std::size_t k = 0; k < nc; ++k)
    g.header_height = std::max(g.header_height, height_of(t.header[k], fb, g.widths[k]));
  for (const auto& row : t.rows) {
    double h = fm.height() + 2 * kPad - 1;
    for (std::size_t k = 0; k < std::min(nc, row.size()); ++k)
      h = std::max(h, height_of(row[k].text, row[k].strong ? fb : fm, g.widths[k]));
    g.row_heights.push_back(h);
  }
  return g;
}

void draw_table(QPainter& p, const Table& t, const TableGeometry& g, std::size_t r0, std::size_t r1, double x,
                double y, const Fonts& f) {
  auto draw_row = [&](const std::vector<QString>* head, const std::vector<Cell>* row, double h, bool shade) {
    double cx = x;
    const std::size_t nc = g.widths.size();
    for (std::size_t k = 0; k < nc; ++k) {
      const QRectF rc(cx, y, g.widths[k], h);
      p.setPen(QPen(QColor(200, 200, 200), 0.5));
      p.setBrush(head ? QColor(235, 235, 235) : (shade ? QColor(248, 248, 248) : QColor(255, 255, 255)));
      p.drawRect(rc);
      p.setPen(Qt::black);
      const QRectF tr = rc.adjusted(kPad, kPad - 0.5, -kPad, -kPad + 0.5);
      if (head) {
        p.setFont(f.cell_bold);
        p.drawText(tr, Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignVCenter, (*head)[k]);
      } else if (k < row->size()) {
        const Cell& c = (*row)[k];
        p.setFont(c.strong ? f.cell_bold : f.cell);
        p.drawText(tr, Qt::TextWordWrap | Qt::AlignVCenter | (c.value ? Qt::AlignRight : Qt::AlignLeft),
                   c.text);
      }
      cx += g.widths[k];
    }
    y += h;
  };
  draw_row(&t.header, nullptr, g.header_height, false);
  for (std::size_t r = r0; r < r1; ++r) draw_row(nullptr, &t.rows[r], g.row_heights[r], r % 2 == 1);
}

}  // namespace

int write_pdf(const Report& r, const fs::path& out) {
  AtomicFile af(out);
  QPdfWriter w(QString::fromStdString(af.tmp.string()));
  w.setResolution(72);  // one device unit = one point
  w.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(42, 42, 42, 48),
                              QPageLayout::Point));
  w.setTitle(r.title);
  w.setCreator("HydroCast " + r.version);
  QPainter p;
  if (!p.begin(&w)) throw ReportError("cannot write '" + out.string() + "'");
  const Fonts f{make_font(20, true), make_font(13, true),  make_font(9),  make_font(8.5, true),
                make_font(7.2),      make_font(7.2, true), make_font(7.5)};
  const QRectF page(0, 0, w.width(), w.height());
  const double W = page.width(), H = page.height();
  const double gap = 7;

  // --- layout: items per page ---
  std::vector<std::vector<Item>> pages(1);
  std::vector<TableGeometry> geoms;  // one per table block, in order
  std::vector<const Block*> geom_of;
  double y = 0;
  auto new_page = [&] {
    pages.emplace_back();
    y = 0;
  };
  auto place = [&](Item it) {
    it.y = y;
    pages.back().push_back(it);
    y += it.h + gap;
  };
  const QFontMetricsF fmb(f.body, &w), fmt(f.title, &w), fmh(f.heading, &w), fmc(f.caption, &w);
  auto text_h = [&](const QFontMetricsF& m, const QString& s) {
    return m.boundingRect(QRectF(0, 0, W, 1e6), Qt::TextWordWrap, s).height();
  };
  {
    QString facts;
    for (const auto& [k, v] : r.facts) facts += k + ": " + v + "\n";
    place(
        Item{Item::Kind::title, 0, fmt.height() + 6 + text_h(fmb, facts.trimmed()), nullptr, nullptr, 0, 0});
  }
  for (const Section& s : r.sections) {
    const double hh = fmh.height() + 4;
    // the heading stays with what starts the section: a paragraph and the chart after it, a chart, a table's
    // start
    double first = 0;
    for (std::size_t k = 0; k < s.blocks.size() && k < 2; ++k) {
      const Block& b = s.blocks[k];
      if (b.kind == Block::Kind::paragraph) {
        first += text_h(fmb, b.text) + gap;
        continue;
      }
      first += b.kind == Block::Kind::chart ? W * b.chart_height : 60;
      break;
    }
    if (y + hh + std::max(first, 80.0) > H && y > 0) new_page();
    y += 6;
    place(Item{Item::Kind::heading, 0, hh, &s, nullptr, 0, 0});
    for (const Block& b : s.blocks) {
      switch (b.kind) {
        case Block::Kind::paragraph: {
          const double h = text_h(fmb, b.text);
          // kept with the chart or the start of the table that follows it
          double next = 0;
          const std::size_t at = static_cast<std::size_t>(&b - s.blocks.data());
          if (at + 1 < s.blocks.size()) {
            const Block& n = s.blocks[at + 1];
            if (n.kind == Block::Kind::chart) next = W * n.chart_height + gap;
            if (n.kind == Block::Kind::table) next = 60;
          }
          if (y + h + next > H && y > 0) new_page();
          place(Item{Item::Kind::paragraph, 0, h, &s, &b, 0, 0});
          break;
        }
        case Block::Kind::chart: {
          const double h = W * b.chart_height;
          if (y + h > H) new_page();
          place(Item{Item::Kind::chart, 0, h, &s, &b, 0, 0});
          break;
        }
        case Block::Kind::table: {
          geoms.push_back(table_geometry(b.table, f, &w, W));
          geom_of.push_back(&b);
          const TableGeometry& g = geoms.back();
          const double ch = text_h(fmc, b.table.caption) + 2;
          const double first = b.table.rows.empty() ? 0 : g.row_heights[0];
          if (y + ch + g.header_height + first * std::min<std::size_t>(3, b.table.rows.size()) > H)
            new_page();
          place(Item{Item::Kind::caption, 0, ch, &s, &b, 0, 0});
          y -= gap - 1;
          std::size_t r0 = 0;
          while (r0 < b.table.rows.size() || (r0 == 0 && b.table.rows.empty())) {
            double h = g.header_height;
            std::size_t r1 = r0;
            while (r1 < b.table.rows.size() && y + h + g.row_heights[r1] <= H) h += g.row_heights[r1++];
            if (r1 == r0 && r0 < b.table.rows.size()) {
              if (y == 0)
                h += g.row_heights[r1++];  // taller than a page: place anyway
              else {
                new_page();
                continue;
              }
            }
            place(Item{Item::Kind::table_rows, 0, h, &s, &b, r0, r1});
            if (r1 >= b.table.rows.size()) break;
            r0 = r1;
            new_page();
          }
          break;
        }
      }
    }
  }

  // --- drawing ---
  const int total = static_cast<int>(pages.size());
  for (int pg = 0; pg < total; ++pg) {
    if (pg > 0 && !w.newPage()) throw ReportError("cannot write '" + out.string() + "': new page failed");
    for (const Item& it : pages[static_cast<std::size_t>(pg)]) {
      p.setPen(Qt::black);
      switch (it.kind) {
        case Item::Kind::title: {
          p.setFont(f.title);
          p.drawText(QPointF(0, it.y + fmt.ascent()), r.title);
          QString facts;
          for (const auto& [k, v] : r.facts) facts += k + ": " + v + "\n";
          p.setFont(f.body);
          p.drawText(QRectF(0, it.y + fmt.height() + 6, W, it.h), Qt::TextWordWrap, facts.trimmed());
          break;
        }
        case Item::Kind::heading:
          p.setFont(f.heading);
          p.drawText(QPointF(0, it.y + fmh.ascent()), it.section->title);
          p.setPen(QPen(QColor(170, 170, 170), 0.6));
          p.drawLine(QPointF(0, it.y + it.h), QPointF(W, it.y + it.h));
          break;
        case Item::Kind::paragraph:
          p.setFont(f.body);
          p.drawText(QRectF(0, it.y, W, it.h + 2), Qt::TextWordWrap, it.block->text);
          break;
        case Item::Kind::caption:
          p.setFont(f.caption);
          p.drawText(QRectF(0, it.y, W, it.h + 2), Qt::TextWordWrap, it.block->table.caption);
          break;
        case Item::Kind::table_rows: {
          const auto at = std::find(geom_of.begin(), geom_of.end(), it.block) - geom_of.begin();
          draw_table(p, it.block->table, geoms[static_cast<std::size_t>(at)], it.row0, it.row1, 0, it.y, f);
          break;
        }
        case Item::Kind::chart:
          paint(p, QRectF(0, it.y, W, it.h), it.block->chart, 7.5);
          break;
      }
    }
    p.setFont(f.footer);
    p.setPen(QColor(90, 90, 90));
    const QString foot = QString("%1 · %2").arg(r.title, r.created_utc);
    const QString num =
        QCoreApplication::translate("hydrocast::report::Writer", "page %1 of %2").arg(pg + 1).arg(total);
    const QFontMetricsF fmf(f.footer, &w);
    p.drawText(QPointF(0, H + 26), foot);
    p.drawText(QPointF(W - fmf.horizontalAdvance(num), H + 26), num);
  }
  if (!p.end()) throw ReportError("cannot write '" + out.string() + "'");
  af.commit();
  return total;
}

Format format_of(const std::filesystem::path& out) {
  std::string e = out.extension().string();
  std::transform(e.begin(), e.end(), e.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (e == ".html" || e == ".htm") return Format::html;
  if (e == ".pdf") return Format::pdf;
  throw ReportError("--out '" + out.string() + "': unknown extension '" +
                    (e.empty() ? std::string("(none)") : e) + "' (expected .html, .htm or .pdf)");
}

int write_report(const Report& r, const std::filesystem::path& out) {
  if (format_of(out) == Format::html) {
    write_html(r, out);
    return 1;
  }
  return write_pdf(r, out);
}

}  // namespace hydrocast::report
