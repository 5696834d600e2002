// SPDX-License-Identifier: GPL-3.0-or-later
// A device over its link as the rig an acceptance plan drives (accept::RigPort,
// docs/acceptance.md): the procedures' set points become the protocol's
// commands (only those that changed), a heartbeat keeps the device's watchdog
// fed through long holds, and next() hands out the samples as they arrive,
// running the Qt event loop of the calling thread while it waits.
#pragma once

#include <QElapsedTimer>
#include <deque>

#include "accept/twin_runner.hpp"
#include "io/setpoint_commands.hpp"
#include "io/source.hpp"

namespace hydrocast::io {

class RigLinkPort : public accept::RigPort {
 public:
  /// `src` must be started (or start before the first next()); `rig` describes the rig behind it.
  RigLinkPort(Source& src, rig::RigConfig rig, double timeout_s = 5.0);
  ~RigLinkPort() override;
  const rig::RigConfig& config() const override { return cfg_; }
  void apply(const rig::Setpoints& s) override;
  /// Throws std::runtime_error when no sample arrives for timeout_s, or the link failed.
  Sample next() override;
  double period() const override { return period_; }
  /// Commands sent so far (a cost figure for the link).
  std::size_t commands_sent() const { return commands_; }

 private:
  void send(const daq::Frame& f);
  Source& src_;
  rig::RigConfig cfg_;
  double timeout_s_;
  std::deque<Sample> queue_;
  SetpointCommands commands_for_;  // every set point the first time, then the changed ones
  QElapsedTimer since_command_;
  double period_ = 0.01, last_t_ = -1.0;
  std::size_t commands_ = 0;
  QMetaObject::Connection conn_;
};

}  // namespace hydrocast::io
