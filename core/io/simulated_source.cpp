// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/simulated_source.hpp"

#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>
#include <cmath>

#include "rig/campaign_runner.hpp"
#include "rig/setpoints.hpp"
#include "rig/simulated_rig.hpp"

namespace hydrocast::io {

class SimulatedWorker : public SourceWorker {
  Q_OBJECT
 public:
  explicit SimulatedWorker(SimulatedOptions opt)
      : opt_(std::move(opt)), rig_(opt_.rig, opt_.seed, 24.0, 1.5e6) {
    sp_.relief25 = rig_.inputs().relief25_set;
    sp_.heater_set = rig_.inputs().heater_set;
    sp_.heater_on = false;
    rig_.command(rig::inputs_for(opt_.rig, sp_, rig_.inputs()));
  }

 public slots:
  void begin() override {
    clock_.start();
    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    connect(timer_, &QTimer::timeout, this, &SimulatedWorker::tick);
    timer_->start(opt_.real_time ? opt_.tick_ms : 0);
  }
  void end() override {
    if (timer_) timer_->stop();
  }

 public:
  void send_command(const daq::Frame& f) override {
    using namespace daq;
    const auto sign = [](ValvePosition p) {
      return p == ValvePosition::extend ? 1 : p == ValvePosition::retract ? -1 : 0;
    };
    if (std::holds_alternative<StartStreaming>(f)) streaming_ = true;
    if (std::holds_alternative<StopStreaming>(f)) streaming_ = false;
    if (const auto* r = std::get_if<SetRate>(&f); r && r->rate_hz > 0) {
      opt_.rate_hz = r->rate_hz;
      anchor_k_ = k_;
      anchor_ns_ = clock_.nsecsElapsed();
    }
    if (std::holds_alternative<EmergencyStop>(f)) {
      safe_ = true;
      sp_.valve7 = sp_.valve17 = 0;
      sp_.heater_on = false;
      sp_.relief23 = 0.0;
      sp_.line_a_shut = false;
    }
    if (std::holds_alternative<ClearSafeState>(f)) safe_ = false;
    if (!safe_) {
      if (const auto* v = std::get_if<SetDirectionalValve>(&f))
        (v->valve == 7 ? sp_.valve7 : sp_.valve17) = sign(v->position);
      if (const auto* v = std::get_if<SetRelief25>(&f)) sp_.relief25 = v->kpa * 1000.0;
      if (const auto* v = std::get_if<SetRelief23>(&f)) sp_.relief23 = v->kpa * 1000.0;
      if (const auto* v = std::get_if<SetShutoff26>(&f)) sp_.line_a_shut = v->shut;
      if (const auto* v = std::get_if<SetThrottle9>(&f)) sp_.throttle9 = v->ml_min * 1e-3 / 60000.0;
      if (const auto* v = std::get_if<SetValve8>(&f)) sp_.valve8 = v->ml_min * 1e-3 / 60000.0;
      if (const auto* v = std::get_if<SetHeater>(&f)) sp_.heater_on = v->on;
      if (const auto* v = std::get_if<SetHeaterSetpoint>(&f)) sp_.heater_set = v->cdeg / 100.0;
    }
    // the protocol's set points through the twin's one conversion (rig/setpoints.hpp)
    rig_.command(rig::inputs_for(opt_.rig, sp_, rig_.inputs()));
  }

 private:
  void tick() {
    const double dt = 1.0 / opt_.rate_hz;
    uint64_t due = k_ + static_cast<uint64_t>(opt_.rate_hz) * static_cast<uint64_t>(opt_.tick_ms) / 1000;
    if (opt_.real_time)
      due = anchor_k_ + static_cast<uint64_t>(static_cast<double>(clock_.nsecsElapsed() - anchor_ns_) * 1e-9 *
                                              opt_.rate_hz);
    SampleBatch b;
    while (k_ < due) {
      Sample s = rig_.next_sample(dt);
      ++k_;
      if (!streaming_) continue;
      s.epoch = opt_.epoch;
      s.seq = seq_++;
      b.samples.push_back(s);
    }
    if (!b.samples.empty()) emit samplesReady(b);
  }

  SimulatedOptions opt_;
  rig::SimulatedRig rig_;
  rig::Setpoints sp_;  ///< the operator's settings as the protocol carries them
  QTimer* timer_ = nullptr;
  QElapsedTimer clock_;
  uint64_t k_ = 0, anchor_k_ = 0;
  qint64 anchor_ns_ = 0;
  uint32_t seq_ = 0;
  bool streaming_ = false, safe_ = false;
};

SimulatedSource::SimulatedSource(SimulatedOptions opt, QObject* parent)
    : ThreadedSource(parent), opt_(std::move(opt)) {}
SimulatedSource::~SimulatedSource() { stop(); }

void SimulatedSource::start() {
  if (running()) return;
  start_worker(new SimulatedWorker(opt_), QStringLiteral("hc-simulated"), QThread::InheritPriority,
               LinkState::streaming);
  emit stateChanged(LinkState::streaming, "simulated rig");
}

void SimulatedSource::stop() {
  if (!running()) return;
  ThreadedSource::stop();
  emit stateChanged(LinkState::closed, {});
}

}  // namespace hydrocast::io

#include "simulated_source.moc"
