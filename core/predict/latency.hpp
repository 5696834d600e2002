// SPDX-License-Identifier: GPL-3.0-or-later
// Latency of one prediction of the whole cascade with gating, measured the
// same way for the real-time predictor and for FANN's fann_run on the same
// networks (fann_cascade.hpp), in the same run.
//
// Method: calls are timed in blocks of kLatencyBlock with steady_clock, the
// block's time divided by its calls is one observation; median and p99 are
// over all blocks. "Independent" calls take consecutive samples with no data
// dependence between them (the CPU may overlap them); "chained" calls feed
// each prediction's x1 into the next call's x (x = sample.x + 1e-9 * previous
// x1), so each call waits for the previous one: the true latency.
#pragma once

#include <vector>

#include "predict/model.hpp"
#include "predict/realtime.hpp"

namespace hydrocast::predict {

inline constexpr int kLatencyBlock = 16;

struct LatencyFigures {
  double median = 0, p99 = 0;                  ///< ns per prediction, independent calls
  double chained_median = 0, chained_p99 = 0;  ///< ns, chained calls
  /// FANN's fann_run on the same networks; NaN when the build has no libfann.
  double fann_median = 0, fann_p99 = 0, fann_chained_median = 0;
  /// Largest relative difference between the predictor (exact mode) and FANN
  /// over the samples; NaN without libfann.
  double fann_max_rel_diff = 0;
  ExpMode mode = ExpMode::Exact;  ///< mode of the timed predictor
  bool simd = false;              ///< the timed predictor ran the AVX2 + FMA kernel
  long blocks = 0;                ///< observations behind each median
};

/// The mode the application uses for live prediction: the fast exponential
/// and the scalers folded into the weights (outputs within 1e-6 relative of
/// the exact mode, tested; about 1.5x faster). The comparisons with FANN and
/// the exported C use the exact mode.
inline constexpr ExpMode kAppExpMode = ExpMode::Fast;

/// Times `rounds` passes over `samples` (at least 1 sample). Throws
/// std::invalid_argument on an empty sample set.
LatencyFigures measure_latency(const Model& m, const std::vector<Features>& samples,
                               ExpMode mode = kAppExpMode, int rounds = 0);

}  // namespace hydrocast::predict
