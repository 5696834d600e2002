// SPDX-License-Identifier: GPL-3.0-or-later
#include "presenters/safety_monitor.hpp"

#include <cmath>

#include "io/source.hpp"

namespace hydrocast::ui {

SafetyMonitor::SafetyMonitor(const rig::RigConfig& rig, QObject* parent)
    : QObject(parent), max_p_(rig.max_pressure_alarm), max_t_(rig.max_temperature_alarm) {}

void SafetyMonitor::setSource(IoSource* source) {
  if (src_) disconnect(src_, nullptr, this, nullptr);
  src_ = source;
  if (src_) connect(src_, &IoSource::samplesReady, this, &SafetyMonitor::onSamples);
}

void SafetyMonitor::setLimits(double max_pressure_pa, double max_temperature_c) {
  max_p_ = max_pressure_pa;
  max_t_ = max_temperature_c;
}

void SafetyMonitor::log(const QString& kind, const QString& msg, double t) {
  emit eventLogged(io::make_event(t, kind, msg));
}

void SafetyMonitor::onSamples(const SampleBatch& batch) {
  Level worst = Level::normal;
  QString msg;
  for (const Sample& s : batch.samples) {
    t_ = s.t;
    const double p = std::max(std::isfinite(s.measured.pn) ? s.measured.pn : 0.0,
                              std::isfinite(s.measured.pr) ? s.measured.pr : 0.0);
    const double T = s.measured.temp;
    if (p > max_p_) {
      worst = Level::alarm;
      msg = tr("pressure %1 MPa above the limit of %2 MPa")
                .arg(p / 1e6, 0, 'f', 2)
                .arg(max_p_ / 1e6, 0, 'f', 1);
      break;
    }
    if (std::isfinite(T) && T > max_t_) {
      worst = Level::alarm;
      msg = tr("oil temperature %1 °C above the limit of %2 °C").arg(T, 0, 'f', 1).arg(max_t_, 0, 'f', 1);
      break;
    }
    if (worst == Level::normal && p > kWarnPressureFraction * max_p_) {
      worst = Level::warning;
      msg =
          tr("pressure %1 MPa near the limit of %2 MPa").arg(p / 1e6, 0, 'f', 2).arg(max_p_ / 1e6, 0, 'f', 1);
    } else if (worst == Level::normal && std::isfinite(T) && T > max_t_ - kWarnTemperatureMargin) {
      worst = Level::warning;
      msg = tr("oil temperature %1 °C near the limit of %2 °C").arg(T, 0, 'f', 1).arg(max_t_, 0, 'f', 1);
    }
  }
  if (worst == level_) return;
  level_ = worst;
  msg_ = msg;
  if (worst == Level::warning) log(QStringLiteral("alarm"), tr("warning: %1").arg(msg), t_);
  if (worst == Level::alarm) log(QStringLiteral("alarm"), tr("alarm: %1").arg(msg), t_);
  emit levelChanged(level_, msg_);
  if (worst == Level::alarm) emergencyStop(tr("alarm: %1").arg(msg));
}

void SafetyMonitor::emergencyStop(const QString& why) {
  stopped_ = true;
  if (src_ && src_->commandable()) {
    src_->emergencyStop();
    log(QStringLiteral("command"), tr("emergency stop: valves 7 and 17 centred, heater off (%1)").arg(why),
        t_);
  } else {
    log(QStringLiteral("alarm"),
        tr("emergency stop: centre valves 7 and 17 and switch the heater off now (%1)").arg(why), t_);
  }
  emit emergencyStopped(why);
}

void SafetyMonitor::reset() {
  if (!stopped_) return;
  stopped_ = false;
  if (src_ && src_->commandable()) src_->clearEmergency();
  log(QStringLiteral("confirm"), tr("emergency stop acknowledged"), t_);
}

}  // namespace hydrocast::ui
