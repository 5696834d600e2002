// SPDX-License-Identifier: GPL-3.0-or-later
// A device that prints one line of numbers per sample over a serial port (a
// microcontroller board over USB, a logger's text output), read through a
// text profile (text_profile.hpp, docs/text-stream.md). Without a time column
// the samples carry the host's time of arrival; without a sequence column
// lost lines cannot be counted (LinkStats::counts_losses is false). Lines
// that do not fit the profile are counted as malformed and skipped. Such a
// device takes no commands.
#pragma once

#include "io/calibration.hpp"
#include "io/source.hpp"
#include "io/text_profile.hpp"

namespace hydrocast::io {

struct TextStreamOptions {
  QString port;  ///< device name or path (COM3, /dev/ttyACM0, a pty)
  TextProfile profile;
  qint32 baud = 0;   ///< 0: the profile's
  int tick_ms = 20;  ///< batch period towards the receiver
  int reconnect_ms = 200;
  int identify_timeout_ms = 3000;  ///< no fitting line this long after the first opening: give up
  Calibration calibration;
};

class TextStreamSource : public ThreadedSource {
  Q_OBJECT
 public:
  explicit TextStreamSource(TextStreamOptions opt, QObject* parent = nullptr);
  ~TextStreamSource() override;
  void start() override;

 private:
  TextStreamOptions opt_;
};

}  // namespace hydrocast::io
