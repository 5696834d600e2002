// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/simulated_source.hpp"

#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

#include "daq/sequence.hpp"
#include "io/setpoint_commands.hpp"
#include "rig/simulated_rig.hpp"

namespace hydrocast::io {

/// The twin and its operator settings, shared by the source (commands, snapshots) and its worker (the
/// stepping); everything under mu except the two controls.
struct SimulatedCore {
  explicit SimulatedCore(const SimulatedOptions& o)
      : rig(o.rig, o.seed, o.temp_c, o.load_pa), cfg(o.rig), rate_hz(o.sample_rate), speed(o.speed) {
    sp.relief25 = o.load_pa;
    sp.heater_set = o.temp_c;
    rig.command(rig::inputs_for(cfg, sp, rig.inputs()));
  }

  void apply(const daq::Frame& f) {
    using namespace daq;
    std::lock_guard lk(mu);
    if (std::holds_alternative<StartStreaming>(f)) streaming = true;
    if (std::holds_alternative<StopStreaming>(f)) streaming = false;
    if (const auto* r = std::get_if<SetRate>(&f); r && r->rate_hz > 0) rate_hz = r->rate_hz;
    if (std::holds_alternative<EmergencyStop>(f)) {
      safe = true;
      sp.valve7 = sp.valve17 = 0;
      sp.heater_on = false;
    }
    if (std::holds_alternative<ClearSafeState>(f)) safe = false;
    if (!safe) apply_command(f, sp);
    // the protocol's set points through the twin's one conversion (rig/setpoints.hpp); what the protocol
    // does not set (a disturbance's force, the pump's ripple) stays as it is
    rig.command(rig::inputs_for(cfg, sp, rig.inputs()));
  }

  SimulatedSource::Snapshot snapshot() const {
    std::lock_guard lk(mu);
    return {rig.inputs(), rig.state(), rig.time()};
  }

  mutable std::mutex mu;
  rig::SimulatedRig rig;
  rig::RigConfig cfg;
  rig::Setpoints sp;  ///< the operator's settings as the protocol carries them
  double rate_hz;
  bool streaming = true, safe = false;
  uint32_t seq = 0;
  std::atomic<double> speed;
  std::atomic<bool> plugged{true};
  QString unplug_reason;  ///< under mu
};

namespace {

class SimulatedWorker : public SourceWorker {
  Q_OBJECT
 public:
  SimulatedWorker(std::shared_ptr<SimulatedCore> core, const SimulatedOptions& o)
      : core_(std::move(core)), tick_ms_(o.tick_ms), epoch_(o.epoch) {}

 public slots:
  void begin() override {
    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    connect(timer_, &QTimer::timeout, this, &SimulatedWorker::tick);
    clock_.start();
    timer_->start(tick_ms_);
    set_state(LinkState::streaming, QStringLiteral("simulated rig"));
  }
  void end() override {
    if (timer_) timer_->stop();
    flush_batch();
    emit statsUpdated(stats_);
  }

 public:
  void send_command(const daq::Frame& f) override { core_->apply(f); }

 private:
  void tick() {
    const qint64 now = clock_.elapsed();
    const double wall = static_cast<double>(now - last_ms_) / 1000.0;
    last_ms_ = now;
    const double speed = std::max(core_->speed.load(), 0.01);
    const bool plugged = core_->plugged.load();
    if (plugged != plugged_) {
      plugged_ = plugged;
      if (plugged) ++stats_.reconnects;
      QString why;
      {
        std::lock_guard lk(core_->mu);
        why = core_->unplug_reason;
      }
      set_state(plugged ? LinkState::streaming : LinkState::lost, plugged ? QString() : why);
    }
    {
      std::lock_guard lk(core_->mu);
      const double dt = 1.0 / core_->rate_hz;
      budget_ += wall * speed;
      // never fall behind by more than a second of device time per tick
      budget_ = std::min(budget_, std::max(1.0, 2.0 * wall * speed));
      const int n = static_cast<int>(std::floor(budget_ / dt));
      for (int i = 0; i < n; ++i) {
        Sample s = core_->rig.next_sample(dt);
        s.epoch = epoch_;
        s.seq = core_->seq++;
        if (!plugged_ || !core_->streaming) continue;  // the rig runs on; its frames are lost on the wire
        seq_.observe(s.epoch, s.seq);
        batch_.samples.push_back(s);
      }
      budget_ -= n * dt;
    }
    stats_.frames += batch_.samples.size();
    stats_.gaps = seq_.stats().gaps;
    stats_.missing = seq_.stats().missing;
    window_frames_ += static_cast<qint64>(batch_.samples.size());
    if (now - window_ms_ >= 500) {
      stats_.frames_per_s =
          1000.0 * static_cast<double>(window_frames_) / static_cast<double>(now - window_ms_);
      window_frames_ = 0;
      window_ms_ = now;
    }
    flush_batch();
    emit statsUpdated(stats_);
  }

  std::shared_ptr<SimulatedCore> core_;
  int tick_ms_;
  uint32_t epoch_;
  QTimer* timer_ = nullptr;
  QElapsedTimer clock_;
  qint64 last_ms_ = 0, window_ms_ = 0, window_frames_ = 0;
  double budget_ = 0.0;
  daq::SequenceTracker seq_;  ///< the gaps in what reached the wire's far end
  bool plugged_ = true;
  LinkStats stats_;
};

}  // namespace

SimulatedSource::SimulatedSource(SimulatedOptions opt, QObject* parent)
    : ThreadedSource(parent), opt_(std::move(opt)), core_(std::make_shared<SimulatedCore>(opt_)) {}

SimulatedSource::~SimulatedSource() { SimulatedSource::stop(); }

void SimulatedSource::start() {
  if (running()) return;
  start_worker(new SimulatedWorker(core_, opt_), QStringLiteral("hc-simulated"), QThread::InheritPriority,
               LinkState::connecting);
}

void SimulatedSource::stop() {
  if (!running()) return;
  ThreadedSource::stop();
  emit stateChanged(LinkState::closed, {});
}

void SimulatedSource::send(const daq::Frame& command) {
  if (daq::is_command(command)) core_->apply(command);
}

rig::Setpoints SimulatedSource::setpoints() const {
  std::lock_guard lk(core_->mu);
  return core_->sp;
}

SimulatedSource::Snapshot SimulatedSource::snapshot() const { return core_->snapshot(); }

void SimulatedSource::set_speed(double s) { core_->speed = s; }

void SimulatedSource::set_cable_plugged(bool plugged, const QString& reason) {
  {
    std::lock_guard lk(core_->mu);
    core_->unplug_reason = reason;
  }
  core_->plugged = plugged;
}

}  // namespace hydrocast::io

#include "simulated_source.moc"
