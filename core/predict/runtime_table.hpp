// SPDX-License-Identifier: GPL-3.0-or-later
// Runtime tables as the paper's Tables 3 and 5 (docs/method.md section 3): per
// group of test strokes, the maximum and median time of one prediction and
// the lead time left of the horizon for valve switching and oil buffering.
// Each row's lead time is horizon - its maximum. For the table as a whole the
// safe figure is horizon - the largest maximum; the paper's own calculation
// takes the smallest entry of its table (horizon - the smallest group
// maximum: 100 - 25.43 = 74.57 ms in its Table 5, where the safe figure is
// 100 - 27.82 = 72.18 ms), given beside it.
#pragma once

#include <string>
#include <vector>

#include "predict/model.hpp"
#include "predict/realtime.hpp"

namespace hydrocast::predict {

struct StrokeGroup {
  std::string name;                            ///< e.g. "low load", "group 1"
  std::vector<std::vector<Features>> strokes;  ///< samples of each test stroke
};

struct RuntimeRow {
  std::string name;
  long predictions = 0;
  double max_ns = 0, median_ns = 0, min_ns = 0;
  double lead_ms = 0;  ///< horizon - max
};

struct RuntimeTable {
  double horizon_s = 0;
  std::vector<RuntimeRow> rows;
  double lead_safe_ms = 0;   ///< horizon - the largest group maximum
  double lead_paper_ms = 0;  ///< horizon - the smallest group maximum (the paper's calculation)
};

/// Times every prediction (one steady_clock reading before and after each
/// call) of every sample of every stroke; the clock's own overhead (median of
/// back-to-back readings) is subtracted. Throws std::invalid_argument on an
/// empty group.
RuntimeTable runtime_table(const Model& m, const std::vector<StrokeGroup>& groups,
                           ExpMode mode = ExpMode::Fast);

/// Markdown table: group | predictions | max | median | lead time, then the
/// safe and the paper's lead times.
std::string runtime_table_markdown(const RuntimeTable& t);

}  // namespace hydrocast::predict
