// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop app's view of a core/io source (io::Source): the DAQ line
// protocol over a serial port, Modbus RTU, or any other transport of
// core/io. Converts its batches, statistics and link states to the app's
// SampleSource, and the operator's settings (rig::RigInputs) to the
// protocol's command frames, sending only what changed.
#pragma once

#include <memory>

#include "io/source.hpp"
#include "rig/rig_config.hpp"
#include "sources/sample_source.hpp"

namespace hydrocast::ui {

/// A DAQ on a serial port speaking the line protocol (docs/daq-protocol.md); baud 0: 921600. The source
/// belongs to the calling thread.
std::unique_ptr<io::Source> open_serial_line(const QString& port, int baud);
/// A Modbus RTU device with the simulated rig's register map, whose holding registers take the operator's
/// set points (docs/modbus.md); baud and unit 0: the map's. Throws if the map does not load.
std::unique_ptr<io::Source> open_modbus_rtu(const QString& port, int baud, int unit);
/// Modbus TCP to host:port with a register map (a shipped name such as ethernet-io, or a file); unit 0:
/// the map's. Throws if the map does not load.
std::unique_ptr<io::Source> open_modbus_tcp(const QString& host, int port, int unit, const QString& map);

class IoSource : public SampleSource {
  Q_OBJECT
 public:
  /// `commandable`: the device obeys the operator's commands (valves,
  /// relief valve, flows, heater), as HydroCast's simulated rig and a DAQ
  /// with actuator outputs do; `rig` converts throttle areas to flows.
  IoSource(std::unique_ptr<io::Source> source, QString name, rig::RigConfig rig, bool commandable,
           QObject* parent = nullptr);
  ~IoSource() override;

  QString name() const override { return name_; }
  void start() override;
  void stop() override;
  bool commandable() const override { return commandable_; }
  void command(const rig::RigInputs& u) override;
  rig::RigInputs lastCommand() const override { return last_; }
  LinkHealth health() const override { return health_; }
  /// Sends the protocol's ESTOP (the device centres valves 7 and 17 and
  /// switches the heater off by itself) and records that state.
  void emergencyStop() override;
  void clearEmergency() override;

  io::Source& source() { return *src_; }
  /// Flow of throttle 9 [m^3/s] that gives `area` at `load_pa` on this rig
  /// (the inverse of rig::throttle_area_for, by bisection).
  static double throttle_flow_for(const rig::RigConfig& rig, double load_pa, double area);

 private:
  void onBatch(const io::SampleBatch& b);
  void onStats(const io::LinkStats& s);
  void onState(io::LinkState s, const QString& detail);

  std::unique_ptr<io::Source> src_;
  QString name_;
  rig::RigConfig rig_;
  bool commandable_ = false;
  bool sent_any_ = false;
  rig::RigInputs last_;
  LinkHealth health_;
};

}  // namespace hydrocast::ui
