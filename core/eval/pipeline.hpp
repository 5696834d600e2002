// SPDX-License-Identifier: GPL-3.0-or-later
// Evaluation of HydroCast models on a campaign (docs/training.md): batched
// predictions of the cascade, the ensemble and the single BP network, metrics
// on the test strokes (by model, regime, phase and scenario), the robustness
// study and the runtime tables. Training itself is eval/train.hpp.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/dataset.hpp"
#include "eval/search.hpp"
#include "eval/summary.hpp"
#include "eval/train.hpp"
#include "predict/model.hpp"

namespace hydrocast::eval {

struct RobustnessOptions {
  std::vector<double> levels = {0.1, 0.01, 0.001};  ///< +- uniform noise, normalised units
  int repetitions = 100;
  bool shared_inputs = false;  ///< also perturb stage 2's pn, dp, T (shared with stage 1)
  std::size_t max_rows = 2000;
  std::uint64_t seed = 1;
};

/// Mean |x1(perturbed) - x1| [m] per level over rows and repetitions.
std::vector<double> robustness(const predict::Cascade& c, const std::vector<Row>& rows, const RowSettings& rs,
                               const RobustnessOptions& o);
/// At most `max` rows (0: all), evenly spaced over `rows` (kept in order).
std::vector<Row> cap_rows(const std::vector<Row>& rows, std::size_t max);

/// Least-squares slope of log(error) against log(level).
double loglog_slope(const std::vector<double>& levels, const std::vector<double>& errors);

/// Stage 3's raw inputs as the cascade feeds them, written into d3: stage 1's
/// flow in place of stage 2's measured Qs input (d2 itself unchanged), then
/// stage 2's outputs and their change of cap pressure. Returns stage 2's outputs.
Eigen::MatrixXd chain_stage3(const predict::ScaledNet& s1, const predict::ScaledNet& s2, const StageData& d1,
                             const StageData& d2, StageData& d3);

/// Cascade displacement predictions for rows, batched.
std::vector<double> cascade_batch(const predict::Cascade& c, const std::vector<Row>& rows,
                                  const RowSettings& rs);
std::vector<double> ensemble_batch(const predict::Ensemble& e, const std::vector<Row>& rows,
                                   const RowSettings& rs);
std::vector<double> single_batch(const predict::ScaledNet& n, const std::vector<Row>& rows,
                                 const RowSettings& rs);

/// Evaluation of a model on the campaign's test strokes (the split stored in
/// the model's summary): the JSON object of `hydrocast-cli evaluate --json`.
nlohmann::json evaluate_model(const CampaignData& data, const predict::Model& m,
                              const RobustnessOptions& ro = {});

/// Runtime tables as the paper's Tables 3 and 5 (docs/method.md section 3): every
/// sample of every test stroke predicted by the real-time predictor in the
/// app's mode, the test strokes grouped by load regime (the regime the model's
/// rule gives most of a stroke's samples). "cascade" times the one cascade
/// (Table 3, before the ensemble), "ensemble" the gated ensemble (Table 5)
/// when the model has one. Each: {"rows": [{"group", "predictions",
/// "max_ns", "median_ns", "lead_ms"}], "lead_safe_ms", "lead_paper_ms",
/// "horizon_ms"}. Timings are measured afresh on every call.
nlohmann::json runtime_tables_json(const CampaignData& data, const predict::Model& m);

/// The row settings a model was trained with (from its summary).
RowSettings row_settings_of(const predict::Model& m);

}  // namespace hydrocast::eval
