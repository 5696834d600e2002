// SPDX-License-Identifier: GPL-3.0-or-later
// A source of samples for the desktop app: the built-in simulated rig, a
// serial or Modbus DAQ, a file replay. It delivers samples in batches at tick
// rate (20-50 Hz) on the GUI thread, reports link health, and accepts the
// operator's commands where the rig can be commanded. Per-frame work stays
// in the source's own thread.
#pragma once

#include <QList>
#include <QMetaType>
#include <QObject>
#include <QString>

#include "data/sample.hpp"
#include "io/source.hpp"  // declares the Event meta type for every signal that carries one
#include "rig/setpoints.hpp"

namespace hydrocast::ui {

/// A batch of samples is io::SampleBatch, the one batch type of every source (core/io/source.hpp).
using io::SampleBatch;

/// The link's health is io::LinkHealth: up or down with the reason, and io::LinkStats.
using io::LinkHealth;

class SampleSource : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;
  ~SampleSource() override = default;

  /// Human-readable name ("Simulated rig", "Serial /dev/ttyUSB0 115200 Bd").
  virtual QString name() const = 0;
  virtual void start() = 0;
  virtual void stop() = 0;
  /// True when the rig takes the operator's settings through the source
  /// (the simulated rig); otherwise the operator acts and confirms.
  virtual bool commandable() const = 0;
  /// Sends the operator's settings to the rig, as the DAQ protocol's set points (valve positions, load
  /// and system pressure, flow set points, shut-off valve, heater); ignored when not commandable. The twin
  /// turns them into its own inputs in one place (rig::inputs_for), a device takes them as commands.
  virtual void command(const rig::Setpoints& s) = 0;
  /// The settings last sent (or the rig's initial settings).
  virtual rig::Setpoints lastCommand() const = 0;
  virtual LinkHealth health() const = 0;
  /// Emergency stop: valves 7 and 17 centred, heater off. A device with its
  /// own emergency stop (the line protocol's ESTOP) is sent that instead.
  virtual void emergencyStop() {
    rig::Setpoints s = lastCommand();
    s.valve7 = s.valve17 = 0;
    s.heater_on = false;
    command(s);
  }
  /// The operator acknowledged the emergency stop (the device may leave its safe state).
  virtual void clearEmergency() {}

 signals:
  void samplesReady(const hydrocast::io::SampleBatch& batch);
  /// The link went down (up == false, with a reason) or came back.
  void linkChanged(bool up, const QString& reason);
  void healthChanged(const hydrocast::io::LinkHealth& health);
};

}  // namespace hydrocast::ui

Q_DECLARE_METATYPE(hydrocast::Sample)
