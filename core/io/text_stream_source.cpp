// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/text_stream_source.hpp"

#include "daq/sequence.hpp"
#include "io/serial_port_worker.hpp"

namespace hydrocast::io {

namespace {
constexpr std::size_t kMaxLine = 512;  // a longer line is junk (a device that never sends a newline)
constexpr double kReasonEvery = 5.0;   // s between two events naming a malformed line's reason
}  // namespace

/// Lives in the source's thread: lines off the port, parsed by the profile.
class TextStreamWorker : public SerialPortWorker {
  Q_OBJECT
 public:
  explicit TextStreamWorker(TextStreamOptions o)
      : SerialPortWorker(
            {o.port, o.baud > 0 ? o.baud : o.profile.baud, o.tick_ms, o.reconnect_ms, o.identify_timeout_ms}),
        opt_(std::move(o)) {
    stats_.counts_losses = opt_.profile.has_seq();
  }

  void send_command(const daq::Frame&) override {
    if (!told_) emit errorOccurred(QString("%1 prints samples and takes no commands").arg(opt_.port));
    told_ = true;
  }

 private:
  void on_open() override {
    line_.clear();
    seq_.restart();
  }

  QString no_valid_data(uint64_t bytes) const override {
    if (bytes == 0)
      return QString("%1 does not answer: no bytes in %2 ms").arg(opt_.port).arg(opt_.identify_timeout_ms);
    QString m = QString("%1: %2 bytes in %3 ms, no line that fits the profile '%4'")
                    .arg(opt_.port)
                    .arg(bytes)
                    .arg(opt_.identify_timeout_ms)
                    .arg(QString::fromStdString(opt_.profile.name));
    if (!last_reason_.empty()) m += QString(" (last line: %1)").arg(QString::fromStdString(last_reason_));
    return m;
  }

  void on_data(const QByteArray& data, double host_t) override {
    for (const char c : data) {
      if (c == '\n') {
        if (overlong_)
          ++stats_.malformed;
        else
          on_line(host_t);
        line_.clear();
        overlong_ = false;
      } else if (!overlong_) {
        line_.push_back(c);
        if (line_.size() > kMaxLine) {
          overlong_ = true;
          line_.clear();
        }
      }
    }
  }

  void on_line(double host_t) {
    const TextLine l = parse_text_line(opt_.profile, line_);
    if (l.kind == TextLine::Kind::ignored) return;
    if (l.kind == TextLine::Kind::malformed) {
      ++stats_.malformed;
      last_reason_ = l.reason;
      if (host_t - last_reason_t_ >= kReasonEvery) {
        last_reason_t_ = host_t;
        emit_event(last_t_, "link", QString("line not read: %1").arg(QString::fromStdString(l.reason)));
      }
      return;
    }
    got_valid();
    Sample s = l.sample;
    if (!std::isfinite(s.t)) s.t = host_t;  // no time column: the time of arrival
    if (std::isfinite(last_t_) && s.t < last_t_) {
      // the device's clock went back: it restarted
      ++epoch_;
      device_reset(QString("device time went back from %1 s to %2 s: a restart").arg(last_t_).arg(s.t));
    }
    s.epoch = epoch_;
    if (l.has_seq) {
      const daq::SeqObservation o = seq_.observe(epoch_, s.seq);
      if (o.status == daq::SeqStatus::duplicate || o.status == daq::SeqStatus::backwards) return;
    } else {
      s.seq = count_++;
    }
    opt_.calibration.apply(s);
    last_t_ = s.t;
    ++stats_.frames;
    if (opt_.profile.has_time()) latency_.add(host_t, s.t, epoch_);
    batch_.samples.push_back(s);
  }

  void fill_stats(LinkStats& st) override {
    if (opt_.profile.has_seq()) {
      st.gaps = seq_.stats().gaps;
      st.missing = seq_.stats().missing;
      st.duplicates = seq_.stats().duplicates;
    }
    st.latency_ms = latency_.take_mean_ms();
  }

  TextStreamOptions opt_;
  std::string line_, last_reason_;
  bool overlong_ = false, told_ = false;
  double last_reason_t_ = -1e9;
  uint32_t epoch_ = 0, count_ = 0;
  daq::SequenceTracker seq_;
  ArrivalLatency latency_;
};

TextStreamSource::TextStreamSource(TextStreamOptions opt, QObject* parent)
    : ThreadedSource(parent), opt_(std::move(opt)) {}

TextStreamSource::~TextStreamSource() { stop(); }

void TextStreamSource::start() {
  if (running()) return;
  start_worker(new TextStreamWorker(opt_), QStringLiteral("hc-text"), QThread::TimeCriticalPriority,
               LinkState::connecting);
}

}  // namespace hydrocast::io

#include "text_stream_source.moc"
