// SPDX-License-Identifier: GPL-3.0-or-later
// `hydrocast-cli report` end to end on a small campaign made here (45
// strokes of the paper's protocol, quick LM training, a short positioning
// run): the HTML is parsed as XML (QXmlStreamReader) for every section,
// table and chart, and every number taken from `evaluate --json` (and from
// the positioning file) equals the value in that JSON; the PDF's page count,
// page size and text are read with pdfinfo and pdftotext (poppler), its
// pages are rendered with pdftoppm into screenshots/report-N.png and the
// chart pages searched for pixels of the series colours; bad input gives
// clear errors and leaves no file.
#include <gtest/gtest.h>

#include "cli_support.hpp"

#include <QColor>
#include <QImage>
#include <QRegularExpression>
#include <QString>
#include <QXmlStreamReader>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using hctest::e2e::CmdResult;
using hctest::e2e::env;
using hctest::e2e::run;
using hctest::e2e::slurp;

// The series colours of ui/report/chart.cpp's palette (written out here, not
// included: a change there must be seen by this test).
const std::array<QColor, 6> kSeries = {QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28),
                                       QColor(0x2c, 0xa0, 0x2c), QColor(0xff, 0x7f, 0x0e),
                                       QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b)};

struct Fixture {
  fs::path dir, campaign, model, eval_json, pos_json, html, pdf, shots;
  std::string cli;
  json ev, pos, html_info, pdf_info;
  bool ok = false;
};

Fixture& fixture() {
  static Fixture f = [] {
    Fixture x;
    x.dir = fs::path(env("HC_E2E_DIR", "e2e")) / "report";
    fs::remove_all(x.dir);
    fs::create_directories(x.dir);
    x.shots = env("HC_SCREENSHOT_DIR", (x.dir / "screenshots").c_str());
    fs::create_directories(x.shots);
    x.cli = env("HC_BIN_DIR", ".") + "/hydrocast-cli";
    x.campaign = x.dir / "small.hcdb";
    x.model = x.dir / "model.json";
    x.eval_json = x.dir / "evaluate.json";
    x.pos_json = x.dir / "position.json";
    x.html = x.dir / "report.html";
    x.pdf = x.dir / "report.pdf";
    auto must = [&](const std::string& c) {
      const CmdResult r = run(c, x.dir);
      if (r.code != 0) ADD_FAILURE() << c << " -> " << r.code << "\n" << r.err;
      return r;
    };
    if (must(x.cli + " simulate --strokes 45 --campaign " + x.campaign.string()).code) return x;
    if (must(x.cli + " train --campaign " + x.campaign.string() + " --search quick --preset lm --out " +
             x.model.string())
            .code)
      return x;
    CmdResult e =
        must(x.cli + " evaluate --json --campaign " + x.campaign.string() + " --model " + x.model.string());
    if (e.code) return x;
    x.ev = json::parse(e.out);
    CmdResult p = must(x.cli + " position --json --campaign " + x.campaign.string() + " --model " +
                       x.model.string() + " --conditions 3 --targets 100 --calibrate-conditions 24");
    if (p.code) return x;
    std::ofstream(x.pos_json) << p.out;
    x.pos = json::parse(p.out);
    const std::string base = x.cli + " report --json --campaign " + x.campaign.string() + " --model " +
                             x.model.string() + " --positioning " + x.pos_json.string();
    CmdResult h = must(base + " --out " + x.html.string());
    if (h.code) return x;
    x.html_info = json::parse(h.out);
    CmdResult d = must(base + " --out " + x.pdf.string());
    if (d.code) return x;
    x.pdf_info = json::parse(d.out);
    std::printf("report on a 45-stroke campaign: HTML %s\n                               PDF  %s\n",
                x.html_info.dump().c_str(), x.pdf_info.dump().c_str());
    x.ok = true;
    return x;
  }();
  return f;
}

// --- the HTML, parsed ---------------------------------------------------------

struct HtmlTable {
  std::string id, caption;
  std::vector<std::string> header;
  struct Td {
    std::string text, key, source;
    std::optional<std::string> value;
  };
  std::vector<std::vector<Td>> rows;
};

struct HtmlFigure {
  std::string id, kind;
  int series = 0;
  std::set<std::string> colours;  ///< stroke and fill colours in its SVG
  int paths = 0, texts = 0;
};

struct Html {
  std::vector<std::string> sections, section_titles;
  std::vector<HtmlTable> tables;
  std::vector<HtmlFigure> figures;
  std::string error;
};

