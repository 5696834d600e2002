// SPDX-License-Identifier: GPL-3.0-or-later
// Splits by stroke (never by sample): train / validation / test 6:2:2 and
// k folds for cross-validation, reproducible from a seed.
#pragma once

#include <cstdint>
#include <vector>

namespace hydrocast::eval {

struct StrokeSplit {
  std::vector<int> train, validation, test;  ///< indices into the campaign's strokes, ascending
};

/// Shuffles stroke indices 0..n-1 with the seed and cuts them in the ratios
/// train : validation : test (default 6 : 2 : 2). Throws EvalError for
/// fewer than 3 strokes or ratios that leave a part empty.
StrokeSplit split_strokes(int n, std::uint64_t seed, double train = 0.6, double validation = 0.2);

/// k folds of the given strokes (shuffled with the seed, dealt round robin),
/// each ascending. Throws EvalError if there are fewer strokes than folds.
std::vector<std::vector<int>> kfold(const std::vector<int>& strokes, int k, std::uint64_t seed);

/// Every stroke of `all` not in `fold`.
std::vector<int> complement(const std::vector<int>& all, const std::vector<int>& fold);

/// Fisher-Yates shuffle with nn::Rng (platform independent).
void shuffle(std::vector<int>& v, std::uint64_t seed);

}  // namespace hydrocast::eval
