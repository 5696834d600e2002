#include "io/stroke_detector.hpp"

#include <cmath>

namespace hydrocast::io {

void StrokeDetector::reset() {
  hist_.clear();
  armed_ = moving_ = false;
  x_rest_ = slow_since_ = still_since_ = kNaN;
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
  if (!armed_) {
    if (slow) {
      if (std::isnan(still_since_)) still_since_ = s.t;
      if (s.t - still_since_ >= still_time) {
        armed_ = true;
        x_rest_ = x;
      }
    } else {
      still_since_ = kNaN;
    }
    return Step::none;
  }
  if (slow && x < x_rest_ + 0.5 * start_threshold) x_rest_ = std::min(x_rest_, x);
  if (x < x_rest_) x_rest_ = x;  // retraction: follow it down
  if (x > x_rest_ + start_threshold && speed > stop_speed) {
    moving_ = true;
    slow_since_ = kNaN;
    return Step::started;
  }
  return Step::none;
}

}  // namespace hydrocast::io