Html parse_html(const std::string& text) {
  Html h;
  QXmlStreamReader r(QString::fromStdString(text));
  HtmlTable* table = nullptr;
  HtmlFigure* fig = nullptr;
  bool in_head = false, in_th = false, in_caption = false, in_h2 = false;
  std::vector<HtmlTable::Td> row;
  HtmlTable::Td td;
  bool in_td = false;
  while (!r.atEnd()) {
    r.readNext();
    const std::string name = r.name().toString().toStdString();
    if (r.isStartElement()) {
      const auto a = r.attributes();
      if (name == "section") h.sections.push_back(a.value("id").toString().toStdString());
      if (name == "h2") in_h2 = true;
      if (name == "table") {
        h.tables.emplace_back();
        table = &h.tables.back();
        table->id = a.value("id").toString().toStdString();
      }
      if (table && name == "thead") in_head = true;
      if (table && name == "caption") in_caption = true;
      if (table && name == "th") {
        in_th = true;
        table->header.emplace_back();
      }
      if (table && name == "tr" && !in_head) row.clear();
      if (table && name == "td") {
        in_td = true;
        td = {};
        td.key = a.value("data-key").toString().toStdString();
        td.source = a.value("data-source").toString().toStdString();
        if (a.hasAttribute("data-value")) td.value = a.value("data-value").toString().toStdString();
      }
      if (name == "figure") {
        h.figures.emplace_back();
        fig = &h.figures.back();
        fig->id = a.value("id").toString().toStdString();
        fig->kind = a.value("data-kind").toString().toStdString();
        fig->series = a.value("data-series").toInt();
      }
      if (fig) {
        for (const char* at : {"stroke", "fill"})
          if (a.hasAttribute(at)) fig->colours.insert(a.value(at).toString().toLower().toStdString());
        if (name == "path" || name == "polyline" || name == "rect" || name == "circle" || name == "ellipse")
          ++fig->paths;
        if (name == "text") ++fig->texts;
      }
    } else if (r.isEndElement()) {
      if (name == "h2") in_h2 = false;
      if (name == "thead") in_head = false;
      if (name == "caption") in_caption = false;
      if (name == "th") in_th = false;
      if (name == "td" && table) {
        in_td = false;
        row.push_back(td);
      }
      if (name == "tr" && table && !in_head) table->rows.push_back(row);
      if (name == "table") table = nullptr;
      if (name == "figure") fig = nullptr;
    } else if (r.isCharacters()) {
      const std::string t = r.text().toString().toStdString();
      if (in_h2) h.section_titles.push_back(t);
      if (in_caption) table->caption += t;
      if (in_th) table->header.back() += t;
      if (in_td) td.text += t;
    }
  }
  if (r.hasError()) h.error = r.errorString().toStdString() + " at line " + std::to_string(r.lineNumber());
  return h;
}

const HtmlTable* find_table(const Html& h, const std::string& id) {
  for (const auto& t : h.tables)
    if (t.id == id) return &t;
  return nullptr;
}

// decimals shown in a formatted number ("92.04" -> 2, "73666" -> 0)
int decimals(const std::string& s) {
  const auto dot = s.find('.');
  if (dot == std::string::npos) return 0;
  std::size_t n = 0;
  while (dot + 1 + n < s.size() && std::isdigit(static_cast<unsigned char>(s[dot + 1 + n]))) ++n;
  return static_cast<int>(n);
}

}  // namespace

