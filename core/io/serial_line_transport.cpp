// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/serial_line_transport.hpp"

#include <QDateTime>
#include <QElapsedTimer>
#include <QSerialPort>
#include <QTimer>
#include <cmath>

#include "daq/framer.hpp"
#include "daq/sequence.hpp"

namespace hydrocast::io {

/// Lives in the transport's thread; owns the port.
class SerialLineWorker : public SourceWorker {
  Q_OBJECT
 public:
  explicit SerialLineWorker(SerialLineOptions opt) : opt_(std::move(opt)) {}

 signals:
  void stopped();

 public slots:
  void begin() override {
    clock_.start();
    reconnect_ = new QTimer(this);
    reconnect_->setSingleShot(true);
    connect(reconnect_, &QTimer::timeout, this, &SerialLineWorker::open_port);
    tick_ = new QTimer(this);
    tick_->setTimerType(Qt::PreciseTimer);
    connect(tick_, &QTimer::timeout, this, &SerialLineWorker::on_tick);
    tick_->start(opt_.tick_ms);
    hb_ = new QTimer(this);
    connect(hb_, &QTimer::timeout, this, [this] {
      if (port_ && opt_.heartbeat && got_frame_) write(daq::Heartbeat{});
    });
    hb_->start(opt_.heartbeat_ms);
    identify_ = new QTimer(this);
    identify_->setSingleShot(true);
    connect(identify_, &QTimer::timeout, this, &SerialLineWorker::on_identify_timeout);
    open_port();
  }

  void end() override {
    if (port_) {
      write(daq::StopStreaming{});
      port_->flush();
      port_->waitForBytesWritten(100);
      // take what is still in flight
      while (port_->waitForReadyRead(50)) on_ready_read();
      on_ready_read();
    }
    flush_batch();
    close_port();
    if (tick_) tick_->stop();
    if (hb_) hb_->stop();
    if (reconnect_) reconnect_->stop();
    if (identify_) identify_->stop();
    set_state(LinkState::closed, {});
    update_stats(clock_.nsecsElapsed() * 1e-9);
    emit stopped();
  }

  void send_command(const daq::Frame& f) override {
    if (port_) write(f);
  }

 private:
  void open_port() {
    if (state_ == LinkState::failed) return;
    port_ = new QSerialPort(this);
    port_->setPortName(opt_.port);
    port_->setBaudRate(opt_.baud);
    port_->setReadBufferSize(0);
    if (!port_->open(QIODevice::ReadWrite)) {
      const QString err = port_->errorString();
      delete port_;
      port_ = nullptr;
      if (!ever_open_ && !lost_) {
        set_state(LinkState::failed, err);
        emit errorOccurred(QString("cannot open %1: %2").arg(opt_.port, err));
        return;
      }
      set_state(LinkState::lost, err);
      reconnect_->start(opt_.reconnect_ms);
      return;
    }
    connect(port_, &QSerialPort::readyRead, this, &SerialLineWorker::on_ready_read);
    connect(port_, &QSerialPort::errorOccurred, this, &SerialLineWorker::on_error);
    framer_.clear();
    bytes_at_open_ = framer_.stats().bytes;
    frames_at_open_ = frames_ok_;
    got_frame_ = false;
    if (lost_) {
      ++stats_.reconnects;
      emit_event(last_t_, "link", QString("link to %1 restored").arg(opt_.port));
      lost_ = false;
    }
    ever_open_ = true;
    set_state(LinkState::identifying, opt_.port);
    write(daq::Identify{});
    if (opt_.rate_hz > 0) write(daq::SetRate{0, opt_.rate_hz});
    write(daq::StartStreaming{});
    identify_->start(opt_.identify_timeout_ms);
  }

  void close_port() {
    if (!port_) return;
    port_->disconnect(this);
    port_->close();
    port_->deleteLater();
    port_ = nullptr;
  }

  void on_error(QSerialPort::SerialPortError e) {
    if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError) return;
    if (e != QSerialPort::ResourceError && e != QSerialPort::ReadError && e != QSerialPort::WriteError) {
      emit errorOccurred(QString("%1: %2").arg(opt_.port, port_ ? port_->errorString() : QString()));
      return;
    }
    lose_link(port_ ? port_->errorString() : QString("link lost"));
  }

  void lose_link(const QString& why) {
    on_ready_read();
    flush_batch();
    close_port();
    identify_->stop();
    if (!lost_) {  // one error per disconnect
      lost_ = true;
      emit errorOccurred(QString("link to %1 lost: %2").arg(opt_.port, why));
      emit_event(last_t_, "link", QString("link to %1 lost: %2").arg(opt_.port, why));
    }
    set_state(LinkState::lost, why);
    reconnect_->start(opt_.reconnect_ms);
  }

  void on_identify_timeout() {
    if (got_frame_ || !port_) return;
    const uint64_t bytes = framer_.stats().bytes - bytes_at_open_;
    const QString msg =
        bytes > 0 ? QString(
                        "%1 is not a HydroCast DAQ device, or its baud rate is wrong: %2 bytes received in "
                        "%3 ms, none of them a protocol v1 frame")
                        .arg(opt_.port)
                        .arg(bytes)
                        .arg(opt_.identify_timeout_ms)
                  : QString("%1 does not answer: no bytes in %2 ms (no device, or it is not a HydroCast DAQ)")
                        .arg(opt_.port)
                        .arg(opt_.identify_timeout_ms);
    close_port();
    set_state(LinkState::failed, msg);
    emit errorOccurred(msg);
  }

