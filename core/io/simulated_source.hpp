// SPDX-License-Identifier: GPL-3.0-or-later
// The in-process simulated rig as a Source: the digital twin stepped on a
// worker thread, in real time or as fast as possible, driven by the same
// operator commands as the serial rig (V7, V17, RV25, TH9, SC8, HEAT,
// HEATSP, START, STOP, RATE, ESTOP, CLEAR).
#pragma once

#include <QThread>
#include <atomic>

#include "io/source.hpp"
#include "rig/rig_config.hpp"

namespace hydrocast::io {

struct SimulatedOptions {
  rig::RigConfig rig = rig::default_rig();
  uint64_t seed = 1;
  uint32_t rate_hz = 1000;
  bool real_time = true;  ///< false: as fast as possible
  int tick_ms = 20;
  uint32_t epoch = 1;
};

class SimulatedWorker;

class SimulatedSource : public ThreadedSource {
  Q_OBJECT
 public:
  explicit SimulatedSource(SimulatedOptions opt, QObject* parent = nullptr);
  ~SimulatedSource() override;
  void start() override;
  void stop() override;

 private:
  SimulatedOptions opt_;
};

}  // namespace hydrocast::io
