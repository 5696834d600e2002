// SPDX-License-Identifier: GPL-3.0-or-later
#include "settings/units.hpp"

#include <QCoreApplication>
#include <QLocale>
#include <cmath>

namespace hydrocast::ui {

QString unit_key(PressureUnit u) {
  return u == PressureUnit::bar ? QStringLiteral("bar") : QStringLiteral("MPa");
}
QString unit_key(FlowUnit) { return QStringLiteral("L/min"); }
QString unit_key(DisplacementUnit) { return QStringLiteral("mm"); }

std::optional<PressureUnit> pressure_unit_from_key(const QString& s) {
  if (s == QLatin1String("MPa")) return PressureUnit::mpa;
  if (s == QLatin1String("bar")) return PressureUnit::bar;
  return std::nullopt;
}
std::optional<FlowUnit> flow_unit_from_key(const QString& s) {
  if (s == QLatin1String("L/min")) return FlowUnit::l_per_min;
  return std::nullopt;
}
std::optional<DisplacementUnit> displacement_unit_from_key(const QString& s) {
  if (s == QLatin1String("mm")) return DisplacementUnit::mm;
  return std::nullopt;
}

Quantity Units::quantity(Channel c) {
  switch (c) {
    case Channel::pn:
    case Channel::pr:
      return Quantity::pressure;
    case Channel::qs:
      return Quantity::flow;
    case Channel::temp:
      return Quantity::temperature;
    case Channel::x:
      break;
  }
  return Quantity::displacement;
}

double Units::scale(Quantity q) const {
  switch (q) {
    case Quantity::pressure:
      return pressure_ == PressureUnit::bar ? 1e-5 : 1e-6;  // Pa -> bar, MPa
    case Quantity::flow:
      return 6e4;  // m^3/s -> L/min
    case Quantity::temperature:
      return 1.0;
    case Quantity::displacement:
      break;
  }
  return 1e3;  // m -> mm
}

QString Units::symbol(Quantity q) const {
  switch (q) {
    case Quantity::pressure:
      return unit_key(pressure_);
    case Quantity::flow:
      return unit_key(flow_);
    case Quantity::temperature:
      return QStringLiteral("\u00b0C");
    case Quantity::displacement:
      break;
  }
  return unit_key(displacement_);
}

int Units::decimals(Quantity q) const {
  switch (q) {
    case Quantity::pressure:
      return pressure_ == PressureUnit::bar ? 1 : 2;
    case Quantity::flow:
      return 2;
    case Quantity::temperature:
    case Quantity::displacement:
      break;
  }
  return 1;
}

QString Units::format(Channel c, double si) const {
  if (!std::isfinite(si)) return QCoreApplication::translate("hydrocast::ui::Units", "missing");
  return QStringLiteral("%1 %2").arg(QLocale().toString(toDisplay(c, si), 'f', decimals(c)), symbol(c));
}

QString Units::axisTitle(Quantity q) const {
  const char* name = nullptr;
  switch (q) {
    case Quantity::pressure:
      name = QT_TRANSLATE_NOOP("hydrocast::ui::Units", "Pressure (%1)");
      break;
    case Quantity::flow:
      name = QT_TRANSLATE_NOOP("hydrocast::ui::Units", "Flow (%1)");
      break;
    case Quantity::temperature:
      name = QT_TRANSLATE_NOOP("hydrocast::ui::Units", "Temperature (%1)");
      break;
    case Quantity::displacement:
      name = QT_TRANSLATE_NOOP("hydrocast::ui::Units", "Displacement (%1)");
      break;
  }
  return QCoreApplication::translate("hydrocast::ui::Units", name).arg(symbol(q));
}

}  // namespace hydrocast::ui
