// SPDX-License-Identifier: GPL-3.0-or-later
// The rig's safety limits on pressure and temperature (from the rig file):
// a warning near a limit, an alarm beyond it. An alarm, the emergency-stop
// button and its key all put the rig into its safe state: directional valves
// 7 and 17 centred, heater off, sent through the source's commands where the
// rig can be commanded.
#pragma once

#include <QObject>
#include <QString>

#include "data/sample.hpp"
#include "rig/rig_config.hpp"
#include "sources/io_source.hpp"

namespace hydrocast::ui {

class SafetyMonitor : public QObject {
  Q_OBJECT
 public:
  enum class Level { normal, warning, alarm };
  Q_ENUM(Level)

  SafetyMonitor(const rig::RigConfig& rig, QObject* parent = nullptr);
  void setSource(IoSource* source);
  void setLimits(double max_pressure_pa, double max_temperature_c);
  double maxPressure() const { return max_p_; }
  double maxTemperature() const { return max_t_; }
  /// Warnings start at this fraction of the pressure limit and this many degC below the temperature limit.
  static constexpr double kWarnPressureFraction = 0.9;
  static constexpr double kWarnTemperatureMargin = 3.0;

  Level level() const { return level_; }
  QString message() const { return msg_; }
  bool stopped() const { return stopped_; }

 public slots:
  void onSamples(const hydrocast::io::SampleBatch& batch);
  /// Puts the rig into its safe state and latches the stop until reset.
  void emergencyStop(const QString& why);
  /// The operator acknowledges the stop (the rig stays as it is).
  void reset();

 signals:
  void levelChanged(hydrocast::ui::SafetyMonitor::Level level, const QString& message);
  void emergencyStopped(const QString& why);
  void eventLogged(const hydrocast::Event& event);

 private:
  void log(const QString& kind, const QString& msg, double t);
  IoSource* src_ = nullptr;
  double max_p_, max_t_;
  Level level_ = Level::normal;
  QString msg_;
  bool stopped_ = false;
  double t_ = kNaN;
};

}  // namespace hydrocast::ui
