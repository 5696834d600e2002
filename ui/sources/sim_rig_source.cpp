// SPDX-License-Identifier: GPL-3.0-or-later
#include "sources/sim_rig_source.hpp"

#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>
#include <atomic>
#include <cmath>

#include "rig/simulated_rig.hpp"

namespace hydrocast::ui {

/// Lives in the source's thread: owns the rig, steps it on a timer.
class SimRigWorker : public QObject {
 public:
  SimRigWorker(SimRigSource* owner, const SimRigSource::Options& o)
      : owner_(owner), opt_(o), rig_(o.rig, o.seed, o.temp_c, o.load_pa), speed_(o.speed) {}

  void begin() {
    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    QObject::connect(timer_, &QTimer::timeout, this, [this] { tick(); });
    clock_.start();
    last_ms_ = 0;
    window_ms_ = 0;
    timer_->start(opt_.tick_ms);
    owner_->publishLink(true, {});
  }
  void end() {
    if (timer_) timer_->stop();
  }
  /// The set points in the twin's inputs; what the protocol does not set (a disturbance's force, the
  /// pump's ripple) stays as it is.
  void apply(const rig::Setpoints& s) { rig_.command(rig::inputs_for(opt_.rig, s, rig_.inputs())); }
  void setSpeed(double s) { speed_ = std::max(s, 0.01); }
  void setPlugged(bool p) {
    if (p == plugged_) return;
    plugged_ = p;
    if (!p) {
      health_.up = false;
      health_.reason = QObject::tr("No frames from the DAQ: the link is down (cable pulled?)");
      owner_->publishLink(false, health_.reason);
    } else {
      health_.up = true;
      health_.reason.clear();
      ++health_.stats.reconnects;
      owner_->publishLink(true, {});
    }
  }

 private:
  void tick() {
    const qint64 now = clock_.elapsed();
    const double wall = static_cast<double>(now - last_ms_) / 1000.0;
    last_ms_ = now;
    const double dt = 1.0 / opt_.sample_rate;
    budget_ += wall * speed_;
    // never fall behind by more than a second of device time per tick
    budget_ = std::min(budget_, std::max(1.0, 2.0 * wall * speed_));
    SampleBatch batch;
    const int n = static_cast<int>(std::floor(budget_ / dt));
    if (plugged_) batch.samples.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      Sample s = rig_.next_sample(dt);
      s.seq = seq_++;
      if (!plugged_) continue;  // the rig runs on; its frames are lost on the wire
      if (have_seq_ && s.seq != expected_) {
        ++health_.stats.gaps;
        health_.stats.missing += s.seq - expected_;
      }
      have_seq_ = true;
      expected_ = s.seq + 1;
      batch.samples.push_back(s);
    }
    budget_ -= n * dt;
    health_.stats.frames += batch.samples.size();
    window_frames_ += static_cast<qint64>(batch.samples.size());
    if (now - window_ms_ >= 500) {
      health_.stats.frames_per_s =
          1000.0 * static_cast<double>(window_frames_) / static_cast<double>(now - window_ms_);
      window_frames_ = 0;
      window_ms_ = now;
    }
    health_.up = plugged_;
    SimRigSource::Snapshot snap;
    snap.inputs = rig_.inputs();
    snap.state = rig_.state();
    snap.time = rig_.time();
    owner_->publish(std::move(batch), health_, snap);
  }

  SimRigSource* owner_;
  SimRigSource::Options opt_;
  rig::SimulatedRig rig_;
  double speed_;
  QTimer* timer_ = nullptr;
  QElapsedTimer clock_;
  qint64 last_ms_ = 0, window_ms_ = 0;
  qint64 window_frames_ = 0;
  double budget_ = 0.0;
  uint32_t seq_ = 0, expected_ = 0;
  bool have_seq_ = false;
  bool plugged_ = true;
  LinkHealth health_;
};

SimRigSource::SimRigSource(Options options, QObject* parent)
    : SampleSource(parent), opt_(std::move(options)) {
  qRegisterMetaType<hydrocast::io::SampleBatch>();
  qRegisterMetaType<hydrocast::io::LinkHealth>();
  thread_.setObjectName(QStringLiteral("sim-rig"));
  worker_ = new SimRigWorker(this, opt_);
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  last_ = rig::Setpoints{};
  last_.relief25 = opt_.load_pa;
  last_.heater_set = opt_.temp_c;
  // the rig starts with these settings
  QMetaObject::invokeMethod(worker_, [w = worker_, s = last_] { w->apply(s); });
  snap_.inputs = rig::inputs_for(opt_.rig, last_);
  thread_.start();
}

SimRigSource::~SimRigSource() {
  stop();
  thread_.quit();
  thread_.wait();
}

QString SimRigSource::name() const {
  return tr("Simulated rig (%1, %2 Hz, %3x)")
      .arg(QString::fromStdString(opt_.rig.id))
      .arg(opt_.sample_rate)
      .arg(opt_.speed);
}

void SimRigSource::start() {
  if (running_) return;
  running_ = true;
  QMetaObject::invokeMethod(worker_, [w = worker_] { w->begin(); });
}

void SimRigSource::stop() {
  if (!running_) return;
  running_ = false;
  QMetaObject::invokeMethod(
      worker_, [w = worker_] { w->end(); }, Qt::BlockingQueuedConnection);
}

void SimRigSource::command(const rig::Setpoints& s) {
  {
    std::lock_guard lk(mu_);
    last_ = s;
  }
  QMetaObject::invokeMethod(worker_, [w = worker_, s] { w->apply(s); });
}

rig::Setpoints SimRigSource::lastCommand() const {
  std::lock_guard lk(mu_);
  return last_;
}

LinkHealth SimRigSource::health() const {
  std::lock_guard lk(mu_);
  return health_;
}

void SimRigSource::setSpeed(double speed) {
  opt_.speed = speed;
  QMetaObject::invokeMethod(worker_, [w = worker_, speed] { w->setSpeed(speed); });
}

void SimRigSource::setCablePlugged(bool plugged) {
  QMetaObject::invokeMethod(worker_, [w = worker_, plugged] { w->setPlugged(plugged); });
}

SimRigSource::Snapshot SimRigSource::snapshot() const {
  std::lock_guard lk(mu_);
  return snap_;
}

void SimRigSource::publish(SampleBatch batch, const LinkHealth& h, const Snapshot& s) {
  {
    std::lock_guard lk(mu_);
    health_ = h;
    snap_ = s;
  }
  QMetaObject::invokeMethod(
      this,
      [this, b = std::move(batch), h] {
        if (!b.samples.empty()) emit samplesReady(b);
        emit healthChanged(h);
      },
      Qt::QueuedConnection);
}

void SimRigSource::publishLink(bool up, const QString& reason) {
  QMetaObject::invokeMethod(
      this, [this, up, reason] { emit linkChanged(up, reason); }, Qt::QueuedConnection);
}

}  // namespace hydrocast::ui
