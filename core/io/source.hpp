// SPDX-License-Identifier: GPL-3.0-or-later
// The one interface every sample source of HydroCast implements: the serial
// line protocol, the in-process simulated rig, a campaign replay, and a mock
// for tests. A source delivers samples in batches at tick rate (never a
// signal per frame), its link state, link statistics and device events.
// Signals of one source arrive in the order they were emitted, so a
// receiver sees a link loss between the last samples before it and the
// first after it.
#pragma once

#include <QMetaType>
#include <QObject>
#include <QString>
#include <QThread>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "daq/frame.hpp"
#include "data/sample.hpp"

namespace hydrocast::io {

struct SampleBatch {
  std::vector<Sample> samples;
};

enum class LinkState {
  closed,       ///< not started, or stopped
  connecting,   ///< opening the port / waiting for the device to come back
  identifying,  ///< open, waiting for the device's first valid frame
  streaming,    ///< frames arrive
  lost,         ///< the link went away; reconnecting
  failed,       ///< gave up: not a HydroCast device, wrong baud rate, no such port
};
const char* to_string(LinkState s);

/// Counters of one link since start() (docs/acquisition.md, "Link statistics").
struct LinkStats {
  uint64_t bytes = 0;
  uint64_t frames = 0;        ///< valid data frames taken (duplicates and stale frames excluded)
  uint64_t bad_checksum = 0;  ///< lines with a CRC mismatch
  uint64_t malformed = 0;     ///< lines that did not parse, over-long lines, cut lines
  uint64_t gaps = 0;          ///< sequence gaps seen
  uint64_t missing = 0;       ///< frames known lost in those gaps
  uint64_t duplicates = 0;
  uint64_t resyncs = 0;
  uint64_t reconnects = 0;    ///< times the link came back after a loss
  uint64_t resets = 0;        ///< device resets (new epochs)
  double frames_per_s = 0.0;  ///< over the last statistics period
  double latency_ms = 0.0;    ///< mean arrival delay over the last period, relative to the smallest seen
  // polled links (Modbus): requests, and the ones that failed
  uint64_t polls = 0;        ///< polls answered completely
  uint64_t timeouts = 0;     ///< requests without an answer in time
  uint64_t exceptions = 0;   ///< exception responses
  double polls_per_s = 0.0;  ///< over the last statistics period
  /// false: the link has no sequence numbers (a text stream without a seq column), so samples lost on
  /// the way cannot be counted; gaps and missing stay 0 and say nothing.
  bool counts_losses = true;
};

/// A link at a glance, as the app's status bar shows it: up or down (with
/// the reason), and the link's counters.
struct LinkHealth {
  bool up = false;
  QString reason;  ///< why the link is down (empty when up)
  LinkStats stats;
};

/// An event for the campaign log stamped with the device time t [s] and the
/// wall time now (UTC, ISO 8601 with milliseconds).
Event make_event(double t, const std::string& kind, const std::string& message);
inline Event make_event(double t, const QString& kind, const QString& message) {
  return make_event(t, kind.toStdString(), message.toStdString());
}

/// Arrival latency of a link's samples (LinkStats::latency_ms): each
/// sample's host arrival time minus its device time, relative to the smallest
/// such offset seen in the device's epoch (the clocks are not synchronised,
/// so only the excess over the fastest arrival is meaningful).
class ArrivalLatency {
 public:
  void add(double host_t, double device_t, uint32_t epoch) {
    const double offset = host_t - device_t;
    if (n_total_ == 0 || offset < min_offset_ || epoch != epoch_) {
      min_offset_ = offset;
      epoch_ = epoch;
    }
    ++n_total_;
    sum_ += offset - min_offset_;
    ++n_;
  }
  /// Mean over the samples since the last call [ms]; 0 without samples.
  double take_mean_ms() {
    const double m = n_ > 0 ? sum_ / static_cast<double>(n_) * 1e3 : 0.0;
    sum_ = 0.0;
    n_ = 0;
    return m;
  }

