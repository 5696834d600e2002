// SPDX-License-Identifier: GPL-3.0-or-later
// A campaign file played back as a Source: its samples (strokes and
// continuous acquisition, in device-time order within each epoch) in
// batches from a thread of its own, which also reads the file, in real time
// (scaled by `speed`) or as fast as possible (speed 0). For a display that
// runs on (the desktop app's replay) it can loop, on one continuous clock: each
// sample keeps its spacing from the one before, the gaps between strokes and
// the jumps of a new epoch are closed, and the sequence numbers run on.
#pragma once

#include <filesystem>

#include "io/source.hpp"

namespace hydrocast::io {

struct ReplayOptions {
  double speed = 1.0;             ///< device seconds per wall second; 0: as fast as possible
  bool loop = false;              ///< start again after the last sample (with continuous_clock)
  bool continuous_clock = false;  ///< time and sequence rewritten as one run (gaps closed)
  int tick_ms = 20;               ///< batch period
};

class ReplaySource : public ThreadedSource {
  Q_OBJECT
 public:
  /// The file is read when the source starts, on its thread: a file that cannot be read sets the state
  /// failed with one error naming it.
  explicit ReplaySource(std::filesystem::path campaign, ReplayOptions o = {}, QObject* parent = nullptr);
  ~ReplaySource() override;
  void start() override;
  void stop() override;

 private:
  std::filesystem::path path_;
  ReplayOptions opt_;
};

}  // namespace hydrocast::io
