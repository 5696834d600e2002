// SPDX-License-Identifier: GPL-3.0-or-later
#include "eval/metrics.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "eval/dataset.hpp"

namespace hydrocast::eval {

Metrics compute_metrics(const std::vector<double>& pred, const std::vector<double>& ref) {
  if (pred.size() != ref.size()) throw EvalError("metrics: prediction and reference differ in length");
  Metrics m;
  double sum_ref = 0;
  for (std::size_t i = 0; i < pred.size(); ++i) {
    if (!std::isfinite(pred[i]) || !std::isfinite(ref[i])) continue;
    const double e = std::abs(pred[i] - ref[i]);
    m.mae += e;
    m.rmse += e * e;
    m.max = std::max(m.max, e);
    sum_ref += ref[i];
    ++m.n;
  }
  if (m.n == 0) {
    m.mae = m.rmse = m.r2 = m.max = std::nan("");
    return m;
  }
  const double n = static_cast<double>(m.n);
  const double mean = sum_ref / n;
  double sst = 0;
  for (std::size_t i = 0; i < pred.size(); ++i)
    if (std::isfinite(pred[i]) && std::isfinite(ref[i])) sst += (ref[i] - mean) * (ref[i] - mean);
  m.r2 = sst > 0 ? 1.0 - m.rmse / sst : std::nan("");
  m.mae /= n;
  m.rmse = std::sqrt(m.rmse / n);
  return m;
}

nlohmann::json metrics_json(const Metrics& m, double stroke_m) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"mae_um", num(m.mae * 1e6)},
          {"rmse_um", num(m.rmse * 1e6)},
          {"r2", num(m.r2)},
          {"max_um", num(m.max * 1e6)},
          {"rmse_pct_stroke", num(100.0 * m.rmse / stroke_m)},
          {"mae_pct_stroke", num(100.0 * m.mae / stroke_m)},
          {"max_pct_stroke", num(100.0 * m.max / stroke_m)},
          {"n", m.n}};
}

}  // namespace hydrocast::eval
