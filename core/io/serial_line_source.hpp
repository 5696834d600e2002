// SPDX-License-Identifier: GPL-3.0-or-later
// The DAQ line protocol v1 over a serial port (docs/daq-protocol.md,
// docs/acquisition.md). The QSerialPort is created and used in a worker
// thread; per-frame work (framing, decoding, sequence tracking, calibration)
// runs there with direct calls, and samples leave in batches at tick rate.
// A lost link (ResourceError, or the ReadError flood a pseudo-terminal
// gives) closes the port and reopens it on a timer, with one error per
// disconnect (link_lifecycle.hpp). A port that delivers bytes but no valid
// frame within `identify_timeout_ms` of the first opening is reported as not
// a HydroCast device (or a wrong baud rate) and given up; after the link was
// up, such a reopening counts as still lost and is retried.
#pragma once

#include <QString>
#include <QThread>
#include <atomic>
#include <memory>

#include "io/calibration.hpp"
#include "io/source.hpp"

namespace hydrocast::io {

struct SerialLineOptions {
  QString port;  ///< device name or path (COM3, /dev/ttyUSB0, a pty symlink)
  qint32 baud = 921600;
  uint32_t rate_hz = 0;  ///< 0: keep the device's rate; else send RATE
  int tick_ms = 20;      ///< batch period towards the receiver
  int heartbeat_ms = 250;
  int reconnect_ms = 200;
  int identify_timeout_ms = 1500;  ///< no valid frame this long after the first opening: give up
  bool heartbeat = true;           ///< false: never send HB (tests of the device watchdog)
  Calibration calibration;
};

class SerialLineWorker;

class SerialLineSource : public ThreadedSource {
  Q_OBJECT
 public:
  explicit SerialLineSource(SerialLineOptions opt, QObject* parent = nullptr);
  ~SerialLineSource() override;
  /// stop() sends STOP, closes the port and ends the worker thread; batches
  /// still pending are delivered before stateChanged(closed).
  void start() override;

 private:
  SerialLineOptions opt_;
};

}  // namespace hydrocast::io