  void write(daq::Frame f) {
    std::visit(
        [&](auto& c) {
          if constexpr (requires { c.id; }) c.id = ++cmd_id_;
        },
        f);
    out_.clear();
    daq::encode_to(f, out_);
    port_->write(out_.data(), static_cast<qint64>(out_.size()));
  }

  void on_ready_read() {
    if (!port_) return;
    const QByteArray data = port_->readAll();
    if (data.isEmpty()) return;
    const double host_t = clock_.nsecsElapsed() * 1e-9;
    framer_.feed(data.constData(), static_cast<std::size_t>(data.size()));
    framer_.drain([&](const daq::Frame& f) { on_frame(f, host_t); });
  }

  void on_frame(const daq::Frame& f, double host_t) {
    ++frames_ok_;
    if (!got_frame_) {
      got_frame_ = true;
      identify_->stop();
      set_state(LinkState::streaming, opt_.port);
    }
    if (const auto* d = std::get_if<daq::DataFrame>(&f)) {
      const daq::SeqObservation o = seq_.observe(d->epoch, d->seq);
      if (o.status == daq::SeqStatus::duplicate || o.status == daq::SeqStatus::backwards) return;
      if (o.status == daq::SeqStatus::new_epoch) note_reset(d->epoch);
      Sample s = daq::to_sample(*d);
      opt_.calibration.apply(s);
      last_t_ = s.t;
      ++stats_.frames;
      batch_.samples.push_back(s);
      latency_.add(host_t, s.t, d->epoch);
      return;
    }
    if (const auto* e = std::get_if<daq::EventFrame>(&f)) {
      const double t = static_cast<double>(e->t_us) * 1e-6;
      static const char* names[] = {"RESET", "SAFE", "CLEARED", "OVERRUN", "LIMIT", "INFO"};
      const QString kind = e->kind == daq::EventKind::safe ? "alarm" : "info";
      QString msg = QString("device %1").arg(names[static_cast<int>(e->kind)]);
      if (!e->detail.empty()) msg += ": " + QString::fromStdString(e->detail);
      emit_event(t, kind, msg);
      if (e->kind == daq::EventKind::reset && seq_.has_last() && e->epoch != seq_.last_epoch()) {
        note_reset(e->epoch);
        write(daq::StartStreaming{});  // a reset device stops streaming
      }
      return;
    }
    if (const auto* h = std::get_if<daq::HelloFrame>(&f)) {
      if (h->rate_hz > 0) device_rate_ = h->rate_hz;
    }
  }

  void note_reset(uint32_t epoch) {
    if (epoch == reset_epoch_) return;
    reset_epoch_ = epoch;
    if (!seq_.has_last()) return;
    ++stats_.resets;
    flush_batch();
    emit_event(last_t_, "link", QString("device reset: epoch %1").arg(epoch));
  }

  void on_tick() {
    flush_batch();
    const double now = clock_.nsecsElapsed() * 1e-9;
    if (now - last_stats_t_ >= 0.5) update_stats(now);
  }

  void update_stats(double now) {
    {
      const auto& fs = framer_.stats();
      const auto& ss = seq_.stats();
      stats_.bytes = fs.bytes;
      stats_.bad_checksum = fs.bad_checksum;
      stats_.malformed = fs.malformed + fs.overlong;
      stats_.resyncs = fs.resyncs;
      stats_.gaps = ss.gaps;
      stats_.missing = ss.missing;
      stats_.duplicates = ss.duplicates;
      stats_.frames_per_s = static_cast<double>(stats_.frames - frames_last_) / (now - last_stats_t_);
      stats_.latency_ms = latency_.take_mean_ms();
      frames_last_ = stats_.frames;
      last_stats_t_ = now;
      emit statsUpdated(stats_);
    }
  }

  SerialLineOptions opt_;
  QSerialPort* port_ = nullptr;
  QTimer *reconnect_ = nullptr, *tick_ = nullptr, *hb_ = nullptr, *identify_ = nullptr;
  QElapsedTimer clock_;
  daq::LineFramer framer_;
  daq::SequenceTracker seq_;
  LinkStats stats_;
  std::string out_;
  uint32_t cmd_id_ = 0;
  uint32_t device_rate_ = 0;
  uint32_t reset_epoch_ = 0xFFFFFFFFu;
  bool got_frame_ = false, lost_ = false, ever_open_ = false;
  uint64_t bytes_at_open_ = 0, frames_ok_ = 0, frames_at_open_ = 0, frames_last_ = 0;
  double last_t_ = kNaN, last_stats_t_ = 0.0;
  ArrivalLatency latency_;
};

SerialLineTransport::SerialLineTransport(SerialLineOptions opt, QObject* parent)
    : ThreadedSource(parent), opt_(std::move(opt)) {}

SerialLineTransport::~SerialLineTransport() { stop(); }

void SerialLineTransport::start() {
  if (running()) return;
  start_worker(new SerialLineWorker(opt_), QStringLiteral("hc-serial"), QThread::TimeCriticalPriority,
               LinkState::connecting);
}

}  // namespace hydrocast::io

#include "serial_line_transport.moc"