TEST(Report, HtmlHasEverySectionTableAndChart) {
  Fixture& f = fixture();
  ASSERT_TRUE(f.ok);
  EXPECT_EQ(f.html_info["format"], "html");
  const Html h = parse_html(slurp(f.html));
  ASSERT_EQ(h.error, "") << "the HTML is not well-formed";
  // "phases": the paper protocol's strokes are labelled too (startup, steady)
  // what matters first (the verdict and the curves), the rig and the data behind them after
  const std::vector<std::string> sections = {
      "verdict",  "curves", "metrics",         "regimes",    "phases",  "scatter",    "rig",
      "campaign", "model",  "characteristics", "robustness", "runtime", "positioning"};
  EXPECT_EQ(h.sections, sections);
  EXPECT_EQ(h.section_titles.size(), sections.size());
  for (const char* id : {"verdict", "rig-geometry", "sensors", "campaign-conditions", "model-settings",
                         "picks", "pairs-stage2-table", "metrics", "metrics-measured", "regimes-table",
                         "robustness-table", "runtime-cascade", "runtime-ensemble", "positioning-measured",
                         "positioning-true", "phases-table", "phases-table-true"}) {
    const HtmlTable* t = find_table(h, id);
    ASSERT_NE(t, nullptr) << "table " << id;
    EXPECT_FALSE(t->caption.empty()) << id;
    EXPECT_FALSE(t->rows.empty()) << id;
    for (const auto& row : t->rows) EXPECT_EQ(row.size(), t->header.size()) << id;
  }
  // the rig and the campaign as made: the paper's cylinder, 45 valid strokes
  auto value_of = [&](const char* table, const std::string& label) -> std::string {
    for (const auto& row : find_table(h, table)->rows)
      if (!row.empty() && row[0].text == label) return row[1].text;
    return "(missing " + label + ")";
  };
  EXPECT_EQ(value_of("rig-geometry", "bore"), "50.0 mm");
  EXPECT_EQ(value_of("rig-geometry", "rod"), "28.0 mm");
  EXPECT_EQ(value_of("rig-geometry", "stroke"), "250.0 mm");
  EXPECT_EQ(value_of("campaign-conditions", "strokes complete (valid)"), "45");
  EXPECT_EQ(value_of("campaign-conditions", "strokes aborted"), "0");
  EXPECT_EQ(find_table(h, "sensors")->rows.size(), 5u);
  // node picks beside the paper's 12 / (9, 10) / 8
  const HtmlTable* picks = find_table(h, "picks");
  ASSERT_GE(picks->rows.size(), 3u);
  EXPECT_EQ(picks->rows[0][4].text, "12");
  EXPECT_EQ(picks->rows[1][4].text, "(9, 10)");
  EXPECT_EQ(picks->rows[2][4].text, "8");
  // quick search: 3 x 3 stage-2 pairs
  EXPECT_EQ(find_table(h, "pairs-stage2-table")->rows.size(), 9u);

  std::map<std::string, const HtmlFigure*> figs;
  for (const auto& fg : h.figures) figs[fg.id] = &fg;
  for (const char* id : {"chart-cv-stage1", "chart-cv-stage2", "chart-pairs-stage2", "chart-cv-stage3",
                         "chart-regimes", "chart-phases", "chart-scatter", "chart-robustness",
                         "chart-positioning", "chart-positioning-load", "chart-positioning-flow"})
    EXPECT_TRUE(figs.count(id)) << "figure " << id;
  // 27 training strokes: enough conditions for the stopping-delay map, which the report names
  EXPECT_EQ(f.pos.value("delay_mode", ""), "map");
  EXPECT_TRUE(f.pos["calibration"]["delay_map"].value("fitted", false));
  int curves = 0;
  for (const auto& fg : h.figures) curves += fg.id.rfind("chart-curve-", 0) == 0;
  EXPECT_EQ(curves, 3);
}

TEST(Report, HtmlNumbersEqualEvaluateJson) {
  Fixture& f = fixture();
  ASSERT_TRUE(f.ok);
  const Html h = parse_html(slurp(f.html));
  ASSERT_EQ(h.error, "");
  std::set<std::string> keys;
  int checked = 0;
  for (const auto& t : h.tables)
    for (const auto& row : t.rows)
      for (const auto& td : row) {
        if (td.key.empty()) continue;
        SCOPED_TRACE(t.id + " " + td.source + ":" + td.key);
        const json& src = td.source == "position" ? f.pos : f.ev;
        ASSERT_TRUE(td.source == "evaluate" || td.source == "position");
        const json::json_pointer p(td.key);
        ASSERT_TRUE(src.contains(p));
        ASSERT_TRUE(td.value.has_value());
        const double want = src.at(p).get<double>();
        EXPECT_EQ(std::strtod(td.value->c_str(), nullptr), want);  // full value, bit for bit
        // and the text shows it rounded to its decimals
        const double shown = std::strtod(td.text.c_str(), nullptr);
        EXPECT_LE(std::abs(shown - want),
                  0.5 * std::pow(10.0, -decimals(td.text)) * (1 + 1e-9) + 1e-12 * std::abs(want))
            << td.text;
        if (td.source == "evaluate") keys.insert(td.key);
        ++checked;
      }
  // every model and every metric of evaluate --json is in the tables
  for (const auto& [name, m] : f.ev["models"].items())
    for (const char* k :
         {"mae_um", "rmse_um", "max_um", "r2", "mae_pct_stroke", "rmse_pct_stroke", "max_pct_stroke"}) {
      EXPECT_TRUE(keys.count("/models/" + name + "/" + k)) << name << " " << k;
      EXPECT_TRUE(keys.count("/models/" + name + "/measured/" + k)) << name << " measured " << k;
      if (std::string(k) == "r2" || std::string(k) == "rmse_um" || std::string(k) == "mae_um") {
        for (const char* g : {"low", "mid", "high"}) {
          EXPECT_TRUE(keys.count("/models/" + name + "/regimes/" + g + "/" + k))
              << name << " " << g << " " << k;
        }
      }
    }
  for (const auto& [lv, v] : f.ev["robustness"].items()) EXPECT_TRUE(keys.count("/robustness/" + lv)) << lv;
  EXPECT_EQ(f.ev["models"].size(), 6u);
  std::printf("%d numbers of the HTML checked against evaluate --json and position --json\n", checked);
  EXPECT_GT(checked, 150);
}

