// SPDX-License-Identifier: GPL-3.0-or-later
// ui/report without a campaign: the chart painter against hand values (tick
// positions, the pixel a data point must land on), the HTML and PDF writers
// on a hand-made report read back (QXmlStreamReader; pdfinfo, pdftotext),
// and every export of the GUI's API written and read back: weights as JSON
// (loaded again), CSV (every weight bit for bit), C99 (compiled with gcc and
// run against the C++ predictor), campaign data as CSV (parsed back bit for
// bit), the report's format checks.
#include <QApplication>
#include <QLocale>
#include <QPainter>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest/QtTest>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "../core/predict/test_models.hpp"
#include "data/campaign_store.hpp"
#include "data/csv.hpp"
#include "predict/model_file.hpp"
#include "predict/realtime.hpp"
#include "report/chart.hpp"
#include "report/chart_render.hpp"
#include "report/exports.hpp"
#include "report/report.hpp"
#include "report/report_writer.hpp"
#include "test_support.hpp"

using namespace hydrocast;
using namespace hydrocast::report;
namespace fs = std::filesystem;

namespace {

bool near_colour(const QColor& a, const QColor& b, int tol) {
  return std::abs(a.red() - b.red()) <= tol && std::abs(a.green() - b.green()) <= tol &&
         std::abs(a.blue() - b.blue()) <= tol;
}

std::string run_out(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  pclose(p);
  return out;
}

Report hand_report() {
  Report r;
  r.title = "HydroCast report";
  r.created_utc = "2026-01-02T03:04:05Z";
  r.version = "9.9.9";
  r.facts = {{"campaign", "hand <made> & checked"}};
  for (int s = 0; s < 3; ++s) {
    Section sec;
    sec.id = QString("section-%1").arg(s);
    sec.title = QString("Section number %1").arg(s);
    Block p;
    p.text = QString("Paragraph of section %1 with units: 12.5 µm, 3.0 L/min.").arg(s);
    sec.blocks.push_back(p);
    Block t;
    t.kind = Block::Kind::table;
    t.table.id = QString("table-%1").arg(s);
    t.table.caption = QString("Table of section %1").arg(s);
    t.table.header = {"row", "value mm", "square mm²"};
    for (int k = 0; k < 60; ++k) {  // long enough to run over a page
      Cell a;
      a.text = QString("row %1").arg(k);
      Cell v;
      v.value = k * 0.5;
      v.text = QString::number(k * 0.5, 'f', 1);
      Cell q;
      q.value = k * k * 0.25;
      q.text = QString::number(k * k * 0.25, 'f', 2);
      t.table.rows.push_back({a, v, q});
    }
    sec.blocks.push_back(t);
    Block c;
    c.kind = Block::Kind::chart;
    c.chart.id = QString("chart-%1").arg(s);
    c.chart.title = QString("Chart of section %1").arg(s);
    c.chart.x = {"x", "mm", false, {}, {}};
    c.chart.y = {"y", "mm²", false, {}, {}};
    Series se;
    se.name = "square";
    for (int k = 0; k <= 50; ++k) se.points.emplace_back(k * 0.5, k * k * 0.25);
    c.chart.series.push_back(se);
    sec.blocks.push_back(c);
    r.sections.push_back(sec);
  }
  return r;
}

const char* kDriver = R"(#include <stdio.h>
#include "hc_gui.h"
int main(int argc, char** argv) {
  FILE* in = fopen(argv[1], "r");
  struct hc_gui_features f;
  struct hc_gui_prediction p;
  if (!in || argc != 2) return 2;
  while (fscanf(in, "%lf %lf %lf %lf %lf %lf", &f.pn, &f.pr, &f.qs, &f.temp, &f.x, &f.dx) == 6) {
    hc_gui_predict(&f, &p);
    printf("%.17g\n", p.x1);
  }
  return 0;
}
)";

}  // namespace

class TestReport : public QObject {
  Q_OBJECT

