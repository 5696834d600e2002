// SPDX-License-Identifier: GPL-3.0-or-later
// build_report: the sections of tables and charts of the report model, laid
// out from what report_data.hpp loads and report_analysis.hpp computes.
#include <QDateTime>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "data/campaign_store.hpp"
#include "eval/baselines.hpp"
#include "eval/dataset.hpp"
#include "eval/pipeline.hpp"
#include "eval/summary.hpp"
#include "numeric/line_fit.hpp"
#include "predict/model_file.hpp"
#include "report/report.hpp"
#include "report/report_analysis.hpp"
#include "report/report_data.hpp"

#ifndef HC_VERSION
#define HC_VERSION "unknown"
#endif

namespace hydrocast::report {
namespace {

using nlohmann::json;

QString fmt(double v, const char* f) {
  if (!std::isfinite(v)) return QStringLiteral("–");
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return QString::fromUtf8(b);
}

Cell text_cell(const QString& t, bool strong = false) {
  Cell c;
  c.text = t;
  c.strong = strong;
  return c;
}
Cell num_cell(double v, const char* f, const QString& key = {}) {
  Cell c;
  c.text = fmt(v, f);
  c.value = v;
  c.key = key;
  return c;
}
/// A number taken from the evaluation JSON at pointer `ptr`.
Cell eval_cell(const json& ev, const std::string& ptr, const char* f) {
  const json::json_pointer jp(ptr);
  if (!ev.contains(jp) || !ev.at(jp).is_number()) return text_cell(QStringLiteral("–"));
  return num_cell(ev.at(jp).get<double>(), f, to_qstring(ptr));
}

const char* model_label(const std::string& n) {
  static const std::map<std::string, const char*> names = {
      {"cascade", "three-stage cascade"}, {"ensemble", "regime ensemble"},
      {"single_bp", "single BP network"}, {"kinematic", "kinematic (x0 + v·Δt)"},
      {"eq17", "eq. 17, identified"},     {"oracle", "physics oracle"}};
  auto it = names.find(n);
  return it == names.end() ? n.c_str() : it->second;
}
const std::vector<std::string> kModelOrder = {"cascade",   "ensemble", "single_bp",
                                              "kinematic", "eq17",     "oracle"};

std::vector<std::string> models_in(const json& ev) {
  std::vector<std::string> out;
  for (const auto& n : kModelOrder)
    if (ev["models"].contains(n)) out.push_back(n);
  for (const auto& [n, v] : ev["models"].items())
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  return out;
}

QString nodes_text(const std::vector<int>& h) {
  QStringList s;
  for (int v : h) s << QString::number(v);
  return s.size() == 1 ? s[0] : "(" + s.join(", ") + ")";
}

QString channel_name(Channel c) {
  switch (c) {
    case Channel::pn:
      return QStringLiteral("cap-side pressure pn");
    case Channel::pr:
      return QStringLiteral("rod-side pressure pr");
    case Channel::qs:
      return QStringLiteral("inlet flow Qs");
    case Channel::temp:
      return QStringLiteral("oil temperature T");
    case Channel::x:
      return QStringLiteral("displacement x");
  }
  return {};
}

QString unit_shown(const std::string& u) { return u == "degC" ? QStringLiteral("°C") : to_qstring(u); }

struct Stage {
  const char* key;
  const char* title;
  const char* fig;
};

// --- sections ----------------------------------------------------------------

Section rig_section(const eval::CampaignData& data, const std::vector<SensorInfo>& info) {
  Section s{QStringLiteral("rig"), QStringLiteral("Rig and sensors"), {}};
  const auto& r = data.rig;
  Table t{QStringLiteral("rig-geometry"), QStringLiteral("Test cylinder 12"), {"quantity", "value"}, {}};
  t.rows.push_back({text_cell("rig id"), text_cell(to_qstring(r.id))});
  if (!r.name.empty()) t.rows.push_back({text_cell("name"), text_cell(to_qstring(r.name))});
  t.rows.push_back({text_cell("bore"), num_cell(r.cylinder.bore * 1e3, "%.1f mm")});
  t.rows.push_back({text_cell("rod"), num_cell(r.cylinder.rod * 1e3, "%.1f mm")});
  t.rows.push_back({text_cell("stroke"), num_cell(r.cylinder.stroke * 1e3, "%.1f mm")});
  t.rows.push_back({text_cell("piston area S0"), num_cell(r.piston_area() * 1e4, "%.3f cm²")});
  t.rows.push_back({text_cell("sample period"), num_cell(data.sample_period * 1e3, "%.1f ms")});
  s.blocks.push_back(Block::of_table(t));

  Table c{QStringLiteral("sensors"),
          QStringLiteral("Sensors and their calibration (accuracy, noise and linearity as % of full scale)"),
          {"channel", "unit", "range", "resolution", "accuracy % FS", "noise % FS", "linearity % FS",
           "lag ms", "serial", "calibrated", "zero", "span"},
          {}};
  for (int k = 0; k < kChannelCount; ++k) {
    const Channel ch = static_cast<Channel>(k);
    const auto& sc = r.sensor(ch);
    const QString u = unit_shown(sc.unit);
    const double res = sc.resolution > 0
                           ? sc.resolution
                           : (sc.bits > 0 ? (sc.range_hi - sc.range_lo) / std::pow(2.0, sc.bits) : NAN);
    const SensorInfo* si = nullptr;
    for (const auto& i : info)
      if (i.channel == ch) si = &i;
    c.rows.push_back(
        {text_cell(channel_name(ch)), text_cell(u),
         text_cell(fmt(sc.range_lo, "%g") + " – " + fmt(sc.range_hi, "%g") + " " + u), num_cell(res, "%.4g"),
         num_cell(sc.accuracy_fs * 100, "%.3g"), num_cell(sc.noise_fs * 100, "%.3g"),
         num_cell(sc.linearity_fs * 100, "%.3g"), num_cell(sc.time_constant * 1e3, "%.4g"),
         text_cell(to_qstring(si && !si->serial.empty() ? si->serial : sc.serial)),
         text_cell(
             to_qstring(si && !si->calibration_date.empty() ? si->calibration_date : sc.calibration_date)),
         si ? num_cell(si->zero, "%.4g") : text_cell("–"), si ? num_cell(si->span, "%.6g") : text_cell("–")});
  }
  s.blocks.push_back(Block::of_table(c));
  s.blocks.push_back(Block::paragraph(QStringLiteral(
      "Resolution is in the channel's unit; zero (offset, channel unit) and span (gain) are the calibration "
      "stored with the campaign.")));
  return s;
}

Section campaign_section(const std::filesystem::path& path, const std::vector<Stroke>& all,
                         const eval::CampaignData& data, const std::map<std::string, std::string>& meta) {
  Section s{QStringLiteral("campaign"), QStringLiteral("Campaign"), {}};
  std::map<std::string, int> status;
  std::set<double> loads, flows, temps;
  for (const Stroke& st : all) {
    status[std::string(to_string(st.status))]++;
    if (std::isfinite(st.condition.load_pa)) loads.insert(st.condition.load_pa);
    if (std::isfinite(st.condition.flow_m3s)) flows.insert(st.condition.flow_m3s);
    if (std::isfinite(st.condition.temp_c)) temps.insert(st.condition.temp_c);
  }
  std::size_t samples = 0;
  for (const auto& st : data.strokes) samples += st.size();
  auto range_text = [](const std::set<double>& v, double scale, const char* f, const QString& unit) {
    if (v.empty()) return QStringLiteral("–");
    QString t = fmt(*v.begin() * scale, f) + " – " + fmt(*v.rbegin() * scale, f) + " " + unit;
    return t + " (" + QString::number(v.size()) + " values)";
  };
  Table t{QStringLiteral("campaign-conditions"),
          QStringLiteral("Conditions and strokes"),
          {"quantity", "value"},
          {}};
  t.rows.push_back({text_cell("file"), text_cell(to_qstring(path.filename().string()))});
  for (const char* k : {"created_utc", "source", "seed"}) {
    auto it = meta.find(k);
    if (it != meta.end()) t.rows.push_back({text_cell(k), text_cell(to_qstring(it->second))});
  }
  t.rows.push_back(
      {text_cell("load pressure (relief valve 25)"), text_cell(range_text(loads, 1e-6, "%.2f", "MPa"))});
  t.rows.push_back({text_cell("inlet flow set point"), text_cell(range_text(flows, 6e4, "%.2f", "L/min"))});
  t.rows.push_back({text_cell("oil temperature set point"), text_cell(range_text(temps, 1.0, "%.1f", "°C"))});
  t.rows.push_back({text_cell("strokes recorded"), num_cell(static_cast<double>(all.size()), "%.0f")});
  for (const char* k : {"complete", "aborted", "rejected", "recording"})
    t.rows.push_back({text_cell(QString("strokes ") + k + (std::string(k) == "complete" ? " (valid)" : "")),
                      num_cell(status[k], "%.0f")});
  t.rows.push_back(
      {text_cell("samples of complete strokes"), num_cell(static_cast<double>(samples), "%.0f")});
  t.rows.push_back(
      {text_cell("true displacement recorded"), text_cell(data.has_truth ? "yes (simulated)" : "no")});
  s.blocks.push_back(Block::of_table(t));
  return s;
}

Chart cv_chart(const eval::StageSearch& sr, const Stage& st, const QString& unit, double scale) {
  Chart c;
  c.id = QString("cv-") + st.key;
  c.title = QString("CV error over hidden nodes, ") + st.title + " (as the paper's " + st.fig + ")";
  c.x = {"hidden nodes", "", false, {}, {}};
  c.y = {"CV RMSE", unit, false, {}, {}};
  Series s{"CV RMSE", {}, Series::Style::line_points, {}};
  for (const auto& p : sr.points)
    if (p.hidden.size() == 1 && !p.rmse.empty()) s.points.emplace_back(p.hidden[0], p.rmse[0] * scale);
  std::sort(s.points.begin(), s.points.end(),
            [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
  c.series.push_back(s);
  return c;
}

Section model_section(const predict::Model& m, const eval::ModelSummary& sum,
                      const std::filesystem::path& path) {
  Section s{QStringLiteral("model"), QStringLiteral("Model"), {}};
  Table t{
      QStringLiteral("model-settings"), QStringLiteral("Model file and training"), {"quantity", "value"}, {}};
  t.rows.push_back({text_cell("file"), text_cell(to_qstring(path.filename().string()))});
  t.rows.push_back({text_cell("prediction horizon t1 − t0"), num_cell(m.horizon * 1e3, "%.0f ms")});
  t.rows.push_back({text_cell("dx feature window"), num_cell(m.window * 1e3, "%.0f ms")});
  t.rows.push_back({text_cell("row stride"), num_cell(m.stride * 1e3, "%.0f ms")});
  t.rows.push_back({text_cell("trainer"), text_cell(to_qstring(m.trainer))});
  if (!sum.search.empty())
    t.rows.push_back({text_cell("node search"),
                      text_cell(to_qstring(sum.search) + ", " + QString::number(sum.folds) + " folds")});
  if (sum.rows) {
    const eval::RowsSummary& r = *sum.rows;
    t.rows.push_back({text_cell("stage-1 flow target"),
                      text_cell(to_qstring(eval::to_string(r.settings.flow_target)) + ", lag " +
                                fmt(r.settings.lag * r.sample_period * 1e3, "%.0f ms"))});
    t.rows.push_back({text_cell("training rows"), num_cell(static_cast<double>(r.train_rows), "%.0f")});
  }
  if (sum.split)
    t.rows.push_back({text_cell("strokes train / validation / test"),
                      text_cell(QString::number(sum.split->train.size()) + " / " +
                                QString::number(sum.split->validation.size()) + " / " +
                                QString::number(sum.split->test.size()))});
  t.rows.push_back(
      {text_cell("regime rule"), text_cell(to_qstring(m.ensemble.rule.variable) + " terciles " +
                                           fmt(m.ensemble.rule.thresholds[0] * 1e-6, "%.3f") + ", " +
                                           fmt(m.ensemble.rule.thresholds[1] * 1e-6, "%.3f") +
                                           (m.ensemble.rule.variable == "pn" ? " MPa" : ""))});
  t.rows.push_back({text_cell("best on validation strokes"), text_cell(to_qstring(m.best))});
  if (sum.train_seconds > 0)
    t.rows.push_back({text_cell("training time"), num_cell(sum.train_seconds, "%.1f s")});
  s.blocks.push_back(Block::of_table(t));

  if (!sum.picks.empty()) {
    const auto& pk = sum.picks;
    const auto& reported = eval::paper_reported_picks();
    Table p{QStringLiteral("picks"),
            QStringLiteral("Hidden nodes per stage: picks of the node search against the paper's"),
            {"stage", "paper rule", "fewest-nodes rule", "used", "paper reported"},
            {}};
    const std::vector<std::pair<std::string, QString>> stages = {{"stage1", "stage 1: flow"},
                                                                 {"stage2", "stage 2: state"},
                                                                 {"stage3", "stage 3: displacement"},
                                                                 {"single_bp", "single BP"}};
    for (const auto& [k, name] : stages) {
      const auto it = pk.find(k);
      if (it == pk.end()) continue;
      const auto rep = reported.find(k);
      p.rows.push_back({text_cell(name), text_cell(nodes_text(it->second.paper_rule)),
                        text_cell(nodes_text(it->second.fewest_rule)),
                        text_cell(nodes_text(it->second.used), true),
                        text_cell(rep == reported.end() ? QStringLiteral("–") : nodes_text(rep->second))});
    }
    s.blocks.push_back(Block::of_table(p));
  }
  const auto& sr = sum.search_results;
  const std::vector<int> used2 = sum.picks.count("stage2") ? sum.picks.at("stage2").used : std::vector<int>{};
  {
    if (sr.count("stage1"))
      s.blocks.push_back(Block::of_chart(
          cv_chart(sr.at("stage1"), {"stage1", "stage 1 (flow Qs)", "Fig. 8"}, "L/min", 6e4), 0.36));
    if (sr.count("stage2")) {
      // CV error over the second layer, one curve per first layer (Fig. 9) and the pair map (Table 1)
      const auto& pts = sr.at("stage2").points;
      std::set<int> l1, l2;
      for (const auto& pt : pts)
        if (pt.hidden.size() == 2) l1.insert(pt.hidden[0]), l2.insert(pt.hidden[1]);
      Chart c;
      c.id = "cv-stage2";
      c.title = "CV error over hidden nodes, stage 2 (state; as the paper's Fig. 9)";
      c.x = {"second-layer nodes", "", false, {}, {}};
      c.y = {"normalised CV RMSE", "% of range", false, {}, {}};
      for (int a : l1) {
        Series se{QString("first layer %1").arg(a), {}, Series::Style::line_points, {}};
        for (const auto& pt : pts)
          if (pt.hidden.size() == 2 && pt.hidden[0] == a)
            se.points.emplace_back(pt.hidden[1], std::sqrt(pt.score) * 100);
        std::sort(se.points.begin(), se.points.end(),
                  [](const QPointF& x, const QPointF& y) { return x.x() < y.x(); });
        c.series.push_back(se);
      }
      s.blocks.push_back(Block::of_chart(c, 0.36));
      Chart h;
      h.kind = Chart::Kind::heatmap;
      h.id = "pairs-stage2";
      h.title = "Stage-2 node pairs: normalised CV RMSE (as the paper's Table 1; outlined: the pick used)";
      h.x = {"second-layer nodes", "", false, {}, {}};
      h.y = {"first-layer nodes", "", false, {}, {}};
      h.cell_unit = "%";
      const std::vector<int> v1(l1.begin(), l1.end()), v2(l2.begin(), l2.end());
      for (int b : v2) h.categories.push_back(QString::number(b));
      for (int a : v1) h.rows.push_back(QString::number(a));
      h.cells.assign(v1.size(), std::vector<double>(v2.size(), NAN));
      for (const auto& pt : pts) {
        if (pt.hidden.size() != 2) continue;
        const auto i = std::find(v1.begin(), v1.end(), pt.hidden[0]) - v1.begin();
        const auto k = std::find(v2.begin(), v2.end(), pt.hidden[1]) - v2.begin();
        h.cells[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] = std::sqrt(pt.score) * 100;
      }
      {
        const auto& u = used2;
        if (u.size() == 2) {
          const auto i = std::find(v1.begin(), v1.end(), u[0]) - v1.begin();
          const auto k = std::find(v2.begin(), v2.end(), u[1]) - v2.begin();
          if (i < static_cast<long>(v1.size()) && k < static_cast<long>(v2.size()))
            h.marked = QPointF(static_cast<double>(k), static_cast<double>(i));
        }
      }
      s.blocks.push_back(Block::of_chart(h, std::min(0.75, 0.12 + 0.07 * static_cast<double>(v1.size()))));
      Table tp{QStringLiteral("pairs-stage2-table"),
               QStringLiteral("Stage-2 node pairs: CV RMSE of each output (Table 1)"),
               {"nodes", "pn1 kPa", "pr1 kPa", "Δp1 kPa", "T1 °C", "Qs1 L/min", "mean normalised %"},
               {}};
      const double scale[5] = {1e-3, 1e-3, 1e-3, 1.0, 6e4};
      for (const auto& pt : pts) {
        if (pt.hidden.size() != 2 || pt.rmse.size() < 5) continue;
        std::vector<Cell> row = {text_cell(nodes_text(pt.hidden), pt.hidden == used2)};
        for (std::size_t o = 0; o < 5; ++o)
          row.push_back(num_cell(pt.rmse[o] * scale[o], o == 4 ? "%.4f" : "%.3f"));
        row.push_back(num_cell(std::sqrt(pt.score) * 100, "%.3f"));
        tp.rows.push_back(row);
      }
      s.blocks.push_back(Block::of_table(tp));
    }
    if (sr.count("stage3"))
      s.blocks.push_back(Block::of_chart(
          cv_chart(sr.at("stage3"), {"stage3", "stage 3 (displacement x1)", "Fig. 13"}, "µm", 1e6), 0.36));
  }
  return s;
}

/// The first section: what the model is worth, in one table and one line
/// (the best model on validation against the kinematic extrapolation and the
/// physics oracle, on the test strokes).
Section verdict_section(const json& ev) {
  Section s{QStringLiteral("verdict"), QStringLiteral("Verdict"), {}};
  const std::string best = ev["best"].get<std::string>();
  const bool truth = ev.value("truth_available", false);
  Table t{
      QStringLiteral("verdict"),
      QStringLiteral("The best model on the validation strokes beside the baselines, on the test strokes"),
      {"model", "RMSE µm, measured", "RMSE µm, true", "RMSE % stroke, measured", "max µm, measured"},
      {}};
  // the best, then the paper's contest (cascade, single BP) and the baselines
  std::vector<std::string> rows = {best};
  for (const char* n : {"cascade", "single_bp", "kinematic", "oracle"})
    if (best != n && ev["models"].contains(n)) rows.push_back(n);
  for (const auto& n : rows) {
    const std::string base = "/models/" + n;
    t.rows.push_back({text_cell(model_label(n), n == best), eval_cell(ev, base + "/measured/rmse_um", "%.2f"),
                      truth ? eval_cell(ev, base + "/rmse_um", "%.2f") : text_cell(QStringLiteral("–")),
                      eval_cell(ev, base + "/measured/rmse_pct_stroke", "%.5f"),
                      eval_cell(ev, base + "/measured/max_um", "%.1f")});
  }
  s.blocks.push_back(Block::of_table(t));
  const json::json_pointer bm("/models/" + best + "/measured/rmse_um"),
      km("/models/kinematic/measured/rmse_um");
  const double res = ev["sensor"]["resolution_um"].get<double>();
  if (best == "kinematic" && ev.contains(km))
    s.blocks.push_back(Block::paragraph(
        QString("No learned model beats the kinematic extrapolation x0 + v·h on the validation "
                "strokes: it predicts the measured displacement one horizon ahead with %1 µm "
                "RMSE; the displacement sensor resolves %2 µm. The curves follow; the rig and "
                "the data behind them after.")
            .arg(fmt(ev.at(km).get<double>(), "%.2f"), fmt(res, "%.1f"))));
  else if (ev.contains(bm) && ev.contains(km) && ev.at(km).get<double>() > 0)
    s.blocks.push_back(Block::paragraph(
        QString("%1 predicts the measured displacement one horizon ahead with %2 µm RMSE, %3 × "
                "the kinematic extrapolation x0 + v·h (%4 µm); the displacement sensor "
                "resolves %5 µm. The curves follow; the rig and the data behind them after.")
            .arg(model_label(best), fmt(ev.at(bm).get<double>(), "%.2f"),
                 fmt(ev.at(bm).get<double>() / ev.at(km).get<double>(), "%.2f"),
                 fmt(ev.at(km).get<double>(), "%.2f"), fmt(res, "%.1f"))));
  return s;
}

Section metrics_section(const json& ev) {
  Section s{QStringLiteral("metrics"), QStringLiteral("Metrics on the test strokes"), {}};
  const auto& sn = ev["sensor"];
  s.blocks.push_back(Block::paragraph(
      QString(
          "%1 test strokes, %2 rows. Displacement sensor: resolution %3 µm, linearity ±%4 µm, noise %5 µm "
          "(errors below the resolution are measured against sensor noise).")
          .arg(ev["test_strokes"].get<int>())
          .arg(ev["test_rows"].get<int>())
          .arg(fmt(sn["resolution_um"].get<double>(), "%.1f"), fmt(sn["linearity_um"].get<double>(), "%.1f"),
               fmt(sn["noise_um"].get<double>(), "%.1f"))));
  const auto models = models_in(ev);
  for (const bool measured : {false, true}) {
    const QString res_note = QString(" — displacement sensor resolution %1 µm")
                                 .arg(fmt(sn["resolution_um"].get<double>(), "%.1f"));
    Table t{
        measured ? QStringLiteral("metrics-measured") : QStringLiteral("metrics"),
        (measured ? QStringLiteral("Every model against the measured displacement")
                  : QStringLiteral("Every model against the true displacement (as the paper's Table 2)")) +
            res_note,
        {"model", "MAE µm", "RMSE µm", "max µm", "R²", "MAE % stroke", "RMSE % stroke", "max % stroke",
         "RMSE / resolution"},
        {}};
    const double res = sn["resolution_um"].get<double>();
    for (const auto& n : models) {
      const std::string base = "/models/" + n + (measured ? "/measured" : "");
      std::vector<Cell> row = {text_cell(model_label(n), n == ev["best"].get<std::string>())};
      row.push_back(eval_cell(ev, base + "/mae_um", "%.2f"));
      row.push_back(eval_cell(ev, base + "/rmse_um", "%.2f"));
      row.push_back(eval_cell(ev, base + "/max_um", "%.1f"));
      row.push_back(eval_cell(ev, base + "/r2", "%.8f"));
      row.push_back(eval_cell(ev, base + "/mae_pct_stroke", "%.5f"));
      row.push_back(eval_cell(ev, base + "/rmse_pct_stroke", "%.5f"));
      row.push_back(eval_cell(ev, base + "/max_pct_stroke", "%.5f"));
      const json::json_pointer jp(base + "/rmse_um");
      row.push_back(
          num_cell(ev.contains(jp) && ev.at(jp).is_number() ? ev.at(jp).get<double>() / res : NAN, "%.2f"));
      t.rows.push_back(row);
    }
    s.blocks.push_back(Block::of_table(t));
  }
  s.blocks.push_back(Block::paragraph(QString("Best model on the validation strokes (in bold): %1.")
                                          .arg(model_label(ev["best"].get<std::string>()))));
  if (ev.contains("left_out") && !ev["left_out"].empty()) {
    QStringList out;
    for (const auto& [n, why] : ev["left_out"].items())
      out << QString("%1 (%2)").arg(model_label(n), QString::fromStdString(why.get<std::string>()));
    s.blocks.push_back(Block::paragraph("Left out: " + out.join("; ") + "."));
  }
  return s;
}

Section regimes_section(const json& ev, const predict::Model& m) {
  Section s{QStringLiteral("regimes"), QStringLiteral("Errors per operating regime"), {}};
  s.blocks.push_back(Block::paragraph(
      QString(
          "Regimes by the model's rule: %1 below %2 MPa is low, below %3 MPa mid, else high (terciles of the "
          "training rows; the paper's Table 4).")
          .arg(to_qstring(m.ensemble.rule.variable), fmt(m.ensemble.rule.thresholds[0] * 1e-6, "%.3f"),
               fmt(m.ensemble.rule.thresholds[1] * 1e-6, "%.3f"))));
  const auto models = models_in(ev);
  Table t{QStringLiteral("regimes-table"),
          QStringLiteral("Errors per regime against the true displacement (Table 4)"),
          {"model", "regime", "rows", "MAE µm", "RMSE µm", "max µm", "R²", "RMSE % stroke"},
          {}};
  for (const auto& n : models)
    for (const char* g : {"low", "mid", "high"}) {
      const std::string b = "/models/" + n + "/regimes/" + g;
      t.rows.push_back({text_cell(model_label(n)), text_cell(g), eval_cell(ev, b + "/n", "%.0f"),
                        eval_cell(ev, b + "/mae_um", "%.2f"), eval_cell(ev, b + "/rmse_um", "%.2f"),
                        eval_cell(ev, b + "/max_um", "%.1f"), eval_cell(ev, b + "/r2", "%.6f"),
                        eval_cell(ev, b + "/rmse_pct_stroke", "%.5f")});
    }
  Chart c;
  c.kind = Chart::Kind::bars;
  c.id = "regimes";
  c.title = "RMSE per regime against the true displacement (as the paper's Fig. 16)";
  c.x = {"load regime", "", false, {}, {}};
  c.y = {"RMSE", "µm", false, {}, {}};
  c.categories = {"low", "mid", "high"};
  for (const auto& n : models) {
    Series se{model_label(n), {}, Series::Style::line, {}};
    int g = 0;
    for (const char* r : {"low", "mid", "high"}) {
      const auto& v = ev["models"][n]["regimes"][r]["rmse_um"];
      se.points.emplace_back(g++, v.is_number() ? v.get<double>() : NAN);
    }
    c.series.push_back(se);
  }
  s.blocks.push_back(Block::of_chart(c, 0.4));
  s.blocks.push_back(Block::of_table(t));
  return s;
}

/// Errors by phase (at t0) and by disturbance scenario, when the campaign's strokes carry them.
Section phases_section(const json& ev) {
  Section s{QStringLiteral("phases"), QStringLiteral("Errors by phase and scenario"), {}};
  const auto models = models_in(ev);
  const bool truth = ev.value("truth_available", false);
  s.blocks.push_back(Block::paragraph(
      QStringLiteral("Each test row is grouped by the phase of its sample at t0 (what the predictor is in "
                     "when it predicts: startup from the valve command until the measured speed is within "
                     "5 % of its steady value, disturbed from a disturbance's onset until 200 ms after it "
                     "settles, stopping from the close command, steady otherwise) and by the disturbance "
                     "scenario of its stroke. RMSE against the measured displacement%1.")
          .arg(truth ? QStringLiteral(", the true one in the second table") : QString())));
  const char* phase_order[] = {"startup", "steady", "disturbed", "stopping"};
  for (const char* group : {"phases", "scenarios"}) {
    if (!ev.contains(group) || ev[group].empty()) continue;
    const bool phases = std::string(group) == "phases";
    std::vector<std::string> keys;
    if (phases) {
      for (const char* p : phase_order)
        if (ev[group].contains(p)) keys.push_back(p);
    } else {
      for (const auto& [k, v] : ev[group].items()) keys.push_back(k);
    }
    for (bool against_true : {false, true}) {
      if (against_true && !truth) continue;
      const std::string sub = against_true ? "/true" : "";
      Table t{QString("%1-table%2").arg(group, against_true ? "-true" : ""),
              QString("RMSE by %1 against the %2 displacement, µm")
                  .arg(phases ? "phase" : "scenario", against_true ? "true" : "measured"),
              {phases ? "phase" : "scenario", "rows"},
              {}};
      for (const auto& n : models) t.header.push_back(model_label(n));
      for (const auto& k : keys) {
        std::vector<Cell> row = {
            text_cell(to_qstring(k)),
            eval_cell(ev, "/" + std::string(group) + "/" + k + "/" + models[0] + sub + "/n", "%.0f")};
        for (const auto& n : models)
          row.push_back(
              eval_cell(ev, "/" + std::string(group) + "/" + k + "/" + n + sub + "/rmse_um", "%.2f"));
        t.rows.push_back(row);
      }
      s.blocks.push_back(Block::of_table(t));
    }
    Chart c;
    c.kind = Chart::Kind::bars;
    c.id = group;
    c.title =
        QString("RMSE by %1 against the measured displacement").arg(phases ? "phase at t0" : "scenario");
    c.x = {phases ? "phase" : "scenario", "", false, {}, {}};
    c.y = {"RMSE", "µm", false, {}, {}};
    for (const auto& k : keys) c.categories.push_back(to_qstring(k));
    for (const auto& n : models) {
      Series se{model_label(n), {}, Series::Style::line, {}};
      int g = 0;
      for (const auto& k : keys) {
        const auto& v = ev[group][k][n]["rmse_um"];
        se.points.emplace_back(g++, v.is_number() ? v.get<double>() : NAN);
      }
      c.series.push_back(se);
    }
    s.blocks.push_back(Block::of_chart(c, 0.4));
  }
  if (ev.contains("transient") && ev["transient"].contains("startup+disturbed")) {
    const auto& tr = ev["transient"]["startup+disturbed"];
    QString line =
        QStringLiteral("Startup and disturbed together (%1 rows):").arg(tr.begin().value().value("n", 0));
    for (const auto& n : models)
      if (tr.contains(n) && tr[n]["rmse_um"].is_number())
        line += QString(" %1 %2 µm;").arg(model_label(n), fmt(tr[n]["rmse_um"].get<double>(), "%.1f"));
    s.blocks.push_back(Block::paragraph(line));
  }
  return s;
}

/// The predicted-against-measured and error charts of test stroke `idx` (nullopt: no rows to predict).
std::optional<StrokeCurves> stroke_curves(const eval::CampaignData& data, const predict::Model& m, int idx,
                                          const eval::RowSettings& dense) {
  const auto& st = data.strokes[static_cast<std::size_t>(idx)];
  const Predictions p = predict_rows(data, m, eval::build_rows(data, {idx}, dense), dense);
  if (p.rows.empty()) return std::nullopt;
  const QString cond = QString("stroke %1: load %2 MPa, flow %3 L/min, %4 °C")
                           .arg(st.id)
                           .arg(st.condition.load_pa * 1e-6, 0, 'f', 2)
                           .arg(st.condition.flow_m3s * 6e4, 0, 'f', 2)
                           .arg(st.condition.temp_c, 0, 'f', 1);
  StrokeCurves out;
  out.id = st.id;
  out.load_pa = st.condition.load_pa;
  out.flow_m3s = st.condition.flow_m3s;
  out.temp_c = st.condition.temp_c;
  out.scenario = QString::fromStdString(st.scenario);
  Chart& c = out.curve;
  c.id = QString("curve-%1").arg(st.id);
  c.title = "Displacement, " + cond;
  c.x = {"time since stroke start", "s", false, {}, {}};
  c.y = {"displacement", "mm", false, {}, {}};
  Series meas{"measured x(t1)", {}, Series::Style::line, {}, 3.0};
  Series pred{"cascade prediction x1", {}, Series::Style::line, {}};
  Chart& e = out.error;
  e.id = QString("error-%1").arg(st.id);
  e.title = "Prediction error, " + cond;
  e.x = c.x;
  e.y = {"predicted − true x1", "µm", false, {}, {}};
  std::vector<Series> err;
  for (const std::string n2 : {"cascade", "ensemble", "kinematic", "eq17"})
    if (p.by_model.count(n2)) err.push_back(Series{model_label(n2), {}, Series::Style::line, {}});
  const double t0 = st.t.front();
  const int h = static_cast<int>(std::lround(m.horizon / data.sample_period));
  for (std::size_t k = 0; k < p.rows.size(); ++k) {
    const auto& r = p.rows[k];
    const double t1 = st.t[static_cast<std::size_t>(r.i + h)] - t0;
    meas.points.emplace_back(t1, r.x1 * 1e3);
    pred.points.emplace_back(t1, p.by_model.at("cascade")[k] * 1e3);
    std::size_t j = 0;
    for (const std::string n2 : {"cascade", "ensemble", "kinematic", "eq17"})
      if (p.by_model.count(n2))
        err[j++].points.emplace_back(
            t1, (p.by_model.at(n2)[k] - (std::isfinite(r.x1_true) ? r.x1_true : r.x1)) * 1e6);
  }
  c.series = {meas, pred};
  e.series = err;
  for (std::size_t i = 0; i < st.phase.size() && i < st.t.size(); ++i) {
    const Phase ph = st.phase[i];
    if (ph == Phase::unknown) continue;
    if (!out.phases.empty() && out.phases.back().phase == ph && i > 0 && st.phase[i - 1] == ph)
      out.phases.back().t1 = st.t[i] - t0;
    else
      out.phases.push_back({ph, st.t[i] - t0, st.t[i] - t0});
  }
  return out;
}

/// The curves section (the lowest, middle and highest load of the test strokes) and, in `all`, their
/// curves, or every test stroke's (`every`).
Section curves_section(const eval::CampaignData& data, const predict::Model& m, const std::vector<int>& test,
                       const eval::RowSettings& rs, int n_strokes, bool every,
                       std::vector<StrokeCurves>& all) {
  Section s{QStringLiteral("curves"), QStringLiteral("Predicted against measured displacement"), {}};
  // test strokes spread over the load: lowest, middle, highest
  std::vector<int> by_load = test;
  std::sort(by_load.begin(), by_load.end(), [&](int a, int b) {
    const auto& ca = data.strokes[static_cast<std::size_t>(a)].condition;
    const auto& cb = data.strokes[static_cast<std::size_t>(b)].condition;
    return std::tie(ca.load_pa, ca.flow_m3s, a) < std::tie(cb.load_pa, cb.flow_m3s, b);
  });
  std::vector<int> pick;
  const int n = std::min<int>(n_strokes, static_cast<int>(by_load.size()));
  for (int k = 0; k < n; ++k) {
    const int idx =
        n == 1 ? 0 : static_cast<int>(std::lround(static_cast<double>(k) * (by_load.size() - 1) / (n - 1)));
    if (std::find(pick.begin(), pick.end(), by_load[static_cast<std::size_t>(idx)]) == pick.end())
      pick.push_back(by_load[static_cast<std::size_t>(idx)]);
  }
  s.blocks.push_back(
      Block::paragraph(QString("Every sample of %1 test strokes (lowest, middle and highest load) as t0; "
                               "the prediction is drawn at "
                               "t0 + %2 ms beside the displacement measured then. The error panels show "
                               "prediction minus true displacement.")
                           .arg(pick.size())
                           .arg(m.horizon * 1e3, 0, 'f', 0)));
  eval::RowSettings dense = rs;
  dense.stride = data.sample_period;
  dense.skip_nonfinite = true;
  all.clear();
  for (int idx : every ? by_load : pick)
    if (auto c = stroke_curves(data, m, idx, dense)) all.push_back(std::move(*c));
  for (int idx : pick) {
    const int id = data.strokes[static_cast<std::size_t>(idx)].id;
    for (const StrokeCurves& c : all)
      if (c.id == id) {
        s.blocks.push_back(Block::of_chart(c.curve, 0.34));
        s.blocks.push_back(Block::of_chart(c.error, 0.34));
      }
  }
  return s;
}

Section scatter_section(const eval::CampaignData& data, const predict::Model& m, const std::vector<int>& test,
                        const eval::RowSettings& rs, int max_points) {
  Section s{QStringLiteral("scatter"), QStringLiteral("Error scatter over the test strokes"), {}};
  const Predictions p = predict_rows(data, m, eval::build_rows(data, test, rs), rs);
  Chart c;
  c.id = "scatter";
  c.title = "Prediction error against displacement, every test row (as the paper's Figs. 14 and 17)";
  c.x = {"measured displacement x1", "mm", false, {}, {}};
  c.y = {"predicted − true x1", "µm", false, {}, {}};
  for (const std::string n : {"cascade", "ensemble"}) {
    if (!p.by_model.count(n)) continue;
    Series se{model_label(n), {}, Series::Style::points, {}};
    const std::size_t step =
        std::max<std::size_t>(1, p.rows.size() / static_cast<std::size_t>(std::max(1, max_points)));
    for (std::size_t k = 0; k < p.rows.size(); k += step) {
      const auto& r = p.rows[k];
      se.points.emplace_back(r.x1 * 1e3,
                             (p.by_model.at(n)[k] - (std::isfinite(r.x1_true) ? r.x1_true : r.x1)) * 1e6);
    }
    c.series.push_back(se);
  }
  s.blocks.push_back(Block::paragraph(
      QString("%1 rows of %2 test strokes at the model's %3 ms stride%4.")
          .arg(p.rows.size())
          .arg(test.size())
          .arg(m.stride * 1e3, 0, 'f', 0)
          .arg(data.has_truth ? "" : "; no true displacement: errors against the measured one")));
  s.blocks.push_back(Block::of_chart(c, 0.5));
  return s;
}

/// The characteristic plots a rig engineer reads, from the measured channels
/// of every complete stroke: piston speed against load pressure per flow and
/// temperature, pressures against displacement, and the flow not accounted
/// for by the piston's displacement (leakage, with the flow sensor's error)
/// against the pressure difference across the piston.
Section characteristics_section(const eval::CampaignData& data) {
  Section s{QStringLiteral("characteristics"), QStringLiteral("Characteristics of the cylinder"), {}};
  const std::vector<StrokeCharacteristic> pts = stroke_characteristics(data);
  s.blocks.push_back(
      Block::paragraph(QString("From the measured channels of %1 complete strokes; each point is one stroke: "
                               "speed from a least-squares fit of displacement over the middle 60 % of the "
                               "stroke, pressures and flow as medians over the same samples. The "
                               "unaccounted flow is the measured inlet flow minus piston area × speed: the "
                               "internal and external leakage, plus the flow sensor's error.")
                           .arg(pts.size())));
  // groups: flow set point and temperature (to 5 degC), at most 8 series
  std::map<std::pair<long, long>, std::vector<const StrokeCharacteristic*>> groups;
  for (const StrokeCharacteristic& p : pts)
    groups[{std::lround(p.flow * 6e4 * 10), std::lround(p.temp / 5.0)}].push_back(&p);
  Chart sp;
  sp.id = QStringLiteral("speed-load");
  sp.title = QStringLiteral("Piston speed against load pressure, per inlet flow and oil temperature");
  sp.x = {"cap-side pressure pn", "MPa", false, {}, {}};
  sp.y = {"piston speed", "mm/s", false, {}, {}};
  Chart lk;
  lk.id = QStringLiteral("leakage-dp");
  lk.title =
      QStringLiteral("Unaccounted flow against pressure difference, per inlet flow and oil temperature");
  lk.x = {"pressure difference pn − pr", "MPa", false, {}, {}};
  lk.y = {"inlet flow − S0 · speed", "L/min", false, {}, {}};
  int k = 0;
  for (const auto& [key, members] : groups) {
    if (k++ >= 8) break;
    const QString name =
        QString("%1 L/min, %2 °C").arg(key.first / 10.0, 0, 'f', 1).arg(key.second * 5.0, 0, 'f', 0);
    Series a{name, {}, Series::Style::points, {}};
    Series b{name, {}, Series::Style::points, {}};
    for (const StrokeCharacteristic* p : members) {
      a.points.emplace_back(p->pn * 1e-6, p->v * 1e3);
      b.points.emplace_back(p->dp * 1e-6, p->leak * 6e4);
    }
    sp.series.push_back(std::move(a));
    lk.series.push_back(std::move(b));
  }
  if (groups.size() > 8)
    s.blocks.push_back(Block::paragraph(
        QString("The first 8 of %1 flow and temperature groups are drawn.").arg(groups.size())));
  s.blocks.push_back(Block::of_chart(std::move(sp)));
  // pressures against displacement for the strokes of lowest, middle and highest load
  std::vector<const eval::StrokeSeries*> by_load;
  for (const auto& st : data.strokes) by_load.push_back(&st);
  std::sort(by_load.begin(), by_load.end(), [](const auto* a, const auto* b) {
    return std::tie(a->condition.load_pa, a->id) < std::tie(b->condition.load_pa, b->id);
  });
  Chart px;
  px.id = QStringLiteral("pressure-displacement");
  px.title =
      QStringLiteral("Chamber pressures against displacement (strokes of lowest, middle and highest load)");
  px.x = {"displacement x", "mm", false, {}, {}};
  px.y = {"pressure", "MPa", false, {}, {}};
  if (!by_load.empty()) {
    for (std::size_t pick : {std::size_t(0), by_load.size() / 2, by_load.size() - 1}) {
      const auto& st = *by_load[pick];
      const QString tag = QString("stroke %1, %2 MPa").arg(st.id).arg(st.condition.load_pa * 1e-6, 0, 'f', 1);
      Series cap{"pn, " + tag, {}, Series::Style::line, {}};
      Series rod{"pr, " + tag, {}, Series::Style::line, {}};
      const std::size_t step = std::max<std::size_t>(1, st.size() / 600);
      for (std::size_t i = 0; i < st.size(); i += step) {
        cap.points.emplace_back(st.x[i] * 1e3, st.pn[i] * 1e-6);
        rod.points.emplace_back(st.x[i] * 1e3, st.pr[i] * 1e-6);
      }
      px.series.push_back(std::move(cap));
      px.series.push_back(std::move(rod));
      if (by_load.size() < 3) break;
    }
  }
  s.blocks.push_back(Block::of_chart(std::move(px)));
  s.blocks.push_back(Block::of_chart(std::move(lk)));
  return s;
}

Section robustness_section(const json& ev) {
  Section s{QStringLiteral("robustness"), QStringLiteral("Robustness"), {}};
  s.blocks.push_back(Block::paragraph(
      QString(
          "Uniform noise of ± level (normalised units) added to the inputs of stages 2 and 3 that come from "
          "earlier "
          "stages, %1 repetitions; the error is the mean |change of x1| against the unperturbed prediction "
          "(the paper's Figs. 10–12: 0.06780, 0.00727, 0.00074 at ±0.1, ±0.01, ±0.001).")
          .arg(ev.value("robustness_repetitions", 0))));
  Table t{QStringLiteral("robustness-table"),
          QStringLiteral("Mean output error per noise level"),
          {"noise level", "stage 2–3 inputs µm", "also pn, T, Δp µm"},
          {}};
  Chart c;
  c.id = "robustness";
  c.title = "Mean output error against input noise (as the paper's Figs. 10–12)";
  c.x = {"noise level (normalised)", "", true, {}, {}};
  c.y = {"mean |Δx1|", "µm", true, {}, {}};
  Series a{"stage 2–3 inputs", {}, Series::Style::line_points, {}},
      b{"also inputs shared with stage 1", {}, Series::Style::line_points, {}};
  std::vector<std::pair<double, std::string>> levels;
  for (const auto& [k, v] : ev["robustness"].items()) levels.emplace_back(std::stod(k), k);
  std::sort(levels.begin(), levels.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  for (const auto& [lv, k] : levels) {
    t.rows.push_back({text_cell("±" + to_qstring(k)), eval_cell(ev, "/robustness/" + k, "%.4g"),
                      eval_cell(ev, "/robustness_with_shared_inputs/" + k, "%.4g")});
    a.points.emplace_back(lv, ev["robustness"][k].get<double>());
    if (ev.contains("robustness_with_shared_inputs") && ev["robustness_with_shared_inputs"].contains(k))
      b.points.emplace_back(lv, ev["robustness_with_shared_inputs"][k].get<double>());
  }
  t.rows.push_back({text_cell("log-log slope"), eval_cell(ev, "/robustness_slope", "%.3f"),
                    eval_cell(ev, "/robustness_with_shared_inputs_slope", "%.3f")});
  c.series = {a, b};
  s.blocks.push_back(Block::of_table(t));
  s.blocks.push_back(Block::of_chart(c, 0.4));
  return s;
}

Section runtime_section(const eval::CampaignData& data, const predict::Model& m) {
  Section s{QStringLiteral("runtime"), QStringLiteral("Runtime and lead time"), {}};
  const json rt = eval::runtime_tables_json(data, m);
  s.blocks.push_back(Block::paragraph(
      QString(
          "Every sample of every test stroke predicted once by the real-time predictor (%1 exp), the test "
          "strokes "
          "grouped by load regime; measured afresh on this computer for this report, as hydrocast-cli "
          "evaluate "
          "does (the paper's Tables 3 and 5). Lead time left for valve switching and oil buffering = horizon "
          "− maximum time of one prediction.")
          .arg(to_qstring(rt.value("mode", std::string("fast"))))));
  for (const char* which : {"cascade", "ensemble"}) {
    if (!rt.contains(which)) continue;
    const json& t = rt[which];
    const bool casc = std::string(which) == "cascade";
    Table tb{
        QString("runtime-") + which,
        casc ? QStringLiteral("Time of one prediction, one cascade for all regimes (as the paper's Table 3)")
             : QStringLiteral("Time of one prediction, regime ensemble (as the paper's Table 5)"),
        {"group of test strokes", "predictions", "max µs", "median µs", "lead time ms"},
        {}};
    for (const auto& r : t["rows"])
      tb.rows.push_back({text_cell(to_qstring(r["group"].get<std::string>())),
                         num_cell(r["predictions"].get<double>(), "%.0f"),
                         num_cell(r["max_ns"].get<double>() * 1e-3, "%.3f"),
                         num_cell(r["median_ns"].get<double>() * 1e-3, "%.3f"),
                         num_cell(r["lead_ms"].get<double>(), "%.4f")});
    tb.rows.push_back({text_cell(QString("lead time of the %1 ms horizon, safe (largest maximum)")
                                     .arg(t["horizon_ms"].get<double>(), 0, 'f', 0),
                                 true),
                       text_cell(""), text_cell(""), text_cell(""),
                       num_cell(t["lead_safe_ms"].get<double>(), "%.4f")});
    tb.rows.push_back({text_cell("lead time, the paper's calculation (smallest maximum)"), text_cell(""),
                       text_cell(""), text_cell(""), num_cell(t["lead_paper_ms"].get<double>(), "%.4f")});
    s.blocks.push_back(Block::of_table(tb));
  }
  return s;
}

Section positioning_section(const json& pj) {
  Section s{QStringLiteral("positioning"), QStringLiteral("Predictive valve closing"), {}};
  if (!pj.contains("strategies") || !pj["strategies"].is_object())
    throw ReportError(
        "positioning file: no \"strategies\" object (expected the output of hydrocast-cli position --json)");
  QString intro =
      "Cylinder 12 stopped at target positions by closing valve 7: naive (on the measured position), "
      "kinematic and model.";
  const bool mapped = pj.value("delay_mode", std::string()) == "map";
  if (mapped) {
    intro += QStringLiteral(
        " Stopping delay: a map of the measured cap pressure, flow and temperature fitted on training "
        "strokes");
    const json* m = nullptr;
    if (pj.contains("calibration") && pj["calibration"].contains("delay_map"))
      m = &pj["calibration"]["delay_map"];
    if (m && m->contains("cv_rms_residual_mm") && (*m)["cv_rms_residual_mm"].is_number())
      intro += QString(" (overshoot residual %1 mm rms in cross-validation)")
                   .arg(fmt((*m)["cv_rms_residual_mm"].get<double>(), "%.4f"));
    intro += QStringLiteral("; the kinematic and the model strategy both use it.");
    if (pj.contains("stopping_delay_ms") && pj["stopping_delay_ms"].is_number())
      intro += QString(" One constant delay would be %1 ms.")
                   .arg(fmt(pj["stopping_delay_ms"].get<double>(), "%.2f"));
  } else if (pj.contains("stopping_delay_ms") && pj["stopping_delay_ms"].is_number()) {
    intro += QString(" Stopping delay %1 ms.").arg(fmt(pj["stopping_delay_ms"].get<double>(), "%.2f"));
  }
  if (pj.contains("experiment") && pj["experiment"].contains("conditions"))
    intro += QString(" %1 conditions of the test strokes.").arg(pj["experiment"]["conditions"].get<int>());
  s.blocks.push_back(Block::paragraph(intro));
  if (pj.contains("model") && pj["model"].contains("horizon_note") &&
      pj["model"]["horizon_note"].is_string()) {
    QString note = to_qstring(pj["model"]["horizon_note"].get<std::string>());
    if (!note.isEmpty()) note[0] = note[0].toUpper();
    s.blocks.push_back(Block::paragraph(note + "."));
  }
  auto stats = [&](const std::string& base, const QString& id, const QString& caption) {
    Table t{id, caption, {"strategy", "runs", "mean |error| mm", "p95 |error| mm", "max |error| mm"}, {}};
    const json& st = pj.at(json::json_pointer(base));
    for (const char* k : {"naive", "kinematic", "model"}) {
      if (!st.contains(k)) continue;
      const std::string b = base + "/" + k;
      auto c = [&](const char* f, const char* fm) {
        Cell x = eval_cell(pj, b + "/" + f, fm);
        x.source = QStringLiteral("position");
        return x;
      };
      t.rows.push_back(
          {text_cell(k), c("n", "%.0f"), c("mean_mm", "%.4f"), c("p95_mm", "%.4f"), c("max_mm", "%.4f")});
    }
    return t;
  };
  s.blocks.push_back(Block::of_table(
      stats("/strategies", "positioning-measured", "Stop error against the measured position")));
  if (pj.contains("true") && pj["true"].contains("strategies"))
    s.blocks.push_back(Block::of_table(
        stats("/true/strategies", "positioning-true", "Stop error against the true position")));
  if (pj.contains("regimes")) {
    Chart c;
    c.kind = Chart::Kind::bars;
    c.id = "positioning";
    c.title = "Mean |stop error| per load regime (measured position)";
    c.x = {"load regime", "", false, {}, {}};
    c.y = {"mean |stop error|", "mm", false, {}, {}};
    for (const char* g : {"low", "mid", "high"})
      if (pj["regimes"].contains(g)) c.categories.push_back(g);
    for (const char* k : {"naive", "kinematic", "model"}) {
      Series se{k, {}, Series::Style::line, {}};
      int i = 0;
      for (const auto& g : c.categories) {
        const auto& r = pj["regimes"][g.toStdString()];
        // a regime without runs has no stop error (its figures are 0 in the file)
        const bool has = r.contains(k) && r[k].value("n", 0) > 0;
        se.points.emplace_back(i++, has ? r[k].value("mean_mm", NAN) : NAN);
      }
      if (std::any_of(se.points.begin(), se.points.end(),
                      [](const QPointF& p) { return std::isfinite(p.y()); }))
        c.series.push_back(se);
    }
    if (!c.categories.empty() && !c.series.empty()) s.blocks.push_back(Block::of_chart(c, 0.36));
  }
  // stop error against the condition: mean over the conditions at each load and at each flow
  if (pj.contains("conditions") && pj["conditions"].is_array() && !pj["conditions"].empty()) {
    auto against = [&](const char* key, const QString& id, const QString& label, const QString& unit) {
      Chart c;
      c.kind = Chart::Kind::xy;
      c.id = id;
      c.title = QStringLiteral("Mean |stop error| against %1 (measured position; mean over the conditions)")
                    .arg(label);
      c.x = {label, unit, false, {}, {}};
      c.y = {"mean |stop error|", "mm", true, {}, {}};
      for (const char* k : {"naive", "kinematic", "model"}) {
        const std::string f = std::string(k) + "_mean_mm";
        std::map<double, std::pair<double, int>> acc;
        for (const auto& cj : pj["conditions"])
          if (cj.contains(key) && cj.contains(f) && cj[f].is_number() && cj[f].get<double>() > 0) {
            auto& a = acc[cj[key].get<double>()];
            a.first += cj[f].get<double>();
            ++a.second;
          }
        if (acc.empty()) continue;
        Series se{k, {}, Series::Style::line_points, {}};
        for (const auto& [x, a] : acc) se.points.emplace_back(x, a.first / a.second);
        c.series.push_back(se);
      }
      if (!c.series.empty()) s.blocks.push_back(Block::of_chart(c, 0.36));
    };
    against("load_mpa", QStringLiteral("positioning-load"), QStringLiteral("load"), QStringLiteral("MPa"));
    against("flow_lmin", QStringLiteral("positioning-flow"), QStringLiteral("flow"), QStringLiteral("L/min"));
  }
  return s;
}

}  // namespace

Report build_report(const ReportInputs& in) {
  auto step = [&](double f, const std::string& what) {
    if (in.progress && !in.progress(f, what)) throw ReportError("report cancelled");
  };
  const ReportData rd = load_report_data(in, 0.0, 0.4);
  const eval::CampaignData& data = rd.data;
  const predict::Model& m = rd.model;
  const json& ev = rd.evaluation;
  const std::vector<int>& test = rd.test;
  const eval::RowSettings& rs = rd.rows;
  Report r;
  r.title = QStringLiteral("HydroCast report");
  r.created_utc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
  r.version = QStringLiteral(HC_VERSION);
  r.facts = {{"date", r.created_utc},
             {"HydroCast version", r.version},
             {"campaign", to_qstring(in.campaign.filename().string())},
             {"model", to_qstring(in.model.filename().string())},
             {"rig", to_qstring(data.rig.id) + QString(", bore %1 mm, rod %2 mm, stroke %3 mm")
                                                   .arg(data.rig.cylinder.bore * 1e3, 0, 'f', 1)
                                                   .arg(data.rig.cylinder.rod * 1e3, 0, 'f', 1)
                                                   .arg(data.rig.cylinder.stroke * 1e3, 0, 'f', 1)},
             {"horizon", QString("%1 ms").arg(m.horizon * 1e3, 0, 'f', 0)}};
  // what matters first: the verdict and the predicted-against-measured curves; the rig, the data
  // and the model's training after the results
  r.sections.push_back(verdict_section(ev));
  step(0.4, "curves");
  r.sections.push_back(
      curves_section(data, m, test, rs, in.plotted_strokes, in.all_stroke_curves, r.stroke_curves));
  r.sections.push_back(metrics_section(ev));
  r.sections.push_back(regimes_section(ev, m));
  if ((ev.contains("phases") && !ev["phases"].empty()) ||
      (ev.contains("scenarios") && !ev["scenarios"].empty()))
    r.sections.push_back(phases_section(ev));
  r.sections.push_back(scatter_section(data, m, test, rs, in.max_scatter_points));
  step(0.5, "rig and campaign");
  r.sections.push_back(rig_section(data, rd.sensors));
  r.sections.push_back(campaign_section(in.campaign, rd.strokes, data, rd.meta));
  r.sections.push_back(model_section(m, rd.summary, in.model));
  r.sections.push_back(characteristics_section(data));
  r.sections.push_back(robustness_section(ev));
  step(0.7, "runtime");
  r.sections.push_back(guarded("runtime table", [&] { return runtime_section(data, m); }));
  if (rd.positioning)
    r.sections.push_back(guarded("positioning file '" + in.positioning->string() + "'",
                                 [&] { return positioning_section(*rd.positioning); }));
  step(0.8, "laid out");
  return r;
}

}  // namespace hydrocast::report
