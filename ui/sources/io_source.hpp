// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop app's one kind of source: a core/io source (io::Source) seen
// from the GUI thread. Every kind goes through it: the built-in simulated rig
// (io::SimulatedSource), the DAQ line protocol over a serial port, Modbus RTU
// or TCP, a text stream, the replay of a campaign file. It passes on the
// source's batches (at tick rate; per-frame work stays on the source's own
// thread), turns its statistics and link states into the status bar's link
// health, and the operator's set points (rig::Setpoints, the protocol's own
// vocabulary) into its command frames, sending only what changed.
#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <optional>

#include "io/link.hpp"
#include "io/setpoint_commands.hpp"
#include "io/simulated_source.hpp"
#include "io/source.hpp"
#include "rig/setpoints.hpp"
#include "settings/app_settings.hpp"

namespace hydrocast::ui {

/// A batch of samples is io::SampleBatch, the one batch type of every source (core/io/source.hpp).
using io::SampleBatch;
/// The link's health is io::LinkHealth: up or down with the reason, and io::LinkStats.
using io::LinkHealth;

/// The link record (io::open_link) of the app's data-source settings: the line protocol, Modbus RTU or TCP
/// with the chosen register map, a text stream; nullopt for the simulated rig, a replay, or no port chosen.
std::optional<io::LinkSettings> link_of(const SourceSettings& s);
/// The app's data-source settings for a link record, the inverse of link_of: `base` with the kind and the
/// fields of that kind set from `l` (the calibration and rates are not the data source's settings).
SourceSettings source_of(const io::LinkSettings& l, SourceSettings base = {});
/// What the source dialog offers first: the source chosen; without one, the last working link (in the
/// app or `hydrocast-cli acquire`); without that, the defaults (the simulated rig).
SourceSettings initial_source(const AppSettings& a);
/// The source's name for the link line ("Modbus RTU /dev/ttyUSB0, 19200 Bd, unit 1").
QString source_name(const SourceSettings& s);

class IoSource;
/// The built-in simulated rig (io::SimulatedSource) as the app's source: commandable, named with its rig,
/// rate and speed, its initial settings as lastCommand(). simulated(source) gives the twin behind it.
std::unique_ptr<IoSource> simulated_rig(const io::SimulatedOptions& o);
/// The simulated rig behind `s`, or nullptr when s is another kind of source.
io::SimulatedSource* simulated(IoSource* s);

/// The app's one source: a core/io source (every kind: the simulated rig, the line protocol, Modbus,
/// a text stream, a replay) seen from the GUI thread. It delivers the source's batches at tick rate,
/// its link health, and takes the operator's commands where the rig can be commanded.
class IoSource : public QObject {
  Q_OBJECT
 public:
  /// `commandable`: the device obeys the operator's commands (valves,
  /// relief valve, flows, heater), as HydroCast's simulated rig and a DAQ
  /// with actuator outputs do; `rig` converts throttle areas to flows.
  /// `initial`: the settings the device runs with before the first command (lastCommand() until then).
  IoSource(std::unique_ptr<io::Source> source, QString name, bool commandable, QObject* parent = nullptr,
           const rig::Setpoints& initial = {});
  ~IoSource() override;

  /// Human-readable name ("Simulated rig (...)", "Serial /dev/ttyUSB0, 115200 Bd").
  QString name() const { return name_; }
  void start();
  void stop();
  /// True when the rig takes the operator's settings through the source (the simulated rig, the line
  /// protocol, the simulated rig's Modbus map); otherwise the operator acts and confirms.
  bool commandable() const { return commandable_; }
  /// Sends the operator's settings to the rig as the DAQ protocol's set points (valve positions, load
  /// and system pressure, flow set points, shut-off valve, heater), only what changed; ignored when not
  /// commandable. The twin turns them into its own inputs in one place (rig::inputs_for).
  void command(const rig::Setpoints& s);
  /// The settings last sent (or the device's initial settings).
  rig::Setpoints lastCommand() const { return commands_.last(); }
  LinkHealth health() const { return health_; }
  /// Sends the protocol's ESTOP (the device centres valves 7 and 17 and
  /// switches the heater off by itself, and holds that until CLEAR) and records that state.
  void emergencyStop();
  /// The operator acknowledged the emergency stop (CLEAR: the device may leave its safe state).
  void clearEmergency();

  io::Source& source() { return *src_; }

 signals:
  void samplesReady(const hydrocast::io::SampleBatch& batch);
  /// The link went down (up == false, with a reason) or came back.
  void linkChanged(bool up, const QString& reason);
  void healthChanged(const hydrocast::io::LinkHealth& health);

 private:
  void onBatch(const io::SampleBatch& b);
  void onStats(const io::LinkStats& s);
  void onState(io::LinkState s, const QString& detail);

  std::unique_ptr<io::Source> src_;
  QString name_;
  bool commandable_ = false;
  // the system pressure and the shut-off valve only when the operator changes them: a device map
  // without those commands then never sees them
  io::SetpointCommands commands_{io::SetpointCommands::Optional::on_change};
  LinkHealth health_;
};

}  // namespace hydrocast::ui

Q_DECLARE_METATYPE(hydrocast::Sample)
