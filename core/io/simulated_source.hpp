// SPDX-License-Identifier: GPL-3.0-or-later
// The in-process simulated rig as a Source: the digital twin stepped on a
// worker thread at the protocol's sample rate, paced against the wall clock
// (optionally faster than real time), driven by the same operator commands
// as the serial rig (V7, V17, RV25, RV23, SV26, TH9, SC8, HEAT, HEATSP,
// START, STOP, RATE, ESTOP, CLEAR). A cable pull can be emulated: the rig
// runs on, but its frames are lost until the cable is plugged back.
#pragma once

#include <QThread>
#include <memory>

#include "io/source.hpp"
#include "rig/rig_config.hpp"
#include "rig/setpoints.hpp"

namespace hydrocast::io {

struct SimulatedOptions {
  rig::RigConfig rig = rig::default_rig();
  uint64_t seed = 1;
  double temp_c = 24.0;        ///< oil temperature at start, and the heater's set point [degC]
  double load_pa = 1.5e6;      ///< relief valve 25 at start [Pa]
  double sample_rate = 100.0;  ///< Hz (RATE changes it)
  double speed = 1.0;          ///< device seconds per wall second
  int tick_ms = 20;            ///< batch period (50 Hz)
  uint32_t epoch = 1;
};

struct SimulatedCore;

class SimulatedSource : public ThreadedSource {
  Q_OBJECT
 public:
  /// What the twin is doing now (read from any thread).
  struct Snapshot {
    rig::RigInputs inputs;
    rig::State state{};
    double time = 0.0;  ///< device time [s]
  };

  explicit SimulatedSource(SimulatedOptions opt, QObject* parent = nullptr);
  ~SimulatedSource() override;
  /// Streams at once (the twin needs no START); the twin keeps its state across stop() and start().
  void start() override;
  void stop() override;
  /// Applied to the twin at once, also before start() (no wire in between).
  void send(const daq::Frame& command) override;

  /// The operator's settings the twin runs with; at first relief valve 25 at load_pa and the heater on at
  /// temp_c, the rest as rig::Setpoints.
  rig::Setpoints setpoints() const;
  Snapshot snapshot() const;
  void set_speed(double device_seconds_per_wall_second);
  /// Emulates pulling (false) or plugging back (true) the DAQ cable: while pulled the state is lost with
  /// `reason` as its detail, the twin runs on and its frames (sequence numbers) are lost; plugged back,
  /// streaming again, one reconnect more, the lost frames counted as a gap.
  void set_cable_plugged(bool plugged, const QString& reason = QStringLiteral("cable pulled"));

 private:
  SimulatedOptions opt_;  ///< what each start() gives its worker (the speed lives in core_)
  std::shared_ptr<SimulatedCore> core_;
};

}  // namespace hydrocast::io
