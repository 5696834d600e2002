// SPDX-License-Identifier: GPL-3.0-or-later
#include "data/stroke_detector.hpp"

#include <algorithm>
#include <cmath>

namespace hydrocast {

void StrokeDetector::reset() {
  hist_.clear();
  rest_.clear();
  armed_ = moving_ = false;
  x_rest_ = slow_since_ = still_since_ = kNaN;
}

void StrokeDetector::expect_motion() {
  if (moving_) return;
  armed_ = true;
}

StrokeDetector::Step StrokeDetector::feed(const Sample& s) {
  const double x = s.measured.x;
  if (!std::isfinite(x)) return Step::none;
  hist_.push_back(s);
  while (hist_.size() > 2 && hist_.front().t < s.t - window) hist_.pop_front();
  double speed = kNaN;
  if (hist_.size() >= 2 && s.t - hist_.front().t > 0.5 * window)
    speed = (x - hist_.front().measured.x) / (s.t - hist_.front().t);
  if (!std::isfinite(speed)) return Step::none;
  const bool slow = std::abs(speed) < stop_speed;

  if (moving_) {
    if (speed < stop_speed) {
      if (std::isnan(slow_since_)) slow_since_ = s.t;
      if (s.t - slow_since_ >= stop_time) {
        moving_ = false;
        rest_.clear();
        x_rest_ = x;
        still_since_ = s.t;
        slow_since_ = kNaN;
        return Step::finished;
      }
    } else {
      slow_since_ = kNaN;
    }
    return Step::none;
  }
  // the rest: the lowest slow position of the last still_time (following a retraction down)
  if (slow) rest_.push_back({s.t, x});
  while (!rest_.empty() && rest_.front().t < s.t - still_time) rest_.pop_front();
  if (!rest_.empty()) {
    x_rest_ = rest_.front().x;
    for (const Rest& r : rest_) x_rest_ = std::min(x_rest_, r.x);
  } else if (std::isnan(x_rest_)) {
    x_rest_ = x;
  }
  if (!armed_) {
    if (slow) {
      if (std::isnan(still_since_)) still_since_ = s.t;
      if (s.t - still_since_ >= still_time) armed_ = true;
    } else {
      still_since_ = kNaN;
    }
    return Step::none;
  }
  if (x > x_rest_ + start_threshold && speed > stop_speed) {
    moving_ = true;
    slow_since_ = kNaN;
    return Step::started;
  }
  return Step::none;
}

}  // namespace hydrocast
