// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop app's view of a core/io source (io::Source): the DAQ line
// protocol over a serial port, Modbus RTU, or any other transport of
// core/io. Converts its batches, statistics and link states to the app's
// SampleSource, and the operator's set points (rig::Setpoints, the
// protocol's own vocabulary) to its command frames, sending only what changed.
// The built-in simulated rig (io::SimulatedSource) is one of them.
#pragma once

#include <memory>
#include <optional>

#include "io/link.hpp"
#include "io/simulated_source.hpp"
#include "io/source.hpp"
#include "settings/app_settings.hpp"
#include "sources/sample_source.hpp"

namespace hydrocast::ui {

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
io::SimulatedSource* simulated(SampleSource* s);

class IoSource : public SampleSource {
  Q_OBJECT
 public:
  /// `commandable`: the device obeys the operator's commands (valves,
  /// relief valve, flows, heater), as HydroCast's simulated rig and a DAQ
  /// with actuator outputs do; `rig` converts throttle areas to flows.
  /// `initial`: the settings the device runs with before the first command (lastCommand() until then).
  IoSource(std::unique_ptr<io::Source> source, QString name, bool commandable, QObject* parent = nullptr,
           const rig::Setpoints& initial = {});
  ~IoSource() override;

  QString name() const override { return name_; }
  void start() override;
  void stop() override;
  bool commandable() const override { return commandable_; }
  void command(const rig::Setpoints& s) override;
  rig::Setpoints lastCommand() const override { return last_; }
  LinkHealth health() const override { return health_; }
  /// Sends the protocol's ESTOP (the device centres valves 7 and 17 and
  /// switches the heater off by itself) and records that state.
  void emergencyStop() override;
  void clearEmergency() override;

  io::Source& source() { return *src_; }

 private:
  void onBatch(const io::SampleBatch& b);
  void onStats(const io::LinkStats& s);
  void onState(io::LinkState s, const QString& detail);

  std::unique_ptr<io::Source> src_;
  QString name_;
  bool commandable_ = false;
  bool sent_any_ = false;
  rig::Setpoints last_;
  LinkHealth health_;
};

}  // namespace hydrocast::ui
