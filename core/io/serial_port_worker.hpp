// SPDX-License-Identifier: GPL-3.0-or-later
// The part every serial-port source's worker shares (the line protocol, the
// text stream): the port on the worker's thread, its life run by the one
// LinkLifecycle (open, identify within a time, lost and reopened with one
// error per disconnect, device resets counted), closed at the end after the
// bytes in flight are taken; the batch tick and the statistics period. A
// subclass decodes the bytes and says what a valid sample is.
#pragma once

#include <QElapsedTimer>
#include <QSerialPort>
#include <QTimer>

#include "io/link_lifecycle.hpp"
#include "io/source.hpp"

namespace hydrocast::io {

struct PortOptions {
  QString port;
  qint32 baud = 115200;
  int tick_ms = 20;  ///< batch period towards the receiver
  int reconnect_ms = 200;
  int identify_timeout_ms = 1500;  ///< no valid data this long after the first opening: give up
};

class SerialPortWorker : public SourceWorker, private LinkActions {
  Q_OBJECT
 public:
  explicit SerialPortWorker(PortOptions o);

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
  /// The decoder's counters into the statistics (bytes, frames_per_s, reconnects and resets are set here).
  virtual void fill_stats(LinkStats& s) = 0;

  /// The first valid frame or line since the port opened: the link streams.
  void got_valid() { link_.identified(); }
  /// The device restarted (a new epoch, its clock went back): counted and logged with `message`.
  void device_reset(const QString& message) { link_.device_reset(message); }
  void write_bytes(const char* data, qint64 n);
  /// Seconds since begin().
  double host_now() const { return clock_.nsecsElapsed() * 1e-9; }
  bool port_open() const { return port_ != nullptr; }
  bool streaming() const { return link_.up(); }

  PortOptions po_;
  LinkStats stats_;
  double last_t_ = kNaN;  ///< device time of the last sample (for events)

 private:
  // LinkActions
  void open_link() override;
  void close_link() override;
  void identify_link() override { on_open(); }
  QString no_answer_text() const override { return no_valid_data(bytes_ - bytes_at_open_); }
  void report_state(LinkState s, const QString& detail) override { set_state(s, detail); }
  void report_error(const QString& message) override { emit errorOccurred(message); }
  void report_event(const QString& message) override;

  void on_error(QSerialPort::SerialPortError e);
  void on_ready_read();
  void on_tick();
  void update_stats(double now);

  LinkLifecycle link_;
  QSerialPort* port_ = nullptr;
  QTimer* tick_ = nullptr;
  QElapsedTimer clock_;
  uint64_t bytes_ = 0, bytes_at_open_ = 0, frames_last_ = 0;
  double last_stats_t_ = 0.0;
};

}  // namespace hydrocast::io
