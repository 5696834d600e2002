// SPDX-License-Identifier: GPL-3.0-or-later
// The part every serial-port source's worker shares (the line protocol, the
// text stream): the port's life on the worker's thread — open, identify
// (the first valid data within a time), lost and reconnected (one error per
// disconnect, an event each way), closed at the end after the bytes in flight
// are taken — the batch tick and the statistics period. A subclass decodes the
// bytes and says what a valid sample is.
#pragma once

#include <QElapsedTimer>
#include <QSerialPort>
#include <QTimer>

#include "io/source.hpp"

namespace hydrocast::io {

struct PortOptions {
  QString port;
  qint32 baud = 115200;
  int tick_ms = 20;  ///< batch period towards the receiver
  int reconnect_ms = 200;
  int identify_timeout_ms = 1500;  ///< no valid data this long after opening: give up
};

class SerialPortWorker : public SourceWorker {
  Q_OBJECT
 public:
  explicit SerialPortWorker(PortOptions o) : po_(std::move(o)) {}

 public slots:
  void begin() override;
  void end() override;

 protected:
  /// After the port opened (commands that start the device).
  virtual void on_open() {}
  /// Before end() takes the last bytes (a command that stops the device).
  virtual void on_end() {}
  /// Bytes arrived at host time host_t [s since begin()].
  virtual void on_data(const QByteArray& data, double host_t) = 0;
  /// The message when no valid data came within identify_timeout_ms (bytes: received since the open).
  virtual QString no_valid_data(uint64_t bytes) const = 0;
  /// The decoder's counters into the statistics (bytes and frames_per_s are set here).
  virtual void fill_stats(LinkStats& s) = 0;

  /// The first valid frame or line since the port opened: the link streams.
  void got_valid();
  void write_bytes(const char* data, qint64 n);
  /// Seconds since begin().
  double host_now() const { return clock_.nsecsElapsed() * 1e-9; }
  bool port_open() const { return port_ != nullptr; }
  bool streaming() const { return got_valid_; }

  PortOptions po_;
  LinkStats stats_;
  double last_t_ = kNaN;  ///< device time of the last sample (for events)

 private:
  void open_port();
  void close_port();
  void on_error(QSerialPort::SerialPortError e);
  void lose_link(const QString& why);
  void on_identify_timeout();
  void on_ready_read();
  void on_tick();
  void update_stats(double now);

  QSerialPort* port_ = nullptr;
  QTimer *reconnect_ = nullptr, *tick_ = nullptr, *identify_ = nullptr;
  QElapsedTimer clock_;
  bool got_valid_ = false, lost_ = false, ever_open_ = false;
  uint64_t bytes_ = 0, bytes_at_open_ = 0, frames_last_ = 0;
  double last_stats_t_ = 0.0;
};

}  // namespace hydrocast::io
