// SPDX-License-Identifier: GPL-3.0-or-later
// The one stroke detector of HydroCast (docs/acquisition.md, "Strokes"), used
// by the protocol runner, the wizard and the acquisition alike: a stroke runs
// from the start of an extension (x above its rest position by more than
// 0.2 mm while moving faster than 0.5 mm/s) to the stop (speed below
// 0.5 mm/s for 0.2 s), the speed the displacement's change over the last
// 50 ms. Without a command to go by (acquisition), after a start or a lost
// link the detector first waits for 0.2 s of stillness, so that a stroke cut
// by a lost link is never continued as a new one; a caller that has just
// commanded the extension says so (expect_motion) and need not wait. The rest
// position is the lowest position of the slow samples of the last 0.2 s,
// whenever the detector was armed, so that every caller that fed the same
// samples starts the stroke at the same one.
#pragma once

#include <deque>

#include "data/sample.hpp"

namespace hydrocast {

class StrokeDetector {
 public:
  enum class Step { none, started, finished };
  /// Feeds one sample; `started` means this sample is the stroke's first,
  /// `finished` that the stroke ended with this sample (inclusive).
  Step feed(const Sample& s);
  bool in_stroke() const { return moving_; }
  /// Forgets the motion history (link lost, or the source restarted).
  void reset();
  /// The extension was just commanded with the piston at rest: armed now,
  /// without the wait for stillness (the protocol runner and the wizard,
  /// which feed the samples before the command too). The motion history is kept.
  void expect_motion();

  double start_threshold = 0.2e-3;  ///< m
  double stop_speed = 0.5e-3;       ///< m/s
  double stop_time = 0.2;           ///< s
  double still_time = 0.2;          ///< s of stillness before a stroke may start
  double window = 0.05;             ///< s, speed estimate window

 private:
  std::deque<Sample> hist_;  // last `window` of finite-x samples
  struct Rest {
    double t, x;
  };
  std::deque<Rest> rest_;  // slow samples of the last still_time, while not moving
  bool armed_ = false, moving_ = false;
  double x_rest_ = kNaN;
  double slow_since_ = kNaN, still_since_ = kNaN;
};

}  // namespace hydrocast
