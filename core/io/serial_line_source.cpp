// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/serial_line_source.hpp"

#include <QTimer>
#include <cmath>

#include "daq/framer.hpp"
#include "daq/sequence.hpp"
#include "io/serial_port_worker.hpp"

namespace hydrocast::io {

namespace {
PortOptions port_options(const SerialLineOptions& o) {
  return {o.port, o.baud, o.tick_ms, o.reconnect_ms, o.identify_timeout_ms};
}
}  // namespace

/// Lives in the transport's thread: the line protocol over the port (serial_port_worker.hpp).
class SerialLineWorker : public SerialPortWorker {
  Q_OBJECT
 public:
  explicit SerialLineWorker(SerialLineOptions opt)
      : SerialPortWorker(port_options(opt)), opt_(std::move(opt)) {}

  void begin() override {
    hb_ = new QTimer(this);
    connect(hb_, &QTimer::timeout, this, [this] {
      if (port_open() && opt_.heartbeat && streaming()) write(daq::Heartbeat{});
    });
    hb_->start(opt_.heartbeat_ms);
    SerialPortWorker::begin();
  }

  void end() override {
    SerialPortWorker::end();
    if (hb_) hb_->stop();
  }

  void send_command(const daq::Frame& f) override {
    if (port_open()) write(f);
  }

 private:
  void on_open() override {
    framer_.clear();
    write(daq::Identify{});
    if (opt_.rate_hz > 0) write(daq::SetRate{0, opt_.rate_hz});
    write(daq::StartStreaming{});
  }

  void on_end() override { write(daq::StopStreaming{}); }

  QString no_valid_data(uint64_t bytes) const override {
    return bytes > 0
               ? QString(
                     "%1 is not a HydroCast DAQ device, or its baud rate is wrong: %2 bytes received in "
                     "%3 ms, none of them a protocol v1 frame")
                     .arg(opt_.port)
                     .arg(bytes)
                     .arg(opt_.identify_timeout_ms)
               : QString("%1 does not answer: no bytes in %2 ms (no device, or it is not a HydroCast DAQ)")
                     .arg(opt_.port)
                     .arg(opt_.identify_timeout_ms);
  }

  void write(daq::Frame f) {
    std::visit(
        [&](auto& c) {
          if constexpr (requires { c.id; }) c.id = ++cmd_id_;
        },
        f);
    out_.clear();
    daq::encode_to(f, out_);
    write_bytes(out_.data(), static_cast<qint64>(out_.size()));
  }

  void on_data(const QByteArray& data, double host_t) override {
    framer_.feed(data.constData(), static_cast<std::size_t>(data.size()));
    framer_.drain([&](const daq::Frame& f) { on_frame(f, host_t); });
  }

  void on_frame(const daq::Frame& f, double host_t) {
    got_valid();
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
    if (seq_.has_last()) device_reset(QString("device reset: epoch %1").arg(epoch));
  }

  void fill_stats(LinkStats& st) override {
    const auto& fs = framer_.stats();
    const auto& ss = seq_.stats();
    st.bad_checksum = fs.bad_checksum;
    st.malformed = fs.malformed + fs.overlong;
    st.resyncs = fs.resyncs;
    st.gaps = ss.gaps;
    st.missing = ss.missing;
    st.duplicates = ss.duplicates;
    st.latency_ms = latency_.take_mean_ms();
  }

  SerialLineOptions opt_;
  QTimer* hb_ = nullptr;
  daq::LineFramer framer_;
  daq::SequenceTracker seq_;
  std::string out_;
  uint32_t cmd_id_ = 0;
  uint32_t device_rate_ = 0;
  uint32_t reset_epoch_ = 0xFFFFFFFFu;
  ArrivalLatency latency_;
};

SerialLineSource::SerialLineSource(SerialLineOptions opt, QObject* parent)
    : ThreadedSource(parent), opt_(std::move(opt)) {}

SerialLineSource::~SerialLineSource() { stop(); }

void SerialLineSource::start() {
  if (running()) return;
  start_worker(new SerialLineWorker(opt_), QStringLiteral("hc-serial"), QThread::TimeCriticalPriority,
               LinkState::connecting);
}

}  // namespace hydrocast::io

#include "serial_line_source.moc"
