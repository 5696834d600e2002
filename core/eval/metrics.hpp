// SPDX-License-Identifier: GPL-3.0-or-later
// Error metrics of a displacement prediction (docs/method.md section 3): MAE,
// RMSE, R^2 (eq. 23-25) and the maximum absolute error, in metres.
#pragma once

#include <cstddef>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace hydrocast::eval {

struct Metrics {
  double mae = 0, rmse = 0, r2 = 0, max = 0;  ///< m (r2 dimensionless)
  std::size_t n = 0;
};

/// Metrics of pred against ref over the pairs where both are finite.
/// R^2 = 1 - sum (ref - pred)^2 / sum (ref - mean ref)^2.
Metrics compute_metrics(const std::vector<double>& pred, const std::vector<double>& ref);

/// {"mae_um", "rmse_um", "r2", "max_um", "rmse_pct_stroke", "mae_pct_stroke", "max_pct_stroke", "n"}
nlohmann::json metrics_json(const Metrics& m, double stroke_m);

}  // namespace hydrocast::eval
