// Stroke detection on the measured displacement: a stroke runs from the start
// of an extension (x leaves its rest position by more than 0.2 mm) to the
// stop (speed below 0.5 mm/s for 0.2 s). After a start or a lost link the
// detector first waits for the piston to be still, so that a stroke cut by a
// lost link is never continued as a new one. Qt-free.
#pragma once

#include <deque>

#include "data/sample.hpp"

namespace hydrocast::io {

class StrokeDetector {
 public:
  enum class Step { none, started, finished };
  /// Feeds one sample; `started` means this sample is the stroke's first,
  /// `finished` that the stroke ended with this sample (inclusive).
  Step feed(const Sample& s);
  bool in_stroke() const { return moving_; }
  /// Forgets the motion history (link lost, or the source restarted).
  void reset();

  double start_threshold = 0.2e-3;  ///< m
  double stop_speed = 0.5e-3;       ///< m/s
  double stop_time = 0.2;           ///< s
  double still_time = 0.2;          ///< s of stillness before a stroke may start
  double window = 0.05;             ///< s, speed estimate window

 private:
  std::deque<Sample> hist_;  // last `window` of finite-x samples
  bool armed_ = false, moving_ = false;
  double x_rest_ = kNaN;
  double slow_since_ = kNaN, still_since_ = kNaN;
};

}  // namespace hydrocast::io