TEST(Report, HtmlChartsHoldTheirSeries) {
  Fixture& f = fixture();
  ASSERT_TRUE(f.ok);
  const Html h = parse_html(slurp(f.html));
  ASSERT_EQ(h.error, "");
  ASSERT_FALSE(h.figures.empty());
  for (const auto& fg : h.figures) {
    SCOPED_TRACE(fg.id);
    EXPECT_GT(fg.texts, 4) << "axis labels and title as text";
    if (fg.kind == "heatmap") {
      std::set<std::string> fills;
      for (const auto& c : fg.colours) fills.insert(c);
      EXPECT_GE(fills.size(), 9u) << "cells and colour bar in many colours";
      continue;
    }
    ASSERT_GE(fg.series, 1);
    int found = 0;
    for (int k = 0; k < fg.series && k < static_cast<int>(kSeries.size()); ++k)
      found += fg.colours.count(kSeries[static_cast<std::size_t>(k)].name().toStdString()) > 0;
    EXPECT_EQ(found, std::min<int>(fg.series, static_cast<int>(kSeries.size())));
    EXPECT_GT(fg.paths, 2);
  }
}

TEST(Report, PdfPagesTextAndDrawnCharts) {
  Fixture& f = fixture();
  ASSERT_TRUE(f.ok);
  EXPECT_EQ(f.pdf_info["format"], "pdf");
  const CmdResult info = run("pdfinfo " + f.pdf.string(), f.dir);
  ASSERT_EQ(info.code, 0) << info.err;
  const QRegularExpressionMatch m =
      QRegularExpression(R"(Pages:\s+(\d+))").match(QString::fromStdString(info.out));
  ASSERT_TRUE(m.hasMatch()) << info.out;
  const int pages = m.captured(1).toInt();
  EXPECT_EQ(pages, f.pdf_info["pages"].get<int>());
  EXPECT_GE(pages, 5);
  EXPECT_NE(info.out.find("(A4)"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("HydroCast"), std::string::npos) << "title and creator";

  const CmdResult text = run("pdftotext -layout " + f.pdf.string() + " -", f.dir);
  ASSERT_EQ(text.code, 0) << text.err;
  for (const char* title : {"HydroCast report", "Rig and sensors", "Campaign", "Model",
                            "Metrics on the test strokes", "Errors per operating regime",
                            "Predicted against measured displacement", "Error scatter over the test strokes",
                            "Robustness", "Runtime and lead time", "Predictive valve closing"})
    EXPECT_NE(text.out.find(title), std::string::npos) << title;
  for (int p = 1; p <= pages; ++p) {
    const std::string label = "page " + std::to_string(p) + " of " + std::to_string(pages);
    EXPECT_NE(text.out.find(label), std::string::npos) << label;
  }
  // the metric figures as text, formatted as the HTML shows them
  char b[64];
  for (const char* model : {"cascade", "ensemble", "kinematic"}) {
    std::snprintf(b, sizeof b, "%.2f", f.ev["models"][model]["rmse_um"].get<double>());
    EXPECT_NE(text.out.find(b), std::string::npos) << model << " RMSE " << b;
  }
  std::snprintf(b, sizeof b, "%.8f", f.ev["models"]["cascade"]["r2"].get<double>());
  EXPECT_NE(text.out.find(b), std::string::npos) << "cascade R² " << b;

  // charts as vectors (no raster image in the file), text in embedded fonts
  const CmdResult images = run("pdfimages -list " + f.pdf.string(), f.dir);
  ASSERT_EQ(images.code, 0) << images.err;
  int image_lines = 0;
  for (std::size_t at = images.out.find('\n'); at != std::string::npos; at = images.out.find('\n', at + 1))
    ++image_lines;
  EXPECT_EQ(image_lines, 2) << "only the header of pdfimages' list:\n" << images.out;
  const CmdResult fonts = run("pdffonts " + f.pdf.string(), f.dir);
  EXPECT_NE(fonts.out.find("DejaVuSans"), std::string::npos) << fonts.out;
  EXPECT_EQ(fonts.out.find(" no  no "), std::string::npos) << "a font not embedded:\n" << fonts.out;

  // pages to images
  for (const auto& e : fs::directory_iterator(f.shots))
    if (e.path().filename().string().rfind("report-", 0) == 0) fs::remove(e.path());
  const CmdResult ppm =
      run("pdftoppm -r 80 -png " + f.pdf.string() + " " + (f.shots / "report").string(), f.dir);
  ASSERT_EQ(ppm.code, 0) << ppm.err;
  std::vector<fs::path> pngs;
  for (const auto& e : fs::directory_iterator(f.shots))
    if (e.path().filename().string().rfind("report-", 0) == 0) pngs.push_back(e.path());
  std::sort(pngs.begin(), pngs.end());
  ASSERT_EQ(static_cast<int>(pngs.size()), pages);

  // a page with a chart title holds pixels of the first series colour
  int chart_pages = 0;
  for (int p = 1; p <= pages; ++p) {
    const CmdResult pt =
        run("pdftotext -f " + std::to_string(p) + " -l " + std::to_string(p) + " " + f.pdf.string() + " -",
            f.dir);
    bool has_chart = false;  // a chart title of a line, scatter or bar chart on the page
    for (const char* t : {"CV error over hidden nodes", "RMSE per regime", "Displacement, stroke",
                          "Prediction error, stroke", "Prediction error against displacement",
                          "Mean output error against input noise", "Mean |stop error|"})
      has_chart = has_chart || pt.out.find(t) != std::string::npos;
    const QImage img(QString::fromStdString(pngs[static_cast<std::size_t>(p - 1)].string()));
    ASSERT_FALSE(img.isNull()) << pngs[static_cast<std::size_t>(p - 1)];
    std::array<long, kSeries.size()> n{};
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) {
        const QColor c = img.pixelColor(x, y);
        for (std::size_t k = 0; k < kSeries.size(); ++k)
          if (std::abs(c.red() - kSeries[k].red()) <= 12 && std::abs(c.green() - kSeries[k].green()) <= 12 &&
              std::abs(c.blue() - kSeries[k].blue()) <= 12)
            ++n[k];
      }
    std::printf("page %d: %s, series-colour pixels %ld %ld %ld %ld %ld %ld\n", p,
                has_chart ? "chart" : "no chart", n[0], n[1], n[2], n[3], n[4], n[5]);
    if (has_chart) {
      ++chart_pages;
      EXPECT_GT(n[0], 60) << "page " << p << ": the first series is not drawn";
    }
  }
  EXPECT_GE(chart_pages, 4);
}

