// SPDX-License-Identifier: GPL-3.0-or-later
// Training one stage network and the node search of HydroCast
// (docs/training.md): k-fold cross-validation by stroke over train +
// validation, early stopping on an inner split (by stroke) of the training
// folds only, every CV error kept, two pick rules, all cores used.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "eval/dataset.hpp"
#include "nn/backprop.hpp"
#include "nn/levenberg_marquardt.hpp"
#include "predict/model.hpp"

namespace hydrocast::eval {

/// The trainer of every fit. The paper preset stops by the paper's rule: the
/// goal or 2000 iterations (docs/training.md "Stopping"). Each stage's goal is
/// the paper's relative tolerance (1 um over the 233.642 mm displacement
/// range) of its own target's range: for the flow and state networks that is
/// the normalised goal itself; a displacement network learns x1 - x0, whose
/// range is millimetres, so its goal is 1 um over that range. Early stopping
/// on the inner split (patience 200 checks) only when asked.
struct TrainerSpec {
  std::string trainer = "paper";  ///< "paper" (train_backprop, paper preset) or "lm" (train_lm)
  nn::BackpropConfig bp;          ///< paper preset
  nn::LmConfig lm;
  double inner_fraction = 0.2;  ///< strokes of the training part held out (early stopping, validation MSE)
  TrainerSpec() {
    bp.early_stopping = false;
    bp.patience = 200;
  }
};

/// The paper preset's goal (normalised MSE) for a network whose target has
/// the given range [m for a displacement target]: (1 um / range)^2 for a
/// displacement target, nn::kPaperGoalMse otherwise.
double paper_goal_mse(bool displacement_target, double target_range);

/// Rows of `d` (columns) whose stroke is in `strokes`.
StageData select_strokes(const StageData& d, const std::vector<Row>& rows, const std::vector<int>& strokes);

/// Fits the scalers on `train`, trains a network with the given hidden
/// layers, early stopping on `stop` (may be null). residual_input >= 0:
/// the network learns y - x[residual_input].
struct FitResult {
  predict::ScaledNet net;
  nn::TrainResult result;
  double goal_mse = 0.0;  ///< the stopping goal used (paper preset; 0 for LM's own)
};
/// residual_input == kResidualAll: every output k is learned as its change
/// over input k (ScaledNet::residual_all; stage 2's change over the horizon).
inline constexpr int kResidualAll = -2;
FitResult fit_stage(const StageData& train, const StageData* stop, const std::vector<int>& hidden,
                    int residual_input, const TrainerSpec& spec, std::uint64_t seed,
                    const nn::ProgressFn& progress = {});

/// Weights 1 / s_k^2 of outputs whose noise is s_k (in whatever units the
/// errors are compared in), normalised to mean 1; empty (equal weights) when
/// an s_k is zero or not finite.
Eigen::VectorXd inverse_noise_weights(const Eigen::VectorXd& s);
/// The loss weight of each output of `d` in the scaled units of `out`
/// (inverse_noise_weights); empty when d has no target noise.
Eigen::VectorXd output_weights(const StageData& d, const nn::MinMaxScaler& out);

/// Raw outputs (outputs x rows) of a scaled network on raw inputs.
Eigen::MatrixXd predict_batch(const predict::ScaledNet& net, const Eigen::MatrixXd& raw_x);

/// One candidate of the node search.
struct CvPoint {
  std::vector<int> hidden;
  std::vector<std::vector<double>> fold_rmse;  ///< [fold][output], SI units, held-out fold
  std::vector<double> rmse;                    ///< per output over all held-out rows, SI
  /// mean over outputs of w_o (rmse / output range)^2: normalised CV MSE, with
  /// w_o = 1, or 1 / noise^2 in range units (mean 1) when the stage's targets
  /// carry their noise (StageData::target_noise)
  double score = 0;
  int total_nodes() const;
};

struct PickRules {
  double fewest_tolerance = 0.05;  ///< rule 2: CV RMSE within 5 % of the best
  double output_threshold = 0.10;  ///< stage 2 paper rule: each output within 10 % of its best
};

struct StageSearch {
  std::string stage;
  std::vector<CvPoint> points;
  int pick_paper = -1;  ///< index into points
  int pick_fewest = -1;
  double seconds = 0;
};

/// The paper's rule: smallest CV error (multi_output = false) or, for a
/// multi-output stage, the fewest nodes among points whose every output's CV
/// RMSE is within (1 + output_threshold) of that output's best (falls back to
/// the smallest error when none qualifies).
int pick_paper(const std::vector<CvPoint>& pts, bool multi_output, const PickRules& rules);
/// Fewest nodes among points with sqrt(score) <= (1 + tol) sqrt(best score); ties by score.
int pick_fewest(const std::vector<CvPoint>& pts, const PickRules& rules);

struct SearchSettings {
  int folds = 10;
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0: all cores
  TrainerSpec trainer;
  PickRules rules;
  /// Distributed search (MPI, docs/training.md): this process runs the
  /// (candidate, fold) tasks t with t % ranks == rank on its threads;
  /// `combine` sums a vector elementwise over all processes (an allreduce),
  /// so every process ends with every task's result. Task seeds do not
  /// depend on the distribution, so the picks equal a single process's.
  int rank = 0;
  int ranks = 1;
  std::function<void(std::vector<double>&)> combine;
  /// Called (serialised) after each (candidate, fold) task of this process
  /// with the held-out fold's normalised MSE (the score of CvPoint, on one
  /// fold), so that a view can draw the CV curves as they fill in.
  std::function<void(int candidate, int fold, double fold_score)> task_done;
};

/// Runs the CV over every candidate. `data` holds the rows of `strokes`
/// (train + validation) with `rows` giving each column's stroke.
/// progress(done, total) after each (candidate, fold) task; return false to cancel.
StageSearch node_search(const std::string& stage, const StageData& data, const std::vector<Row>& rows,
                        const std::vector<int>& strokes, const std::vector<std::vector<int>>& candidates,
                        int residual_input, const SearchSettings& s,
                        const std::function<bool(int, int)>& progress = {});

/// A single (candidate, fold) CV task, the unit the parallel and distributed drivers share.
std::vector<double> cv_task(const StageData& data, const std::vector<Row>& rows,
                            const std::vector<int>& strokes, const std::vector<std::vector<int>>& folds,
                            const std::vector<int>& hidden, int fold, int residual_input,
                            const SearchSettings& s, std::uint64_t task_seed);

nlohmann::json search_json(const StageSearch& s);

/// Runs fn(i) for i in [0, n) on `threads` threads (0: all cores); rethrows the first exception.
void parallel_for(int n, int threads, const std::function<void(int)>& fn);

/// Seed of a sub-task derived from a base seed and integers (splitmix64).
std::uint64_t derive_seed(std::uint64_t base, std::uint64_t a, std::uint64_t b = 0, std::uint64_t c = 0);

}  // namespace hydrocast::eval
