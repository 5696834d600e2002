// SPDX-License-Identifier: GPL-3.0-or-later
#include "eval/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>

#include "eval/baselines.hpp"
#include "eval/metrics.hpp"
#include "eval/split.hpp"
#include "nn/random.hpp"
#include "numeric/line_fit.hpp"
#include "predict/latency.hpp"
#include "predict/runtime_table.hpp"

namespace hydrocast::eval {

Eigen::MatrixXd chain_stage3(const predict::ScaledNet& s1, const predict::ScaledNet& s2, const StageData& d1,
                             const StageData& d2, StageData& d3) {
  Eigen::MatrixXd x2 = d2.x;
  x2.row(4) = predict_batch(s1, d1.x).row(0);
  Eigen::MatrixXd st = predict_batch(s2, x2);
  d3.x.topRows(5) = st;
  d3.x.row(5) = st.row(0) - d2.x.row(0);
  return st;
}

namespace {
/// Stage 3's kinematic base (predict::Cascade::stage3_dx_gain x dx), added after its x0.
void add_stage3_base(const predict::Cascade& c, const std::vector<Row>& rows, Eigen::MatrixXd& x1) {
  if (c.stage3_dx_gain == 0.0) return;
  for (std::size_t k = 0; k < rows.size(); ++k)
    x1(0, static_cast<Eigen::Index>(k)) += c.stage3_dx_gain * rows[k].f.dx;
}
}  // namespace

std::vector<double> cascade_batch(const predict::Cascade& c, const std::vector<Row>& rows,
                                  const RowSettings& rs) {
  StageData d3 = stage3_data(rows, rs);
  chain_stage3(c.stage1, c.stage2, stage1_data(rows, rs), stage2_data(rows, rs), d3);
  Eigen::MatrixXd x1 = predict_batch(c.stage3, d3.x);
  add_stage3_base(c, rows, x1);
  return std::vector<double>(x1.data(), x1.data() + x1.size());
}

std::vector<double> ensemble_batch(const predict::Ensemble& e, const std::vector<Row>& rows,
                                   const RowSettings& rs) {
  std::vector<double> out(rows.size());
  for (int m = 0; m < 3; ++m) {
    std::vector<Row> sub;
    std::vector<std::size_t> at;
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (e.rule.regime(rows[k].f) == m) sub.push_back(rows[k]), at.push_back(k);
    if (sub.empty()) continue;
    const auto p = cascade_batch(e.members[static_cast<std::size_t>(m)], sub, rs);
    for (std::size_t k = 0; k < at.size(); ++k) out[at[k]] = p[k];
  }
  return out;
}

std::vector<double> single_batch(const predict::ScaledNet& n, const std::vector<Row>& rows,
                                 const RowSettings& rs) {
  const Eigen::MatrixXd y =
      predict_batch(n, single_data(rows, rs, n.net.inputs() == predict::kSingleInputs).x);
  return std::vector<double>(y.data(), y.data() + y.size());
}

std::vector<double> robustness(const predict::Cascade& c, const std::vector<Row>& all_rows,
                               const RowSettings& rs, const RobustnessOptions& o) {
  const std::vector<Row> rows = cap_rows(all_rows, o.max_rows);
  if (rows.empty()) throw EvalError("robustness: no rows");
  const StageData d1 = stage1_data(rows, rs);
  const Eigen::MatrixXd q0 = predict_batch(c.stage1, d1.x);
  StageData d2 = stage2_data(rows, rs);
  d2.x.row(4) = q0.row(0);
  const Eigen::MatrixXd s2 = c.stage2.in.transform(d2.x);
  StageData d3 = stage3_data(rows, rs);
  const std::vector<double> base = cascade_batch(c, rows, rs);
  nn::Rng rng(o.seed);
  std::vector<double> out;
  const Eigen::Index n = static_cast<Eigen::Index>(rows.size());
  for (double lvl : o.levels) {
    double sum = 0;
    for (int rep = 0; rep < o.repetitions; ++rep) {
      Eigen::MatrixXd p2 = s2;
      std::vector<int> r2 = {4};
      if (o.shared_inputs) r2 = {0, 2, 3, 4};
      for (int r : r2)
        for (Eigen::Index k = 0; k < n; ++k) p2(r, k) += nn::uniform(rng, -lvl, lvl);
      Eigen::MatrixXd st = c.stage2.out.inverse_transform(c.stage2.net.forward(p2));
      // a change-over-input stage 2 adds its (perturbed) raw inputs back
      if (c.stage2.residual_all) st += c.stage2.in.inverse_transform(p2).topRows(st.rows());
      Eigen::MatrixXd x3 = d3.x;
      x3.topRows(5) = st;
      x3.row(5) = st.row(0) - d2.x.row(0);
      Eigen::MatrixXd p3 = c.stage3.in.transform(x3);
      for (int r = 0; r < 6; ++r)
        for (Eigen::Index k = 0; k < n; ++k) p3(r, k) += nn::uniform(rng, -lvl, lvl);
      Eigen::MatrixXd y = c.stage3.out.inverse_transform(c.stage3.net.forward(p3));
      if (c.stage3.residual_input >= 0) y.row(0) += x3.row(c.stage3.residual_input);
      add_stage3_base(c, rows, y);
      for (Eigen::Index k = 0; k < n; ++k) sum += std::abs(y(0, k) - base[static_cast<std::size_t>(k)]);
    }
    out.push_back(sum / (static_cast<double>(n) * o.repetitions));
  }
  return out;
}

std::vector<Row> cap_rows(const std::vector<Row>& rows, std::size_t max) {
  if (max == 0 || rows.size() <= max) return rows;
  std::vector<Row> out;
  out.reserve(max);
  const double step = static_cast<double>(rows.size()) / static_cast<double>(max);
  for (std::size_t k = 0; k < max; ++k)
    out.push_back(rows[static_cast<std::size_t>(static_cast<double>(k) * step)]);
  return out;
}

double loglog_slope(const std::vector<double>& levels, const std::vector<double>& errors) {
  return numeric::fit_line(
             std::min(levels.size(), errors.size()), [&](std::size_t i) { return std::log(levels[i]); },
             [&](std::size_t i) { return std::log(errors[i]); })
      .slope;
}

RowSettings row_settings_of(const predict::Model& m) {
  const ModelSummary s = summary_of(m);
  RowSettings rs = s.row_settings();
  rs.horizon = m.horizon;
  rs.window = m.window;
  rs.stride = m.stride;
  rs.slope_span = m.slope_span;
  return rs;
}

namespace {

nlohmann::json runtime_json(const predict::RuntimeTable& t) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : t.rows)
    rows.push_back({{"group", r.name},
                    {"predictions", r.predictions},
                    {"max_ns", r.max_ns},
                    {"median_ns", r.median_ns},
                    {"lead_ms", r.lead_ms}});
  return {{"rows", rows},
          {"lead_safe_ms", t.lead_safe_ms},
          {"lead_paper_ms", t.lead_paper_ms},
          {"horizon_ms", t.horizon_s * 1e3}};
}

}  // namespace

