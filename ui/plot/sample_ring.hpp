// SPDX-License-Identifier: GPL-3.0-or-later
// The live view's own ring buffer of samples (its memory grows with the
// samples up to the capacity) and its min/max decimation to
// about the plot's pixel width: each bucket contributes its minimum and its
// maximum (in time order), so spikes survive and the point count stays
// bounded whatever the input rate.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "data/sample.hpp"

namespace hydrocast::ui {

struct PlotPoint {
  double x = 0, y = 0;
};

class SampleRing {
 public:
  explicit SampleRing(size_t capacity);
  void push(std::span<const Sample> samples);
  void clear();
  size_t size() const { return count_; }
  size_t capacity() const { return cap_; }
  /// i-th oldest sample (0 <= i < size()).
  const Sample& at(size_t i) const { return buf_[(start_ + i) % buf_.size()]; }
  const Sample& back() const { return at(count_ - 1); }
  const Sample& front() const { return at(0); }
  /// Index of the sample nearest device time t (size() when empty).
  size_t nearest(double t) const;
  /// Samples pushed since construction or clear(), including those the ring has dropped since.
  size_t pushed() const { return pushed_; }
  /// Min/max decimation of channel c over device time [t0, t1] into `buckets`
  /// buckets; values multiplied by scale; NaN readings skipped. Out is replaced.
  void decimate(Channel c, double t0, double t1, int buckets, double scale,
                std::vector<PlotPoint>& out) const;

 private:
  size_t lower_bound(double t) const;
  size_t cap_;
  std::vector<Sample> buf_;
  size_t start_ = 0, count_ = 0, pushed_ = 0;
};

}  // namespace hydrocast::ui