 private slots:
  void ticksAreNiceAndInside() {
    const auto t = nice_ticks(0.0, 1.0);
    QCOMPARE(t.size(), std::size_t(6));
    for (std::size_t k = 0; k < t.size(); ++k) QVERIFY(std::abs(t[k] - 0.2 * static_cast<double>(k)) < 1e-12);
    const auto u = nice_ticks(0.0203, 0.0209, 5);  // step 1e-4 (0.0006 / 5 = 1.2e-4 -> 2e-4)
    QCOMPARE(u.size(), std::size_t(3));
    QVERIFY(std::abs(u[0] - 0.0204) < 1e-12 && std::abs(u[2] - 0.0208) < 1e-12);
    const auto l = log_ticks(0.001, 0.1);
    const std::vector<double> want = {0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1};
    QCOMPARE(l.size(), want.size());
    for (std::size_t k = 0; k < l.size(); ++k) QVERIFY(std::abs(l[k] / want[k] - 1) < 1e-9);
    QCOMPARE(tick_label(10, 2), QString("10"));
    QCOMPARE(tick_label(20, 5), QString("20"));
    QCOMPARE(tick_label(0.25, 0.25), QString("0.25"));
    QCOMPARE(tick_label(0.0204, 0.0002), QString("0.0204"));
    QCOMPARE(tick_label(150, 50), QString("150"));
  }

  void seriesLandOnTheirPixels() {
    // y = x on fixed 0..10 axes: the line passes through the plot's centre;
    // a point off the line at (5, 2) stays background
    Chart c;
    c.x = {"x", "mm", false, 0.0, 10.0};
    c.y = {"y", "mm", false, 0.0, 10.0};
    Series s;
    s.points = {{0, 0}, {10, 10}};
    c.series.push_back(s);
    Series d;
    d.style = Series::Style::points;
    d.points = {{2, 8}};
    c.series.push_back(d);
    // drawn as the report draws it (Qt Charts); paint() says where the axes' rectangle is
    QImage img(600, 400, QImage::Format_RGB32);
    img.setDotsPerMeterX(2835);
    img.setDotsPerMeterY(2835);
    img.fill(Qt::white);
    QRectF plot;
    {
      QPainter p(&img);
      plot = paint(p, QRectF(0, 0, 600, 400), c, 11.0);
    }
    QVERIFY2(
        plot.width() > 300 && plot.height() > 200 && QRectF(0, 0, 600, 400).contains(plot),
        qPrintable(
            QString("plot %1 %2 %3 %4").arg(plot.x()).arg(plot.y()).arg(plot.width()).arg(plot.height())));
    QVERIFY(to_image(c, 600, 400) == img);  // the image export is the same drawing
    auto at = [&](double x, double y) {
      return QPoint(static_cast<int>(std::lround(plot.left() + x / 10 * plot.width())),
                    static_cast<int>(std::lround(plot.bottom() - y / 10 * plot.height())));
    };
    // a pixel of the colour within one pixel of the point (a 1.6 px line is antialiased across two)
    auto near = [&](QPoint q, const QColor& want) {
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (near_colour(img.pixelColor(q + QPoint(dx, dy)), want, 30)) return true;
      return false;
    };
    const auto& pal = series_palette();
    QVERIFY(near(at(5, 5), pal[0]));
    QVERIFY(near(at(2.5, 2.5), pal[0]));
    QVERIFY(near(at(7.5, 7.5), pal[0]));
    QVERIFY(near(at(2, 8), pal[1]));
    QVERIFY(!near(at(2, 2.6), pal[0]));  // 0.6 mm above the line: background
    const QColor off = img.pixelColor(at(5.3, 2.1));
    QVERIFY2(off.lightness() > 200, qPrintable(off.name()));
    // the same chart as SVG holds the title, axis titles with units and both colours
    c.title = "Identity & a point";
    const QByteArray svg = to_svg(c, 600, 400);
    QXmlStreamReader xr(svg);
    QStringList texts;
    QSet<QString> colours;
    while (!xr.atEnd()) {
      xr.readNext();
      if (xr.isStartElement()) {
        for (const char* a : {"stroke", "fill"})
          if (xr.attributes().hasAttribute(a)) colours.insert(xr.attributes().value(a).toString().toLower());
        if (xr.name() == QLatin1String("text"))
          texts << xr.readElementText(QXmlStreamReader::IncludeChildElements).trimmed();
      }
    }
    QVERIFY2(!xr.hasError(), qPrintable(xr.errorString()));
    QVERIFY(texts.contains("Identity & a point"));
    QVERIFY(texts.contains("x [mm]"));
    QVERIFY(texts.contains("y [mm]"));
    for (const char* tick : {"0", "2", "4", "6", "8", "10"})
      QVERIFY2(texts.contains(tick), tick);  // tick labels
    QVERIFY(colours.contains(pal[0].name()));
    QVERIFY(colours.contains(pal[1].name()));
  }