nlohmann::json runtime_tables_json(const CampaignData& data, const predict::Model& m) {
  const std::vector<int> test = test_strokes_of(data, summary_of(m));
  if (test.empty()) throw EvalError("none of the model's test strokes is in this campaign");
  const std::size_t w = predict::dx_samples_back(data.sample_period, m.window, m.slope_span);
  const char* names[3] = {"low load", "mid load", "high load"};
  std::vector<predict::StrokeGroup> groups(3);
  for (int g = 0; g < 3; ++g) groups[static_cast<std::size_t>(g)].name = names[g];
  for (int si : test) {
    const StrokeSeries& s = data.strokes[static_cast<std::size_t>(si)];
    std::vector<predict::Features> f;
    int count[3] = {0, 0, 0};
    for (std::size_t i = w; i < s.size(); ++i) {
      f.push_back({s.pn[i], s.pr[i], s.qs[i], s.temp[i], s.x[i],
                   predict::dx_feature(s.x.data(), i, data.sample_period, m.window, m.slope_span)});
      ++count[std::clamp(m.ensemble.rule.regime(f.back()), 0, 2)];
    }
    if (f.empty()) continue;
    const int g = static_cast<int>(std::max_element(count, count + 3) - count);
    groups[static_cast<std::size_t>(g)].strokes.push_back(std::move(f));
  }
  std::erase_if(groups, [](const predict::StrokeGroup& g) { return g.strokes.empty(); });
  if (groups.empty()) throw EvalError("the test strokes are too short for a runtime table");
  nlohmann::json out;
  predict::Model single = m;
  single.has_ensemble = false;
  out["cascade"] = runtime_json(predict::runtime_table(single, groups, predict::kAppExpMode));
  if (m.has_ensemble) out["ensemble"] = runtime_json(predict::runtime_table(m, groups, predict::kAppExpMode));
  out["mode"] = predict::kAppExpMode == predict::ExpMode::Fast ? "fast" : "exact";
  return out;
}

