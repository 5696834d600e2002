// SPDX-License-Identifier: GPL-3.0-or-later
// Training every HydroCast model on a campaign (docs/training.md), as stages
// that each return a typed result:
//
//   prepare_training   split 6:2:2 by stroke, flow-lag identification, rows
//                      and stage datasets (search, final fits, validation)
//   search_nodes       the node search of every stage (10-fold CV by stroke),
//                      the pick rules, and stage 1 (and 2) fitted early where
//                      stage 2 (and 3) are trained on their outputs
//   fit_finals         the 4 networks of the model and the 9 of the ensemble
//   fit_baselines      the kinematic baseline's sample count and eq. 17
//   choose_best        every model scored on the validation strokes
//   run_studies        the optimiser ablation and LM against the paper preset
//
// train_model runs them in this order and gathers their results into the
// model and its ModelSummary (eval/summary.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "eval/baselines.hpp"
#include "eval/dataset.hpp"
#include "eval/search.hpp"
#include "eval/split.hpp"
#include "eval/summary.hpp"
#include "predict/model.hpp"

namespace hydrocast::eval {

struct TrainOptions {
  RowSettings rows;              ///< horizon, window, stride, flow target
  double search_stride = 0.5;    ///< s between rows of the node-search datasets
  std::string preset = "paper";  ///< trainer: "paper" or "lm"
  std::string search = "full";   ///< "full" (paper grids, 10 folds) or "quick"
  std::string pick = "paper";    ///< which pick rule builds the model: "paper" or "fewest"
  std::string regime_variable = "pn";
  std::uint64_t seed = 1;
  int threads = 0;
  int folds = 10;  ///< full search; quick uses quick_folds
  int quick_folds = 3;
  std::vector<int> grid = {4, 5, 6, 7, 8, 9, 10, 11, 12, 13};
  std::vector<int> quick_grid = {4, 8, 12};
  double quick_search_stride = 0.5;  ///< s between rows of the quick search datasets
  /// Row budgets (docs/training.md "Row budgets"): at most this many rows,
  /// evenly spaced in stroke order, in the node-search datasets (train +
  /// validation strokes) and in each final fit's training data (0: all rows).
  std::size_t search_max_rows = 3000;
  std::size_t quick_search_max_rows = 1500;
  std::size_t fit_max_rows = 0;
  std::size_t quick_fit_max_rows = 6000;
  int quick_lm_epochs = 100;         ///< LM epoch cap of a quick run (the full run uses trainer.lm.epochs)
  double min_lag_correlation = 0.2;  ///< the flow lag is identified only above this correlation
  bool search_single = true;         ///< the single BP network's own search (one and two layers)
  bool studies = false;              ///< run the ablation and the LM-vs-preset comparison
  /// Stage 2's flow input in training: "predicted" (stage 1's output, as at
  /// prediction: the paper's wiring, default) or "measured" (teacher forcing
  /// with the stage-1 target). See docs/training.md "Stage 2's flow input".
  std::string stage2_flow = "predicted";
  /// Stage 2's outputs: "change" (each state's change over the horizon,
  /// default) or "absolute" (the next state itself, as version 1).
  std::string stage2_target = "change";
  /// Stage 2's loss and CV score: "noise" (each output weighed by 1 / its
  /// noise^2, the noise estimated from the training strokes: default) or
  /// "equal" (every output alike, as version 1). docs/training.md "Stage 2's loss".
  std::string stage2_weights = "noise";
  /// The single BP network's inputs: "paper" (pn, pr, dp, T, qs, dx, x0, t1:
  /// the paper's Table 2, default) or "cascade" (the raw inputs the cascade
  /// sees: the same without the measured flow qs), so that single network
  /// and cascade differ in architecture only. docs/training.md "A fair contest".
  std::string single_inputs = "paper";
  /// The displacement networks' target: "x0" (x1 - x0, default) or
  /// "kinematic" (x1 - (x0 + dx h / window): what the kinematic extrapolation
  /// misses), for the single network and for stage 3, whose base reads the
  /// cascade's own dx input (predict::Cascade::stage3_dx_gain).
  std::string residual = "x0";
  /// The dx feature from the least-squares slope over the last N samples,
  /// as the kinematic baseline fits it (0: the paper's two-point change;
  /// N >= 2): sets rows.slope_span = (N - 1) x the campaign's sample period
  /// and rows.history >= N. docs/training.md "History".
  int history_samples = 0;
  PickRules rules;
  TrainerSpec trainer;
  /// Distributed node search (SearchSettings::rank, ranks, combine).
  int rank = 0;
  int ranks = 1;
  std::function<void(std::vector<double>&)> combine;
  /// Node grids of single stages ("stage1", "stage2", "stage3", "single_bp"),
  /// overriding grid / quick_grid for that stage (stage 2 and single_bp take
  /// pairs over the grid as well).
  std::map<std::string, std::vector<int>> stage_grids;
  /// progress(fraction 0..1, what): return false to cancel.
  std::function<bool(double, const std::string&)> progress;
  /// After each (candidate, fold) CV task: the stage, the candidate's hidden
  /// layer sizes, the fold and its normalised CV MSE (serialised calls).
  std::function<void(const std::string& stage, const std::vector<int>& hidden, int fold, double score)>
      cv_task;
};

/// The datasets of every stage on one set of rows.
struct StageSet {
  StageData s1, s2, s3, single;
};
/// `stage2_noise`: stage 2's target noise (StageData::target_noise; empty: equal weights).
/// `single_flow`: the single network's inputs include the measured flow;
/// `kinematic_residual`: the single network's and stage 3's targets are over
/// the kinematic extrapolation (stage 3's through StageData::base).
StageSet stages_of(const std::vector<Row>& rows, const RowSettings& rs,
                   const Eigen::VectorXd& stage2_noise = {}, bool single_flow = true,
                   bool kinematic_residual = false);

/// prepare_training's result: the split, the rows and how the stages are wired.
struct Prepared {
  StrokeSplit split;
  std::vector<int> trainval;  ///< train + validation strokes, sorted
  bool quick = false;
  int folds = 10;
  RowSettings rs;         ///< with the identified lag
  RowSettings rs_search;  ///< the node search's stride
  LagIdentification lag;
  std::vector<Row> rows_train, rows_val;
  std::vector<Row> rows_search;  ///< train + validation rows at the search stride, within its budget
  std::vector<Row> rows_fit;     ///< training rows within the final fits' budget
  std::size_t search_cap = 0, fit_cap = 0;
  StageSet search_sets;  ///< on rows_search
  StageSet fit_sets;     ///< on rows_fit
  bool chained = true;   ///< stage 2 trained on stage 1's flow
  bool chain3 = false;   ///< stage 3 trained on the cascade's stage-2 outputs (theoretical flow target)
  int stage2_residual = kResidualAll;
  bool kinematic_residual = false;  ///< single BP and stage 3 learn over the kinematic extrapolation
  bool single_flow = true;          ///< the single network sees the measured flow (single_inputs "paper")
  Eigen::VectorXd stage2_noise;     ///< stage 2's target noise [SI] (empty with stage2_weights "equal")
  SearchSettings search;            ///< folds, seed, trainer, rules, distribution
};
Prepared prepare_training(const CampaignData& data, const TrainOptions& opt);

/// search_nodes' result.
struct NodeSearches {
  std::map<std::string, StageSearch> found;             ///< by stage
  std::map<std::string, std::vector<int>> used;         ///< hidden layers the pick rule gives each stage
  std::optional<FitResult> stage1_final, stage2_final;  ///< fitted during the search when chained
  double seconds = 0, three_stage_seconds = 0;
};
/// Runs the node searches; may rewrite p.search_sets / p.fit_sets with the
/// outputs of stage 1 (and 2) where the later stages are trained on them.
/// progress(fraction of the search 0..1, what): false cancels.
NodeSearches search_nodes(Prepared& p, const TrainOptions& opt,
                          const std::function<bool(double, const std::string&)>& progress = {});

/// fit_finals' result: the model's networks and the ensemble's.
struct FinalFits {
  static constexpr std::size_t kCount = 13;
  /// stage1, stage2, stage3, single_bp, low.stage1 .. high.stage3
  static const std::array<const char*, kCount>& names();
  std::array<FitResult, kCount> fits;
  predict::RegimeRule rule;
};
FinalFits fit_finals(Prepared& p, const NodeSearches& s, const TrainOptions& opt);

struct BaselineFits {
  int kinematic_n = 0;
  Eq17Fit eq17;
};
BaselineFits fit_baselines(const CampaignData& data, const Prepared& p);

/// The input envelope of the training rows (the predictor's out-of-range flag).
predict::Envelope envelope_of(const std::vector<Row>& rows);

/// Every model's RMSE against the measured displacement on the validation
/// strokes [um], and the smallest.
struct Choice {
  std::map<std::string, double> validation_rmse_um;
  std::string best;
};
Choice choose_best(const CampaignData& data, const predict::Model& m, const Prepared& p);

struct Studies {
  nlohmann::json ablation, lm_vs_paper;
};
Studies run_studies(const Prepared& p, const NodeSearches& s, const TrainOptions& opt);

struct TrainOutput {
  predict::Model model;
  ModelSummary summary;  ///< also stored in model.summary_json
};

TrainOutput train_model(const CampaignData& data, const TrainOptions& opt);

}  // namespace hydrocast::eval
