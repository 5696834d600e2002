// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/rig_link_port.hpp"

#include <QCoreApplication>
#include <QEventLoop>
#include <QTimer>
#include <stdexcept>

namespace hydrocast::io {

namespace {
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
  for (const daq::Frame& f : commands_for_.frames(s)) send(f);
}

Sample RigLinkPort::next() {
  QElapsedTimer waited;
  waited.start();
  while (queue_.empty()) {
    if (src_.state() == LinkState::failed) throw std::runtime_error("the DAQ link failed");
    if (waited.elapsed() > static_cast<qint64>(timeout_s_ * 1000.0))
      throw std::runtime_error("no samples from the DAQ for " + std::to_string(static_cast<int>(timeout_s_)) +
                               " s");
    if (commands_for_.sent_any() && since_command_.elapsed() >= kHeartbeatMs) send(daq::Heartbeat{});
    // wait for the next batch (or 20 ms) in an event loop of our own: the batches are queued to this thread
    QEventLoop loop;
    QTimer::singleShot(20, &loop, &QEventLoop::quit);
    const auto c =
        QObject::connect(&src_, &Source::samplesReady, &loop, &QEventLoop::quit, Qt::QueuedConnection);
    loop.exec();
    QObject::disconnect(c);
  }
  if (commands_for_.sent_any() && since_command_.elapsed() >= kHeartbeatMs) send(daq::Heartbeat{});
  Sample s = queue_.front();
  queue_.pop_front();
  if (last_t_ >= 0.0 && s.t > last_t_) period_ = 0.9 * period_ + 0.1 * (s.t - last_t_);
  last_t_ = s.t;
  return s;
}

}  // namespace hydrocast::io
