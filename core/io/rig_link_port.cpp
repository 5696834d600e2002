// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/rig_link_port.hpp"

#include <QCoreApplication>
#include <QEventLoop>
#include <QTimer>
#include <cmath>
#include <stdexcept>

namespace hydrocast::io {

namespace {
daq::ValvePosition position(int sign) {
  return sign > 0   ? daq::ValvePosition::extend
         : sign < 0 ? daq::ValvePosition::retract
                    : daq::ValvePosition::centre;
}
int32_t kpa(double pa) { return static_cast<int32_t>(std::lround(pa / 1000.0)); }
int32_t ml_min(double m3s) { return static_cast<int32_t>(std::lround(m3s * 60e6)); }
int32_t cdeg(double c) { return static_cast<int32_t>(std::lround(c * 100.0)); }
constexpr qint64 kHeartbeatMs = 250;  // the device's watchdog trips after 1 s without a command
}  // namespace

RigLinkPort::RigLinkPort(Source& src, rig::RigConfig rig, double timeout_s)
    : src_(src), cfg_(std::move(rig)), timeout_s_(timeout_s) {
  conn_ = QObject::connect(&src_, &Source::samplesReady, [this](const SampleBatch& b) {
    for (const auto& s : b.samples) queue_.push_back(s);
  });
  since_command_.start();
}

RigLinkPort::~RigLinkPort() { QObject::disconnect(conn_); }

void RigLinkPort::send(const daq::Frame& f) {
  src_.send(f);
  ++commands_;
  since_command_.restart();
}

void RigLinkPort::apply(const rig::Setpoints& s) {
  const bool all = !sent_any_;
  const rig::Setpoints& o = last_;
  if (all || s.valve7 != o.valve7) send(daq::SetDirectionalValve{0, 7, position(s.valve7)});
  if (all || s.valve17 != o.valve17) send(daq::SetDirectionalValve{0, 17, position(s.valve17)});
  if (all || kpa(s.relief25) != kpa(o.relief25)) send(daq::SetRelief25{0, kpa(s.relief25)});
  if (all || kpa(s.relief23) != kpa(o.relief23)) send(daq::SetRelief23{0, kpa(s.relief23)});
  const double th9 = s.throttle9 >= rig::kThrottleOpen ? rig::kThrottleOpen : s.throttle9;
  const double th9_old = o.throttle9 >= rig::kThrottleOpen ? rig::kThrottleOpen : o.throttle9;
  if (all || ml_min(th9) != ml_min(th9_old)) send(daq::SetThrottle9{0, ml_min(th9)});
  if (all || ml_min(s.valve8) != ml_min(o.valve8)) send(daq::SetValve8{0, ml_min(s.valve8)});
  if (all || s.line_a_shut != o.line_a_shut) send(daq::SetShutoff26{0, s.line_a_shut});
  if (all || s.heater_on != o.heater_on) send(daq::SetHeater{0, s.heater_on});
  if (all || cdeg(s.heater_set) != cdeg(o.heater_set)) send(daq::SetHeaterSetpoint{0, cdeg(s.heater_set)});
  last_ = s;
  sent_any_ = true;
}

Sample RigLinkPort::next() {
  QElapsedTimer waited;
  waited.start();
  while (queue_.empty()) {
    if (src_.state() == LinkState::failed) throw std::runtime_error("the DAQ link failed");
    if (waited.elapsed() > static_cast<qint64>(timeout_s_ * 1000.0))
      throw std::runtime_error("no samples from the DAQ for " + std::to_string(static_cast<int>(timeout_s_)) +
                               " s");
    if (sent_any_ && since_command_.elapsed() >= kHeartbeatMs) send(daq::Heartbeat{});
    // wait for the next batch (or 20 ms) in an event loop of our own: the batches are queued to this thread
    QEventLoop loop;
    QTimer::singleShot(20, &loop, &QEventLoop::quit);
    const auto c =
        QObject::connect(&src_, &Source::samplesReady, &loop, &QEventLoop::quit, Qt::QueuedConnection);
    loop.exec();
    QObject::disconnect(c);
  }
  if (sent_any_ && since_command_.elapsed() >= kHeartbeatMs) send(daq::Heartbeat{});
  Sample s = queue_.front();
  queue_.pop_front();
  if (last_t_ >= 0.0 && s.t > last_t_) period_ = 0.9 * period_ + 0.1 * (s.t - last_t_);
  last_t_ = s.t;
  return s;
}

}  // namespace hydrocast::io
