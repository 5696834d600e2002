// SPDX-License-Identifier: GPL-3.0-or-later
#include "eval/split.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "eval/dataset.hpp"
#include "nn/random.hpp"

namespace hydrocast::eval {

void shuffle(std::vector<int>& v, std::uint64_t seed) {
  nn::Rng rng(seed);
  for (std::size_t i = v.size(); i > 1; --i) {
    const auto j = static_cast<std::size_t>(nn::uniform01(rng) * static_cast<double>(i));
    std::swap(v[i - 1], v[std::min(j, i - 1)]);
  }
}

StrokeSplit split_strokes(int n, std::uint64_t seed, double train, double validation) {
  if (n < 3)
    throw EvalError("a train/validation/test split needs at least 3 strokes, the campaign has " +
                    std::to_string(n));
  std::vector<int> idx(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) idx[static_cast<std::size_t>(i)] = i;
  shuffle(idx, seed);
  const int ntr = static_cast<int>(std::lround(train * n));
  const int nva = static_cast<int>(std::lround(validation * n));
  if (ntr < 1 || nva < 1 || ntr + nva >= n)
    throw EvalError("split ratios leave an empty part for " + std::to_string(n) + " strokes");
  StrokeSplit s;
  s.train.assign(idx.begin(), idx.begin() + ntr);
  s.validation.assign(idx.begin() + ntr, idx.begin() + ntr + nva);
  s.test.assign(idx.begin() + ntr + nva, idx.end());
  for (auto* v : {&s.train, &s.validation, &s.test}) std::sort(v->begin(), v->end());
  return s;
}

std::vector<std::vector<int>> kfold(const std::vector<int>& strokes, int k, std::uint64_t seed) {
  if (k < 2) throw EvalError("cross-validation needs at least 2 folds");
  if (static_cast<int>(strokes.size()) < k)
    throw EvalError(std::to_string(k) + "-fold cross-validation needs at least " + std::to_string(k) +
                    " strokes, got " + std::to_string(strokes.size()));
  std::vector<int> v = strokes;
  shuffle(v, seed);
  std::vector<std::vector<int>> folds(static_cast<std::size_t>(k));
  for (std::size_t i = 0; i < v.size(); ++i) folds[i % static_cast<std::size_t>(k)].push_back(v[i]);
  for (auto& f : folds) std::sort(f.begin(), f.end());
  return folds;
}

std::vector<int> complement(const std::vector<int>& all, const std::vector<int>& fold) {
  std::vector<int> out;
  for (int s : all)
    if (std::find(fold.begin(), fold.end(), s) == fold.end()) out.push_back(s);
  return out;
}

}  // namespace hydrocast::eval
