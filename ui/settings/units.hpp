// SPDX-License-Identifier: GPL-3.0-or-later
// The one place that turns HydroCast's SI values into what the user sees:
// the chosen units (pressure in MPa or bar, flow in L/min, displacement in
// mm, temperature in degC), their symbols, decimals, readout texts and axis
// titles. Every number with a unit in the live view goes through here.
#pragma once

#include <QString>
#include <optional>

#include "data/sample.hpp"

namespace hydrocast::ui {

enum class PressureUnit { mpa, bar };
enum class FlowUnit { l_per_min };
enum class DisplacementUnit { mm };

/// Stable strings for the settings file ("MPa", "bar", "L/min", "mm").
QString unit_key(PressureUnit u);
QString unit_key(FlowUnit u);
QString unit_key(DisplacementUnit u);
std::optional<PressureUnit> pressure_unit_from_key(const QString& s);
std::optional<FlowUnit> flow_unit_from_key(const QString& s);
std::optional<DisplacementUnit> displacement_unit_from_key(const QString& s);

/// What a plot axis shows.
enum class Quantity { pressure, flow, temperature, displacement };

class Units {
 public:
  Units() = default;
  explicit Units(PressureUnit p, FlowUnit f = FlowUnit::l_per_min, DisplacementUnit x = DisplacementUnit::mm)
      : pressure_(p), flow_(f), displacement_(x) {}

  PressureUnit pressure() const { return pressure_; }
  FlowUnit flow() const { return flow_; }
  DisplacementUnit displacement() const { return displacement_; }

  static Quantity quantity(Channel c);
  /// Factor from the SI value (Pa, m^3/s, degC, m) to the displayed one.
  double scale(Quantity q) const;
  double scale(Channel c) const { return scale(quantity(c)); }
  double toDisplay(Channel c, double si) const { return si * scale(c); }
  /// "MPa", "bar", "L/min", "\u00b0C", "mm".
  QString symbol(Quantity q) const;
  QString symbol(Channel c) const { return symbol(quantity(c)); }
  /// Decimals that resolve the sensors (0.01 MPa, 0.1 bar, 0.01 L/min, 0.1 degC, 0.1 mm).
  int decimals(Quantity q) const;
  int decimals(Channel c) const { return decimals(quantity(c)); }
  /// A readout: "2.35 MPa" (in the default locale's digits), "missing" for NaN.
  QString format(Channel c, double si) const;
  /// An axis title: "Pressure (MPa)".
  QString axisTitle(Quantity q) const;

 private:
  PressureUnit pressure_ = PressureUnit::mpa;
  FlowUnit flow_ = FlowUnit::l_per_min;
  DisplacementUnit displacement_ = DisplacementUnit::mm;
};

}  // namespace hydrocast::ui