TEST(Report, BadInputGivesClearErrorsAndNoFile) {
  Fixture& f = fixture();
  ASSERT_TRUE(f.ok);
  const std::string base =
      f.cli + " report --campaign " + f.campaign.string() + " --model " + f.model.string();
  {
    const fs::path out = f.dir / "report.docx";
    const CmdResult r = run(base + " --out " + out.string(), f.dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("unknown extension '.docx'"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  {
    const fs::path out = f.dir / "none.html";
    const CmdResult r = run(f.cli + " report --campaign " + (f.dir / "missing.hcdb").string() + " --model " +
                                f.model.string() + " --out " + out.string(),
                            f.dir);
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("campaign '"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("missing.hcdb"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  {
    const fs::path bad = f.dir / "bad-model.json";
    std::ofstream(bad) << "{ not json";
    const fs::path out = f.dir / "none.pdf";
    const CmdResult r = run(f.cli + " report --campaign " + f.campaign.string() + " --model " + bad.string() +
                                " --out " + out.string(),
                            f.dir);
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("model '"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out.string() + ".part"));
  }
  {
    // a campaign of another rig: the model does not belong to it
    const fs::path other = f.dir / "worn.hcdb";
    const CmdResult s = run(f.cli + " simulate --strokes 3 --rig " + env("HC_SOURCE_DIR", ".") +
                                "/resources/rigs/worn-seal.json --campaign " + other.string(),
                            f.dir);
    ASSERT_EQ(s.code, 0) << s.err;
    const fs::path out = f.dir / "none.html";
    const CmdResult r = run(f.cli + " report --campaign " + other.string() + " --model " + f.model.string() +
                                " --out " + out.string(),
                            f.dir);
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("does not belong to campaign"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  {
    const fs::path bad = f.dir / "bad-position.json";
    std::ofstream(bad) << "[1, 2]";
    const fs::path out = f.dir / "none.html";
    const CmdResult r = run(base + " --positioning " + bad.string() + " --out " + out.string(), f.dir);
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("positioning file"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  {
    const fs::path out = f.dir / "no-such-folder" / "r.pdf";
    const CmdResult r = run(base + " --out " + out.string(), f.dir);
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  }
}
