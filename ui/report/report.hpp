// SPDX-License-Identifier: GPL-3.0-or-later
// The HydroCast report model: a campaign and a model file turned into one
// document of sections, tables (every number with the JSON pointer into
// `hydrocast-cli evaluate --json` it came from), paragraphs and chart
// descriptions (report/chart.hpp): rig and sensors, the campaign's
// conditions, the model and its node search, metrics against every
// baseline, per-regime errors, predicted against measured displacement,
// error scatter, robustness, runtime table, positioning. No widgets and no
// painting here: report_writer.hpp lays it out as HTML or PDF pages and the
// results view shows it on screen. See docs/report.md.
#pragma once

#include <QString>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "data/sample.hpp"
#include "report/chart.hpp"

namespace hydrocast::report {

/// A report cannot be made or written; the message says what and where.
struct ReportError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One table cell: the text shown and, for a number, its full value and the
/// JSON pointer into `hydrocast-cli evaluate --json` it was taken from.
struct Cell {
  QString text;
  std::optional<double> value;
  QString key;  ///< JSON pointer into the source, e.g. "/models/cascade/rmse_um"; empty when none
  bool strong = false;
  /// The document `key` points into: "evaluate" (`hydrocast-cli evaluate --json`) or
  /// "position" (the positioning file, `hydrocast-cli position --json`).
  QString source = QStringLiteral("evaluate");
};

struct Table {
  QString id;
  QString caption;
  std::vector<QString> header;
  std::vector<std::vector<Cell>> rows;
};

struct Block {
  enum class Kind { paragraph, table, chart };
  Kind kind = Kind::paragraph;
  QString text;  ///< paragraph
  Table table;
  Chart chart;
  double chart_height = 0.42;  ///< chart height / width

  static Block paragraph(QString text) {
    Block b;
    b.text = std::move(text);
    return b;
  }
  static Block of_table(Table t) {
    Block b;
    b.kind = Kind::table;
    b.table = std::move(t);
    return b;
  }
  /// A chart `height` times as high as it is wide.
  static Block of_chart(Chart c, double height = 0.42) {
    Block b;
    b.kind = Kind::chart;
    b.chart = std::move(c);
    b.chart_height = height;
    return b;
  }
};

/// The model's text from the core's UTF-8 strings.
inline QString to_qstring(const std::string& s) { return QString::fromStdString(s); }

struct Section {
  QString id;
  QString title;
  std::vector<Block> blocks;
};

/// One test stroke's predicted-against-measured and error charts (the results view's stroke picker).
struct StrokeCurves {
  int id = -1;  ///< the stroke's id in the campaign
  double load_pa = 0, flow_m3s = 0, temp_c = 0;
  QString scenario;  ///< its disturbance scenario (empty: none)
  Chart curve, error;
  /// A run of samples in one labelled phase, in the charts' time (since the stroke's start) [s].
  struct PhaseSpan {
    Phase phase = Phase::unknown;
    double t0 = 0, t1 = 0;
  };
  std::vector<PhaseSpan> phases;  ///< in time order; empty where the campaign labels none
};

struct Report {
  QString title;
  QString created_utc;                             ///< ISO 8601
  QString version;                                 ///< HydroCast version
  QString language = QStringLiteral("en");         ///< BCP 47 code of the text (HTML lang)
  std::vector<std::pair<QString, QString>> facts;  ///< key/value lines under the title
  std::vector<Section> sections;
  /// The test strokes' curves: every one with ReportInputs::all_stroke_curves (a viewer's picker),
  /// otherwise those the pages show.
  std::vector<StrokeCurves> stroke_curves;
};

struct ReportInputs {
  std::filesystem::path campaign;                    ///< .hcdb
  std::filesystem::path model;                       ///< model file (.json)
  std::optional<std::filesystem::path> positioning;  ///< `hydrocast-cli position --json` output
  int robustness_repetitions = 100;                  ///< as `evaluate --repetitions`
  int plotted_strokes = 3;                           ///< test strokes drawn as curves
  /// Every test stroke's curves into Report::stroke_curves (a viewer's picker); otherwise the plotted ones.
  bool all_stroke_curves = false;
  int max_scatter_points = 2500;  ///< per series of the error scatter
  /// progress(fraction 0..1, what); return false to cancel (ReportError "cancelled").
  std::function<bool(double, const std::string&)> progress;
};

/// Loads, evaluates and lays out the report. Throws ReportError (unreadable
/// file, model and campaign that do not belong together, bad positioning file).
Report build_report(const ReportInputs& in);

}  // namespace hydrocast::report
