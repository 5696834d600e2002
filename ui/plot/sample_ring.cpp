// SPDX-License-Identifier: GPL-3.0-or-later
#include "plot/sample_ring.hpp"

#include <algorithm>
#include <cmath>

namespace hydrocast::ui {

SampleRing::SampleRing(size_t capacity) : cap_(std::max<size_t>(capacity, 1)) {}

void SampleRing::clear() { start_ = count_ = pushed_ = 0; }

void SampleRing::push(std::span<const Sample> samples) {
  pushed_ += samples.size();
  if (samples.size() >= cap_) samples = samples.subspan(samples.size() - cap_);
  for (const Sample& s : samples) {
    // the buffer grows to the capacity as samples come (memory follows the data), then wraps
    if (count_ < buf_.size()) {
      buf_[(start_ + count_) % buf_.size()] = s;
      ++count_;
    } else if (buf_.size() < cap_) {
      buf_.push_back(s);  // start_ is 0 until the buffer is full
      ++count_;
    } else {
      buf_[start_] = s;
      start_ = (start_ + 1) % buf_.size();
    }
  }
}

size_t SampleRing::nearest(double t) const {
  if (count_ == 0) return 0;
  const size_t i = lower_bound(t);
  if (i == 0) return 0;
  if (i >= count_) return count_ - 1;
  return t - at(i - 1).t <= at(i).t - t ? i - 1 : i;
}

size_t SampleRing::lower_bound(double t) const {
  size_t lo = 0, hi = count_;
  while (lo < hi) {
    const size_t mid = (lo + hi) / 2;
    if (at(mid).t < t)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

void SampleRing::decimate(Channel c, double t0, double t1, int buckets, double scale,
                          std::vector<PlotPoint>& out) const {
  out.clear();
  if (count_ == 0 || buckets <= 0 || !(t1 > t0)) return;
  const double w = (t1 - t0) / buckets;
  size_t i = lower_bound(t0);
  int b = -1;
  PlotPoint mn, mx;
  bool have = false;
  auto flush = [&] {
    if (!have) return;
    if (mn.x == mx.x && mn.y == mx.y) {
      out.push_back(mn);
    } else if (mn.x <= mx.x) {
      out.push_back(mn);
      out.push_back(mx);
    } else {
      out.push_back(mx);
      out.push_back(mn);
    }
    have = false;
  };
  for (; i < count_; ++i) {
    const Sample& s = at(i);
    if (s.t > t1) break;
    const double v = s.measured[c];
    if (!std::isfinite(v)) continue;
    const int bi = std::min(buckets - 1, static_cast<int>((s.t - t0) / w));
    if (bi != b) {
      flush();
      b = bi;
    }
    const PlotPoint p{s.t, v * scale};
    if (!have) {
      mn = mx = p;
      have = true;
    } else {
      if (p.y < mn.y) mn = p;
      if (p.y > mx.y) mx = p;
    }
  }
  flush();
}

}  // namespace hydrocast::ui