nlohmann::json evaluate_model(const CampaignData& data, const predict::Model& m,
                              const RobustnessOptions& ro) {
  if (std::abs(data.sample_period - m.sample_period) > 1e-6 * m.sample_period)
    throw EvalError("the campaign's sample period differs from the model's");
  const ModelSummary sum = summary_of(m);  // refuses choices it cannot reproduce
  RowSettings rs = row_settings_of(m);
  if (!has_flow_readings(data)) {
    if (rs.measured_flow)
      throw EvalError("the campaign has no flow readings, and the model was trained on the measured flow");
  }
  const std::vector<int> test = test_strokes_of(data, sum);
  if (test.empty()) throw EvalError("none of the model's test strokes is in this campaign");
  const std::vector<Row> rows = build_rows(data, test, rs);
  if (rows.empty()) throw EvalError("the test strokes give no rows");
  std::map<std::string, std::vector<double>> pred;
  pred["cascade"] = cascade_batch(m.cascade, rows, rs);
  if (m.has_ensemble) pred["ensemble"] = ensemble_batch(m.ensemble, rows, rs);
  if (m.has_single_bp) pred["single_bp"] = single_batch(m.single_bp, rows, rs);
  const Oracle oracle(data.rig);
  for (const Row& r : rows) {
    pred["kinematic"].push_back(kinematic_predict(data.strokes[static_cast<std::size_t>(r.stroke)], r.i,
                                                  m.baselines.kinematic_n, data.sample_period, rs.horizon));
    if (!rs.measured_flow) continue;  // eq. 17 and the oracle read the measured flow
    pred["eq17"].push_back(eq17_predict(data, r, m.baselines, rs));
    pred["oracle"].push_back(oracle.predict(r, rs.horizon));
  }
  std::vector<double> truth, meas;
  std::vector<int> regime;
  for (const Row& r : rows) {
    truth.push_back(r.x1_true);
    meas.push_back(r.x1);
    regime.push_back(m.ensemble.rule.regime(r.f));
  }
  const double stroke = data.rig.cylinder.stroke;
  nlohmann::json out;
  const char* rn[3] = {"low", "mid", "high"};
  for (const auto& [name, p] : pred) {
    nlohmann::json j = metrics_json(compute_metrics(p, truth), stroke);
    j["measured"] = metrics_json(compute_metrics(p, meas), stroke);
    for (int g = 0; g < 3; ++g) {
      std::vector<double> a, b, c;
      for (std::size_t k = 0; k < rows.size(); ++k)
        if (regime[k] == g) a.push_back(p[k]), b.push_back(truth[k]), c.push_back(meas[k]);
      j["regimes"][rn[g]] = metrics_json(compute_metrics(a, b), stroke);
      j["regimes"][rn[g]]["measured"] = metrics_json(compute_metrics(a, c), stroke);
    }
    out["models"][name] = j;
  }
  // by phase (at t0) and by scenario: measured displacement, and under "true" the true one where known
  auto grouped = [&](auto key_of) {
    std::map<std::string, std::vector<std::size_t>> groups;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const std::string key = key_of(rows[k]);
      if (!key.empty()) groups[key].push_back(k);
    }
    nlohmann::json g = nlohmann::json::object();
    for (const auto& [key, idx] : groups) {
      for (const auto& [name, p] : pred) {
        std::vector<double> a, b, c;
        for (std::size_t k : idx) a.push_back(p[k]), b.push_back(meas[k]), c.push_back(truth[k]);
        nlohmann::json j = metrics_json(compute_metrics(a, b), stroke);
        if (data.has_truth) j["true"] = metrics_json(compute_metrics(a, c), stroke);
        g[key][name] = j;
      }
    }
    return g;
  };
  out["phases"] = grouped([](const Row& r) {
    return r.phase == Phase::unknown ? std::string() : std::string(to_string(r.phase));
  });
  // the goal's transient phases together: startup and disturbed
  out["transient"] = grouped([](const Row& r) {
    return r.phase == Phase::startup || r.phase == Phase::disturbed ? std::string("startup+disturbed")
                                                                    : std::string();
  });
  out["scenarios"] =
      grouped([&](const Row& r) { return data.strokes[static_cast<std::size_t>(r.stroke)].scenario; });
  out["best"] = m.best;
  out["left_out"] = nlohmann::json::object();
  if (!rs.measured_flow)
    for (const char* n : {"eq17", "oracle"})
      out["left_out"][n] =
          "it needs the measured inlet flow; the campaign has none, or the model was trained without it";
  out["picks"] = to_json(sum).value("picks", nlohmann::json::object());
  const auto rob = robustness(m.cascade, rows, rs, ro);
  RobustnessOptions ro2 = ro;
  ro2.shared_inputs = true;
  const auto rob2 = robustness(m.cascade, rows, rs, ro2);
  nlohmann::json rj = nlohmann::json::object(), rj2 = nlohmann::json::object();
  for (std::size_t k = 0; k < ro.levels.size(); ++k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", ro.levels[k]);
    rj[buf] = rob[k] * 1e6;
    rj2[buf] = rob2[k] * 1e6;
  }
  out["robustness"] = rj;
  out["robustness_slope"] = loglog_slope(ro.levels, rob);
  out["robustness_with_shared_inputs"] = rj2;
  out["robustness_with_shared_inputs_slope"] = loglog_slope(ro.levels, rob2);
  out["robustness_repetitions"] = ro.repetitions;
  out["test_rows"] = rows.size();
  out["test_strokes"] = test.size();
  out["truth_available"] = data.has_truth;
  const auto& xs = data.rig.sensor(Channel::x);
  const double res_um =
      (xs.resolution > 0 ? xs.resolution : (xs.range_hi - xs.range_lo) / std::pow(2.0, xs.bits)) * 1e3;
  out["sensor"] = {{"resolution_um", res_um},
                   {"linearity_um", xs.linearity_fs * (xs.range_hi - xs.range_lo) * 1e3},
                   {"noise_um", xs.noise_fs * (xs.range_hi - xs.range_lo) * 1e3}};
  return out;
}

}  // namespace hydrocast::eval
