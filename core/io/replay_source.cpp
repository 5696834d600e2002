// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/replay_source.hpp"

#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>
#include <vector>

#include "data/campaign_store.hpp"

namespace hydrocast::io {

class ReplayWorker : public SourceWorker {
  Q_OBJECT
 public:
  ReplayWorker(std::filesystem::path path, ReplayOptions o) : path_(std::move(path)), opt_(o) {}

 public slots:
  void begin() override {
    try {
      const CampaignStore store = CampaignStore::open(path_);
      samples_ = store.unassigned_samples();
      for (const Stroke& s : store.strokes(true))
        samples_.insert(samples_.end(), s.samples.begin(), s.samples.end());
    } catch (const std::exception& e) {
      fail(QStringLiteral("cannot replay %1: %2")
               .arg(QString::fromStdString(path_.string()), QString::fromUtf8(e.what())));
      return;
    }
    if (samples_.empty()) {
      fail(QStringLiteral("cannot replay %1: no samples").arg(QString::fromStdString(path_.string())));
      return;
    }
    std::stable_sort(samples_.begin(), samples_.end(), [](const Sample& a, const Sample& b) {
      return a.epoch != b.epoch ? a.epoch < b.epoch : a.t < b.t;
    });
    set_state(LinkState::streaming, QStringLiteral("replay"));
    clock_.start();
    timer_ = new QTimer(this);
    connect(timer_, &QTimer::timeout, this, &ReplayWorker::tick);
    timer_->start(opt_.speed > 0 ? opt_.tick_ms : 0);
  }
  void end() override {
    if (timer_) timer_->stop();
    flush_batch();
  }

 public:
  void send_command(const daq::Frame&) override {}  // a file takes no commands

 private:
  void fail(const QString& why) {
    set_state(LinkState::failed, why);
    emit errorOccurred(why);
  }

  /// The next sample as replayed: the file's, or on the continuous clock at its spacing from the one
  /// before; a gap (over 50 ms, a jump back, a new epoch, the wrap of a loop) takes the last spacing.
  Sample next() {
    const std::size_t n = samples_.size(), k = i_ % n;
    Sample s = samples_[k];
    if (opt_.continuous_clock) {
      const Sample& prev = samples_[(k + n - 1) % n];
      const double step = s.t - prev.t;
      if (k != 0 && prev.epoch == s.epoch && step > 0.0 && step <= 0.05) step_ = step;
      t_out_ += step_;
      s.t = t_out_;
      s.epoch = 1;
      s.seq = static_cast<uint32_t>(i_);
    }
    ++i_;
    return s;
  }

  void tick() {
    const std::size_t n = samples_.size();
    auto more = [&] { return opt_.loop || i_ < n; };
    if (opt_.speed > 0) {
      // device time due by now: on the continuous clock from 0, else from the file's first sample (a
      // sample before that, of a later epoch, is due at once)
      const double elapsed = static_cast<double>(clock_.nsecsElapsed()) * 1e-9 * opt_.speed;
      const double t0 = samples_.front().t;
      auto due = [&] {
        return opt_.continuous_clock ? t_out_ < elapsed
                                     : samples_[i_].t <= t0 + elapsed || samples_[i_].t < t0;
      };
      while (more() && due()) batch_.samples.push_back(next());
    } else {
      for (int j = 0; j < 10000 && more(); ++j) batch_.samples.push_back(next());
    }
    frames_ += batch_.samples.size();
    flush_batch();
    LinkStats st;
    st.frames = frames_;
    st.frames_per_s = static_cast<double>(frames_) / std::max(1e-3, clock_.nsecsElapsed() * 1e-9);
    emit statsUpdated(st);
    if (!opt_.loop && i_ >= n) {
      timer_->stop();
      set_state(LinkState::closed, QStringLiteral("end of the replay"));
    }
  }

  std::filesystem::path path_;
  ReplayOptions opt_;
  std::vector<Sample> samples_;
  std::size_t i_ = 0;
  double t_out_ = 0.0, step_ = 0.01;  // the continuous clock and its last spacing [s]
  uint64_t frames_ = 0;
  QElapsedTimer clock_;
  QTimer* timer_ = nullptr;
};

ReplaySource::ReplaySource(std::filesystem::path campaign, ReplayOptions o, QObject* parent)
    : ThreadedSource(parent), path_(std::move(campaign)), opt_(o) {}
ReplaySource::~ReplaySource() { stop(); }

void ReplaySource::start() {
  if (running()) return;
  start_worker(new ReplayWorker(path_, opt_), QStringLiteral("hc-replay"), QThread::InheritPriority,
               LinkState::connecting);
}

void ReplaySource::stop() {
  if (!running()) return;
  ThreadedSource::stop();
  emit stateChanged(LinkState::closed, {});
}

}  // namespace hydrocast::io

#include "replay_source.moc"