 private:
  double min_offset_ = 0.0, sum_ = 0.0;
  uint32_t epoch_ = 0;
  uint64_t n_ = 0, n_total_ = 0;
};

/// The signals of a source, declared once for the sources and their
/// workers (a ThreadedSource forwards its worker's to its own).
class SourceSignals : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;

 signals:
  void samplesReady(const hydrocast::io::SampleBatch& batch);
  void stateChanged(hydrocast::io::LinkState state, const QString& detail);
  void statsUpdated(const hydrocast::io::LinkStats& stats);
  /// Device or link events for the campaign log (kind: link, alarm, info, ...).
  void eventOccurred(const hydrocast::Event& event);
  /// A user-facing error: one per disconnect, one when giving up.
  void errorOccurred(const QString& message);
};

/// A sample source. Commands use the protocol's command frames (their id is
/// assigned by the source), so an operator screen can drive any source alike.
class Source : public SourceSignals {
  Q_OBJECT
 public:
  using SourceSignals::SourceSignals;
  ~Source() override = default;
  virtual void start() = 0;
  virtual void stop() = 0;
  /// Sends an operator command (START, V7, RV25, ...); the id field is ignored.
  virtual void send(const daq::Frame& command) = 0;
  virtual LinkState state() const = 0;
};

/// The part of a ThreadedSource that runs on its thread: begin() and end()
/// are queued there by the source (end() blocking), commands likewise; its
/// signals are forwarded by the source.
class SourceWorker : public SourceSignals {
  Q_OBJECT
 public:
  using SourceSignals::SourceSignals;
  /// Runs on the worker's thread.
  virtual void send_command(const daq::Frame& f) = 0;

 public slots:
  virtual void begin() = 0;
  virtual void end() = 0;

 protected:
  /// Sets state_ and emits stateChanged when it changes.
  void set_state(LinkState s, const QString& detail);
  /// Emits the batch gathered in batch_ (nothing when it is empty).
  void flush_batch();
  /// Emits an event stamped with the device time t and the wall time now.
  void emit_event(double t, const QString& kind, const QString& message);

  LinkState state_ = LinkState::closed;
  SampleBatch batch_;
};

/// A source whose work runs on a thread of its own (serial line, Modbus RTU,
/// simulated rig): the thread, the worker's life and the forwarding of its
/// signals live here once.
class ThreadedSource : public Source {
  Q_OBJECT
 public:
  using Source::Source;
  ~ThreadedSource() override;
  /// Runs the worker's end() on its thread and waits for it (the worker
  /// emits its last batches and stats before this returns; they are queued to
  /// this object's thread and delivered by its event loop), then ends the
  /// thread. State closed.
  void stop() override;
  /// Queues a command frame (the protocol's commands only) to the worker.
  void send(const daq::Frame& command) override;
  LinkState state() const override { return state_.load(); }

 protected:
  /// Takes ownership of w: moves it to the thread, forwards its signals
  /// (stateChanged also sets state()), starts the thread at `priority`,
  /// queues w->begin() and sets state() to `initial`.
  void start_worker(SourceWorker* w, const QString& thread_name, QThread::Priority priority,
                    LinkState initial);
  bool running() const { return worker_ != nullptr; }

 private:
  QThread thread_;
  SourceWorker* worker_ = nullptr;
  std::atomic<LinkState> state_{LinkState::closed};
};

}  // namespace hydrocast::io

Q_DECLARE_METATYPE(hydrocast::io::SampleBatch)
Q_DECLARE_METATYPE(hydrocast::io::LinkState)
Q_DECLARE_METATYPE(hydrocast::io::LinkStats)
Q_DECLARE_METATYPE(hydrocast::io::LinkHealth)
Q_DECLARE_METATYPE(hydrocast::Event)