  void tickLabelsInTheUsersNumberFormat() {
    // x 0 .. 1.2 and y 0 .. 1, both in steps of 0.2 (about eight intervals along x, five up y): in German
    // the ticks carry a decimal comma; thousands have no group separator
    auto ticks_of = [](const QLocale& loc, double scale) {
      const QLocale before;
      QLocale::setDefault(loc);
      Chart c;
      c.x = {"x", "", false, 0.0, 1.2 * scale};
      c.y = {"y", "", false, 0.0, 1.0};
      Series s;
      s.points = {{0, 0}, {1.2 * scale, 1}};
      c.series.push_back(s);
      QXmlStreamReader xr(to_svg(c, 600, 400));
      QLocale::setDefault(before);
      QStringList texts;
      while (!xr.atEnd())
        if (xr.readNext() == QXmlStreamReader::StartElement && xr.name() == QLatin1String("text"))
          texts << xr.readElementText(QXmlStreamReader::IncludeChildElements).trimmed();
      return texts;
    };
    const QStringList de = ticks_of(QLocale(QLocale::German, QLocale::Germany), 1.0);
    QVERIFY2(de.contains("0,2") && de.contains("0,8") && de.contains("1,2") && !de.contains("0.2"),
             qPrintable(de.join('|')));
    const QStringList en = ticks_of(QLocale(QLocale::English, QLocale::UnitedStates), 1.0);
    QVERIFY2(en.contains("0.2") && en.contains("1.2"), qPrintable(en.join('|')));
    const QStringList big = ticks_of(QLocale(QLocale::English, QLocale::UnitedStates), 10000.0);
    QVERIFY2(big.contains("10000") && big.contains("12000") && !big.contains("10,000"),
             qPrintable(big.join('|')));
  }

