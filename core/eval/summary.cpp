// SPDX-License-Identifier: GPL-3.0-or-later
#include "eval/summary.hpp"

#include <algorithm>

namespace hydrocast::eval {

namespace {

using json = nlohmann::json;

// reads key into v when present; a present key of the wrong type is an error naming it
template <class T>
void get(const json& j, const char* key, T& v, const std::string& where) {
  if (!j.is_object() || !j.contains(key) || j[key].is_null()) return;
  try {
    v = j[key].get<T>();
  } catch (const json::exception&) {
    throw EvalError("the model's summary." + where + key + " has the wrong type (" + j[key].dump() + ")");
  }
}

// a flow target at `key` (default "lag"), an error naming it when it is not one
FlowTarget flow_target_at(const json& j, const std::string& where) {
  std::string ft = "lag";
  get(j, "flow_target", ft, where);
  try {
    return flow_target_from_string(ft);
  } catch (const std::exception&) {
    throw EvalError("the model's summary." + where + "flow_target '" + ft + "' is not a flow target");
  }
}

StageSearch search_from_json(const std::string& stage, const json& j) {
  StageSearch s;
  s.stage = stage;
  const std::string at = "search_results." + stage + ".";
  get(j, "seconds", s.seconds, at);
  if (j.contains("points"))
    for (const auto& p : j["points"]) {
      CvPoint c;
      get(p, "hidden", c.hidden, at + "points.");
      get(p, "cv_rmse", c.rmse, at + "points.");
      get(p, "cv_score", c.score, at + "points.");
      get(p, "fold_rmse", c.fold_rmse, at + "points.");
      s.points.push_back(std::move(c));
    }
  auto index_of = [&](const char* key) {
    std::vector<int> h;
    get(j, key, h, at);
    for (std::size_t k = 0; k < s.points.size(); ++k)
      if (s.points[k].hidden == h) return static_cast<int>(k);
    return -1;
  };
  s.pick_paper = index_of("pick_paper_rule");
  s.pick_fewest = index_of("pick_fewest_rule");
  return s;
}

json fit_to_json(const FitSummary& f) {
  json j = {{"train_mse", f.train_mse},           {"val_mse", f.val_mse}, {"iterations", f.iterations},
            {"best_iteration", f.best_iteration}, {"seconds", f.seconds}, {"stop", f.stop}};
  if (f.goal_mse > 0.0) j["goal_mse"] = f.goal_mse;
  return j;
}

FitSummary fit_from_json(const json& j, const std::string& at) {
  FitSummary f;
  get(j, "train_mse", f.train_mse, at);
  get(j, "val_mse", f.val_mse, at);
  get(j, "iterations", f.iterations, at);
  get(j, "best_iteration", f.best_iteration, at);
  get(j, "seconds", f.seconds, at);
  get(j, "stop", f.stop, at);
  get(j, "goal_mse", f.goal_mse, at);
  return f;
}

}  // namespace

FitSummary fit_summary(const FitResult& f) {
  return {f.result.train_mse,
          f.result.val_mse,
          f.result.iterations,
          f.result.best_iteration,
          f.result.wall_seconds,
          std::string(nn::to_string(f.result.stop)),
          f.goal_mse};
}

const std::map<std::string, std::vector<int>>& paper_reported_picks() {
  static const std::map<std::string, std::vector<int>> p = {
      {"stage1", {12}}, {"stage2", {9, 10}}, {"stage3", {8}}};
  return p;
}

RowSettings ModelSummary::row_settings() const { return rows ? rows->settings : RowSettings{}; }

json to_json(const ModelSummary& s) {
  json j;
  j["seed"] = s.seed;
  j["preset"] = s.preset;
  j["search"] = s.search;
  j["folds"] = s.folds;
  if (s.split)
    j["split"] = {{"train", s.split->train}, {"validation", s.split->validation}, {"test", s.split->test}};
  if (s.rows) {
    const RowsSummary& r = *s.rows;
    const RowSettings& rs = r.settings;
    j["rows"] = {{"horizon", rs.horizon},
                 {"window", rs.window},
                 {"stride", rs.stride},
                 {"search_stride", r.search_stride},
                 {"history", rs.history},
                 {"slope_span", rs.slope_span},
                 {"lag", rs.lag},
                 {"lag_s", rs.lag * r.sample_period},
                 {"sample_period", r.sample_period},
                 {"max_lag", rs.max_lag},
                 {"flow_target", to_string(rs.flow_target)},
                 {"measured_flow", rs.measured_flow},
                 {"train_rows", r.train_rows},
                 {"fit_rows", r.fit_rows},
                 {"fit_max_rows", r.fit_max_rows},
                 {"validation_rows", r.validation_rows},
                 {"search_stride_used", r.search_stride_used},
                 {"search_rows", r.search_rows},
                 {"search_max_rows", r.search_max_rows}};
  }
  if (s.lag)
    j["lag_identification"] = {{"identifiable", s.lag->identifiable},
                               {"lag", s.lag->lag},
                               {"best_shift", s.lag->best_shift},
                               {"best_correlation", s.lag->best_correlation},
                               {"min_correlation", s.min_lag_correlation},
                               {"correlation", s.lag->correlation},
                               {"samples", s.lag->samples}};
  j["lm_epochs"] = s.lm_epochs;
  j["bp_max_iterations"] = s.bp_max_iterations;
  if (s.choices)
    j["choices"] = {{"flow_target", to_string(s.choices->flow_target)},
                    {"slope_span", s.choices->slope_span},
                    {"stage2_flow", s.choices->stage2_flow},
                    {"stage2_target", s.choices->stage2_target},
                    {"stage3_inputs", s.choices->stage3_inputs},
                    {"early_stopping", s.choices->early_stopping},
                    {"single_inputs", s.choices->single_inputs},
                    {"residual", s.choices->residual}};
  j["stopping"] = {{"rule", s.stopping.rule},
                   {"early_stopping", s.stopping.early_stopping},
                   {"patience", s.stopping.patience}};
  if (!s.stage2_weights.empty())
    j["stage2_loss"] = {{"weights", s.stage2_weights}, {"noise", s.stage2_noise}};
  for (const auto& [stage, r] : s.search_results) j["search_results"][stage] = search_json(r);
  j["search_seconds"] = s.search_seconds;
  j["three_stage_search_seconds"] = s.three_stage_search_seconds;
  if (!s.picks.empty()) {
    json p;
    for (const auto& [stage, k] : s.picks)
      p[stage] = {{"paper_rule", k.paper_rule}, {"fewest_rule", k.fewest_rule}, {"used", k.used}};
    p["paper_reported"] = paper_reported_picks();
    p["rules"] = {{"fewest_tolerance_rmse", s.rules.fewest_tolerance},
                  {"stage2_output_threshold", s.rules.output_threshold}};
    j["picks"] = p;
  }
  for (const auto& [name, f] : s.final_fits) j["final_fits"][name] = fit_to_json(f);
  if (s.eq17)
    j["eq17"] = {{"k1", s.eq17->k1},
                 {"k2", s.eq17->k2},
                 {"eb_pa", s.eq17->eb_pa},
                 {"eb_identified", s.eq17->eb_identified}};
  if (!s.validation_rmse_um.empty()) j["validation_rmse_um"] = s.validation_rmse_um;
  if (!s.best.empty()) j["best"] = s.best;
  if (!s.ablation.is_null()) j["ablation"] = s.ablation;
  if (!s.lm_vs_paper.is_null()) j["lm_vs_paper"] = s.lm_vs_paper;
  j["train_seconds"] = s.train_seconds;
  return j;
}

ModelSummary summary_from_json(const json& j) {
  ModelSummary s;
  if (j.is_null()) return s;
  if (!j.is_object()) throw EvalError("the model's summary is not a JSON object");
  check_choices(j);
  get(j, "seed", s.seed, "");
  get(j, "preset", s.preset, "");
  get(j, "search", s.search, "");
  get(j, "folds", s.folds, "");
  if (j.contains("split")) {
    SplitIds ids;
    get(j["split"], "train", ids.train, "split.");
    get(j["split"], "validation", ids.validation, "split.");
    get(j["split"], "test", ids.test, "split.");
    s.split = ids;
  }
  if (j.contains("rows")) {
    const json& r = j["rows"];
    RowsSummary o;
    RowSettings& rs = o.settings;
    get(r, "horizon", rs.horizon, "rows.");
    get(r, "window", rs.window, "rows.");
    get(r, "stride", rs.stride, "rows.");
    get(r, "history", rs.history, "rows.");
    get(r, "slope_span", rs.slope_span, "rows.");
    get(r, "lag", rs.lag, "rows.");
    get(r, "max_lag", rs.max_lag, "rows.");
    rs.flow_target = flow_target_at(r, "rows.");
    get(r, "measured_flow", rs.measured_flow, "rows.");
    get(r, "search_stride", o.search_stride, "rows.");
    get(r, "search_stride_used", o.search_stride_used, "rows.");
    get(r, "train_rows", o.train_rows, "rows.");
    get(r, "fit_rows", o.fit_rows, "rows.");
    get(r, "validation_rows", o.validation_rows, "rows.");
    get(r, "search_rows", o.search_rows, "rows.");
    get(r, "fit_max_rows", o.fit_max_rows, "rows.");
    get(r, "search_max_rows", o.search_max_rows, "rows.");
    if (r.contains("sample_period")) {
      get(r, "sample_period", o.sample_period, "rows.");
    } else if (rs.lag > 0 && r.contains("lag_s")) {  // files before sample_period was written
      double lag_s = 0;
      get(r, "lag_s", lag_s, "rows.");
      o.sample_period = lag_s / rs.lag;
    }
    s.rows = o;
  }
  if (j.contains("lag_identification")) {
    const json& l = j["lag_identification"];
    LagIdentification li;
    get(l, "identifiable", li.identifiable, "lag_identification.");
    get(l, "lag", li.lag, "lag_identification.");
    get(l, "best_shift", li.best_shift, "lag_identification.");
    get(l, "best_correlation", li.best_correlation, "lag_identification.");
    get(l, "correlation", li.correlation, "lag_identification.");
    get(l, "samples", li.samples, "lag_identification.");
    get(l, "min_correlation", s.min_lag_correlation, "lag_identification.");
    s.lag = li;
  }
  get(j, "lm_epochs", s.lm_epochs, "");
  get(j, "bp_max_iterations", s.bp_max_iterations, "");
  if (j.contains("choices")) {
    const json& c = j["choices"];
    TrainChoices t;
    t.flow_target = flow_target_at(c, "choices.");
    get(c, "slope_span", t.slope_span, "choices.");
    get(c, "stage2_flow", t.stage2_flow, "choices.");
    get(c, "stage2_target", t.stage2_target, "choices.");
    get(c, "stage3_inputs", t.stage3_inputs, "choices.");
    get(c, "early_stopping", t.early_stopping, "choices.");
    get(c, "single_inputs", t.single_inputs, "choices.");
    get(c, "residual", t.residual, "choices.");
    s.choices = t;
  }
  if (j.contains("stopping")) {
    get(j["stopping"], "rule", s.stopping.rule, "stopping.");
    get(j["stopping"], "early_stopping", s.stopping.early_stopping, "stopping.");
    get(j["stopping"], "patience", s.stopping.patience, "stopping.");
  }
  if (j.contains("stage2_loss")) {
    get(j["stage2_loss"], "weights", s.stage2_weights, "stage2_loss.");
    get(j["stage2_loss"], "noise", s.stage2_noise, "stage2_loss.");
  }
  if (j.contains("search_results"))
    for (const auto& [stage, r] : j["search_results"].items())
      s.search_results[stage] = search_from_json(stage, r);
  get(j, "search_seconds", s.search_seconds, "");
  get(j, "three_stage_search_seconds", s.three_stage_search_seconds, "");
  get(j, "train_seconds", s.train_seconds, "");
  if (j.contains("picks")) {
    const json& p = j["picks"];
    for (const auto& [stage, k] : p.items()) {
      if (stage == "paper_reported" || stage == "rules") continue;
      StagePicks sp;
      get(k, "paper_rule", sp.paper_rule, "picks." + stage + ".");
      get(k, "fewest_rule", sp.fewest_rule, "picks." + stage + ".");
      get(k, "used", sp.used, "picks." + stage + ".");
      s.picks[stage] = sp;
    }
    if (p.contains("rules")) {
      get(p["rules"], "fewest_tolerance_rmse", s.rules.fewest_tolerance, "picks.rules.");
      get(p["rules"], "stage2_output_threshold", s.rules.output_threshold, "picks.rules.");
    }
  }
  if (j.contains("final_fits"))
    for (const auto& [name, f] : j["final_fits"].items())
      s.final_fits[name] = fit_from_json(f, "final_fits." + name + ".");
  if (j.contains("eq17")) {
    Eq17Summary e;
    get(j["eq17"], "k1", e.k1, "eq17.");
    get(j["eq17"], "k2", e.k2, "eq17.");
    get(j["eq17"], "eb_pa", e.eb_pa, "eq17.");
    get(j["eq17"], "eb_identified", e.eb_identified, "eq17.");
    s.eq17 = e;
  }
  get(j, "validation_rmse_um", s.validation_rmse_um, "");
  get(j, "best", s.best, "");
  if (j.contains("ablation")) s.ablation = j["ablation"];
  if (j.contains("lm_vs_paper")) s.lm_vs_paper = j["lm_vs_paper"];
  return s;
}

ModelSummary summary_of(const predict::Model& m) {
  if (m.summary_json.empty()) return {};
  json j;
  try {
    j = json::parse(m.summary_json);
  } catch (const json::exception& e) {
    throw EvalError(std::string("the model's summary is not JSON: ") + e.what());
  }
  return summary_from_json(j);
}

void check_choices(const json& summary) {
  if (!summary.contains("choices")) return;  // models of version 1: the paper's wiring throughout
  const auto& c = summary["choices"];
  if (!c.is_object()) throw EvalError("the model's summary.choices is not an object");
  auto one_of = [&](const char* key, std::initializer_list<const char*> ok) {
    if (!c.contains(key)) return;
    const std::string v = c[key].is_string() ? c[key].get<std::string>() : c[key].dump();
    for (const char* o : ok)
      if (v == o) return;
    throw EvalError(std::string("the model was trained with ") + key + " = " + v +
                    ", which this HydroCast cannot reproduce");
  };
  for (const auto& [key, value] : c.items()) {
    if (key == "flow_target") {
      one_of("flow_target", {"lag", "measured", "theoretical"});
    } else if (key == "stage2_flow") {
      one_of("stage2_flow", {"predicted", "measured"});
    } else if (key == "stage2_target") {
      one_of("stage2_target", {"change", "absolute"});
    } else if (key == "stage3_inputs") {
      one_of("stage3_inputs", {"measured", "cascade"});
    } else if (key == "residual") {
      one_of("residual", {"x0", "kinematic"});
    } else if (key == "single_inputs") {
      one_of("single_inputs", {"paper", "cascade"});
    } else if (key == "slope_span") {
      if (!value.is_number() || value.get<double>() < 0.0)
        throw EvalError("the model's choices.slope_span is not a span >= 0 s");
    } else if (key == "early_stopping") {
      if (!value.is_boolean()) throw EvalError("the model's choices.early_stopping is not true or false");
    } else {
      throw EvalError("the model was trained with a choice '" + key +
                      "' that this HydroCast does not know and cannot reproduce (train it again, or use "
                      "the HydroCast that wrote it)");
    }
  }
}

std::vector<int> stroke_indices(const CampaignData& data, const std::vector<std::int64_t>& ids) {
  std::map<std::int64_t, int> by_id;
  for (std::size_t i = 0; i < data.strokes.size(); ++i) by_id[data.strokes[i].id] = static_cast<int>(i);
  std::vector<int> out;
  for (std::int64_t id : ids) {
    const auto it = by_id.find(id);
    if (it != by_id.end()) out.push_back(it->second);
  }
  return out;
}

std::vector<int> test_strokes_of(const CampaignData& data, const ModelSummary& s) {
  if (s.split) return stroke_indices(data, s.split->test);
  std::vector<int> all(data.strokes.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return all;
}

}  // namespace hydrocast::eval
