// SPDX-License-Identifier: GPL-3.0-or-later
// The training summary of a HydroCast model as one typed record
// (docs/model-format.md "summary"): how the model was trained (split, rows,
// choices, stopping), what the node search found and picked, how each final
// fit ended, the fitted baselines and the validation scores. It is written to
// and read from the model file's JSON in this one place; `evaluate`,
// `position`, the report and the views read it through summary_of().
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/dataset.hpp"
#include "eval/search.hpp"
#include "predict/model.hpp"

namespace hydrocast::eval {

/// Stroke ids of the 6:2:2 split.
struct SplitIds {
  std::vector<std::int64_t> train, validation, test;
};

/// The rows the model was trained on: settings and counts.
struct RowsSummary {
  RowSettings settings;        ///< horizon, window, stride, history, slope span, lag, max lag, flow target
  double search_stride = 0.5;  ///< s, as asked
  double search_stride_used = 0.5;  ///< s, as used (a quick search may widen it)
  std::size_t train_rows = 0, fit_rows = 0, validation_rows = 0, search_rows = 0;
  std::size_t fit_max_rows = 0, search_max_rows = 0;  ///< row budgets (0: all rows)
  double sample_period = 0.01;                        ///< s (gives lag_s in the file)
};

/// What evaluate must be able to reproduce (check_choices).
struct TrainChoices {
  FlowTarget flow_target = FlowTarget::LagShifted;
  double slope_span = 0.0;                 ///< s (0: two-point dx)
  std::string stage2_flow = "predicted";   ///< "predicted" | "measured"
  std::string stage2_target = "absolute";  ///< "change" | "absolute" (version 1: absolute)
  std::string stage3_inputs = "measured";  ///< "measured" | "cascade"
  bool early_stopping = false;
  /// the single network's inputs: "paper" | "cascade" (without the measured flow)
  std::string single_inputs = "paper";
  std::string residual = "x0";  ///< the single network's target: "x0" | "kinematic"
};

struct StoppingSummary {
  std::string rule;  ///< "goal or max iterations" (paper preset) or "lm"
  bool early_stopping = false;
  int patience = 0;
};

/// Hidden layer sizes the two pick rules gave a stage, and the ones used.
struct StagePicks {
  std::vector<int> paper_rule, fewest_rule, used;
};

/// How one final fit ended.
struct FitSummary {
  double train_mse = 0, val_mse = 0;
  int iterations = 0, best_iteration = 0;
  double seconds = 0;
  std::string stop;
  double goal_mse = 0;  ///< the paper preset's goal (0: none, LM)
};
FitSummary fit_summary(const FitResult& f);

struct Eq17Summary {
  double k1 = 0, k2 = 0, eb_pa = 0;
  bool eb_identified = false;
};

struct ModelSummary {
  std::uint64_t seed = 1;
  std::string preset, search;
  int folds = 0;
  std::optional<SplitIds> split;  ///< none: a model without a split (every stroke is "test")
  std::optional<RowsSummary> rows;
  std::optional<LagIdentification> lag;
  double min_lag_correlation = 0.2;
  int lm_epochs = 0, bp_max_iterations = 0;
  std::optional<TrainChoices> choices;  ///< none: a version-1 model (the paper's wiring throughout)
  StoppingSummary stopping;
  /// Stage 2's loss weights: "noise" or "equal" (empty: a file from before
  /// the choice, equal weights), and the noise of each target [SI] they came from.
  std::string stage2_weights;
  std::map<std::string, double> stage2_noise;
  std::map<std::string, StageSearch> search_results;  ///< by stage: stage1, stage2, stage3, single_bp
  double search_seconds = 0, three_stage_search_seconds = 0, train_seconds = 0;
  std::map<std::string, StagePicks> picks;  ///< by stage
  PickRules rules;
  std::map<std::string, FitSummary> final_fits;  ///< stage1 .. single_bp, low.stage1 .. high.stage3
  std::optional<Eq17Summary> eq17;
  std::map<std::string, double> validation_rmse_um;  ///< by model, against the measured displacement
  std::string best;
  /// The optional studies (train --studies): kept as the JSON they were
  /// written as, null when not run (docs/training.md "Studies").
  nlohmann::json ablation, lm_vs_paper;

  /// The row settings the model was trained with (defaults where unknown).
  RowSettings row_settings() const;
};

/// The node counts the paper reports per stage (docs/method.md section 3).
const std::map<std::string, std::vector<int>>& paper_reported_picks();

nlohmann::json to_json(const ModelSummary& s);
/// Reads a summary, tolerant of the keys older HydroCast files lack. Throws
/// EvalError when a key has the wrong type or the choices hold one this
/// HydroCast cannot reproduce (check_choices).
ModelSummary summary_from_json(const nlohmann::json& j);
/// The summary stored in a model (an empty summary for a model without one).
ModelSummary summary_of(const predict::Model& m);

/// Throws EvalError naming the choice when the summary's "choices" (how the
/// model was trained: flow target, dx slope span, stage-2 flow input and
/// target, stage-3 inputs, early stopping) hold one this HydroCast cannot
/// reproduce, or a choice it does not know.
void check_choices(const nlohmann::json& summary);

/// Indices into data.strokes of the given stroke ids (ids not in the campaign skipped).
std::vector<int> stroke_indices(const CampaignData& data, const std::vector<std::int64_t>& ids);
/// Indices of the model's test strokes: the split's test part, or every
/// stroke when the summary has no split.
std::vector<int> test_strokes_of(const CampaignData& data, const ModelSummary& s);

}  // namespace hydrocast::eval