  void heatColoursRiseInLightness() {
    double last = -1;
    for (int k = 0; k <= 20; ++k) {
      const QColor c = heat_color(k / 20.0);
      const double l = 0.2126 * c.redF() + 0.7152 * c.greenF() + 0.0722 * c.blueF();
      QVERIFY2(l > last, qPrintable(QString("t %1").arg(k / 20.0)));
      last = l;
    }
    Chart h;
    h.kind = Chart::Kind::heatmap;
    h.categories = {"4", "8"};
    h.rows = {"4", "8"};
    h.cells = {{1.0, 2.0}, {3.0, 4.0}};
    const QImage img = to_image(h, 500, 300);
    bool lo = false, hi = false;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) {
        lo = lo || near_colour(img.pixelColor(x, y), heat_color(0.0), 3);
        hi = hi || near_colour(img.pixelColor(x, y), heat_color(1.0), 3);
      }
    QVERIFY(lo && hi);
  }

  void writersRoundTrip() {
    QTemporaryDir tmp;
    const fs::path dir = tmp.path().toStdString();
    const Report r = hand_report();
    write_html(r, dir / "r.html");
    std::ifstream in(dir / "r.html");
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    QXmlStreamReader xr(QByteArray::fromStdString(text));
    QStringList sections, tables;
    int tds = 0;
    double sum = 0;
    while (!xr.atEnd()) {
      xr.readNext();
      if (!xr.isStartElement()) continue;
      if (xr.name() == QLatin1String("section")) sections << xr.attributes().value("id").toString();
      if (xr.name() == QLatin1String("table")) tables << xr.attributes().value("id").toString();
      if (xr.name() == QLatin1String("td") && xr.attributes().hasAttribute("data-value")) {
        sum += xr.attributes().value("data-value").toDouble();
        ++tds;
      }
      if (xr.name() == QLatin1String("dd")) QCOMPARE(xr.readElementText(), QString("hand <made> & checked"));
    }
    QVERIFY2(!xr.hasError(), qPrintable(xr.errorString()));
    QCOMPARE(sections, QStringList({"section-0", "section-1", "section-2"}));
    QCOMPARE(tables, QStringList({"table-0", "table-1", "table-2"}));
    QCOMPARE(tds, 3 * 60 * 2);
    double want = 0;
    for (int k = 0; k < 60; ++k) want += k * 0.5 + k * k * 0.25;
    QCOMPARE(sum, 3 * want);

    const int pages = write_pdf(r, dir / "r.pdf");
    QVERIFY(!fs::exists(dir / "r.pdf.part"));
    const std::string info = run_out("pdfinfo " + (dir / "r.pdf").string());
    QVERIFY2(QString::fromStdString(info).contains(
                 QRegularExpression("Pages:\\s+" + QString::number(pages) + "\n")),
             info.c_str());
    QVERIFY2(info.find("(A4)") != std::string::npos, info.c_str());
    QVERIFY(pages >= 3);
    const std::string t = run_out("pdftotext -layout " + (dir / "r.pdf").string() + " -");
    for (int k = 0; k < 60; k += 7)
      QVERIFY2(t.find("row " + std::to_string(k)) != std::string::npos, t.c_str());
    QVERIFY(t.find("Section number 2") != std::string::npos);
    QVERIFY(t.find("12.5 µm") != std::string::npos);
    QVERIFY(t.find("page " + std::to_string(pages) + " of " + std::to_string(pages)) != std::string::npos);
    // the table header repeats on the page a table continues on
    std::size_t headers = 0;
    for (std::size_t at = t.find("square mm²"); at != std::string::npos; at = t.find("square mm²", at + 1))
      ++headers;
    QVERIFY2(headers > 3, qPrintable(QString("header printed %1 times").arg(headers)));
  }

  void formatByExtension() {
    QCOMPARE(format_of("a/report.HTML"), Format::html);
    QCOMPARE(format_of("report.htm"), Format::html);
    QCOMPARE(format_of("report.pdf"), Format::pdf);
    for (const char* bad : {"report.docx", "report", "report.pdf.txt"}) {
      try {
        format_of(bad);
        QFAIL(bad);
      } catch (const ReportError& e) {
        QVERIFY2(std::string(e.what()).find("unknown extension") != std::string::npos, e.what());
      }
    }
    ReportInputs in;
    in.campaign = "/nonexistent.hcdb";
    in.model = "/nonexistent.json";
    try {
      export_report(in, "x.odt");  // the name is refused before any file is read
      QFAIL("no error");
    } catch (const ReportError& e) {
      QVERIFY2(std::string(e.what()).find("'.odt'") != std::string::npos, e.what());
    }
    {
      // cancelled at the first progress report: an error and no file
      QTemporaryDir tmp;
      const fs::path out = fs::path(tmp.path().toStdString()) / "c.pdf";
      ReportInputs c = in;
      c.progress = [](double, const std::string&) { return false; };
      QVERIFY_THROWS_EXCEPTION(ReportError, export_report(c, out));
      QVERIFY(!fs::exists(out));
    }
    try {
      export_report(in, "x.pdf");
      QFAIL("no error");
    } catch (const ReportError& e) {
      QVERIFY2(std::string(e.what()).find("/nonexistent.hcdb") != std::string::npos, e.what());
    }
  }

  void weightExportsReadBack() {
    QTemporaryDir tmp;
    const fs::path dir = tmp.path().toStdString();
    const predict::Model m = predict::testing::random_model(71, true, true);
    // JSON: the model file again
    const auto j = export_weights(m, WeightFormat::json, dir / "json");
    QCOMPARE(j.size(), std::size_t(1));
    QCOMPARE(predict::model_to_json_text(predict::load_model(j[0].string())), predict::model_to_json_text(m));
    // CSV: every weight and bias of the cascade's networks, bit for bit
    const auto c = export_weights(m, WeightFormat::csv, dir / "csv");
    QCOMPARE(c.size(), std::size_t(3));
    std::ifstream in(dir / "csv" / "weights.csv");
    std::string line;
    std::getline(in, line);
    QCOMPARE(QString::fromStdString(line), QString("network,layer,unit,input,kind,value"));
    long rows = 0, matched = 0;
    while (std::getline(in, line)) {
      std::stringstream ss(line);
      std::string name, layer, unit, input, kind, value;
      for (std::string* f : {&name, &layer, &unit, &input, &kind, &value}) std::getline(ss, *f, ',');
      ++rows;
      const nn::Mlp* net = name == "cascade.stage1"   ? &m.cascade.stage1.net
                           : name == "cascade.stage2" ? &m.cascade.stage2.net
                           : name == "cascade.stage3" ? &m.cascade.stage3.net
                                                      : nullptr;
      if (!net) continue;
      const int l = std::stoi(layer), i = std::stoi(unit);
      const double v = std::strtod(value.c_str(), nullptr);
      const double want = kind == "weight" ? net->weights(l)(i, std::stoi(input)) : net->bias(l)(i);
      QCOMPARE(v, want);
      ++matched;
    }
    QCOMPARE(matched, static_cast<long>(m.cascade.stage1.net.parameter_count() +
                                        m.cascade.stage2.net.parameter_count() +
                                        m.cascade.stage3.net.parameter_count()));
    QVERIFY(rows > matched);  // ensemble and single BP too
    // C99: compiled and run against the predictor
    const auto h = export_weights(m, WeightFormat::c, dir / "c", "hc_gui");
    QCOMPARE(h.size(), std::size_t(2));
    std::ofstream(dir / "c" / "driver.c") << kDriver;
    const std::string cc = "gcc -std=c99 -O2 -o " + (dir / "c" / "driver").string() + " " +
                           (dir / "c" / "driver.c").string() + " " + (dir / "c" / "hc_gui.c").string() +
                           " -lm";
    QCOMPARE(std::system(cc.c_str()), 0);
    std::mt19937_64 rng(5);
    std::vector<predict::Features> fs_(200);
    {
      std::ofstream f(dir / "c" / "in.txt");
      f.precision(17);
      for (auto& x : fs_) {
        x = predict::testing::random_features(rng);
        f << x.pn << ' ' << x.pr << ' ' << x.qs << ' ' << x.temp << ' ' << x.x << ' ' << x.dx << '\n';
      }
    }
    std::stringstream out(run_out((dir / "c" / "driver").string() + " " + (dir / "c" / "in.txt").string()));
    const predict::RealtimePredictor rt(m, predict::ExpMode::Exact);
    int n = 0;
    for (const auto& x : fs_) {
      double x1 = NAN;
      QVERIFY(static_cast<bool>(out >> x1));
      const double want = rt.predict(x).x1;
      QVERIFY2(std::abs(x1 - want) <= 1e-9 * std::max(1e-3, std::abs(want)),
               qPrintable(QString("%1 vs %2").arg(x1).arg(want)));
      ++n;
    }
    QCOMPARE(n, 200);
    // a bad C name is a clear error
    try {
      export_weights(m, WeightFormat::c, dir / "c2", "1-bad");
      QFAIL("no error");
    } catch (const ReportError& e) {
      QVERIFY(std::string(e.what()).find("c2") != std::string::npos);
    }
    QCOMPARE(weight_format_from_string("csv"), WeightFormat::csv);
    QVERIFY_THROWS_EXCEPTION(ReportError, weight_format_from_string("xml"));
  }

  void dataExportReadsBack() {
    QTemporaryDir tmp;
    const fs::path dir = tmp.path().toStdString();
    const fs::path camp = dir / "c.hcdb";
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    {
      CampaignStore st = CampaignStore::create(camp);
      for (int s = 0; s < 3; ++s) {
        Condition c;
        c.index = s;
        c.load_pa = 1.5e6 + s * 0.5e6;
        c.flow_m3s = 1e-4;
        c.temp_c = 24;
        const auto id = st.begin_stroke(c, s * 10.0);
        std::vector<Sample> v(50);
        for (std::size_t k = 0; k < v.size(); ++k) {
          v[k].t = s * 10.0 + static_cast<double>(k) * 0.01;
          v[k].seq = static_cast<uint32_t>(k);
          v[k].measured = {u(rng) * 1e7, u(rng) * 1e6, u(rng) * 1e-4, 20 + u(rng) * 30, u(rng) * 0.25};
          v[k].truth = v[k].measured;
        }
        st.append_samples(id, v);
        st.finish_stroke(id, StrokeStatus::complete);
      }
    }
    const std::size_t rows = export_data_csv(camp, dir / "c.csv");
    QCOMPARE(rows, std::size_t(150));
    std::ifstream in(dir / "c.csv");
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    const ParsedCsv p = parse_campaign_csv(text);
    const CampaignStore st = CampaignStore::open(camp);
    const auto strokes = st.strokes(true);
    QCOMPARE(p.strokes.size(), strokes.size());
    for (std::size_t s = 0; s < strokes.size(); ++s) {
      QCOMPARE(p.strokes[s].samples.size(), strokes[s].samples.size());
      QVERIFY(p.strokes[s].condition.load_pa == strokes[s].condition.load_pa);
      for (std::size_t k = 0; k < strokes[s].samples.size(); ++k)
        QVERIFY(p.strokes[s].samples[k].measured == strokes[s].samples[k].measured);
    }
    try {
      export_data_csv(dir / "missing.hcdb", dir / "m.csv");
      QFAIL("no error");
    } catch (const ReportError& e) {
      QVERIFY(std::string(e.what()).find("missing.hcdb") != std::string::npos);
    }
    QVERIFY(!fs::exists(dir / "m.csv") && !fs::exists(dir / "m.csv.part"));
  }
};

int main(int argc, char** argv) {
  hydrocast::ui::test::init_test_app();
  QApplication app(argc, argv);
  TestReport t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_report.moc"
