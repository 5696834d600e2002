// SPDX-License-Identifier: GPL-3.0-or-later
// The five sensors of the rig (docs/rig.md "Sensors"): first-order lag, a fixed
// calibration error per sensor (offset and gain, drawn once from the
// sensor's serial number), a smooth linearity error, white noise,
// quantisation to the ADC's bits or the sensor's resolution, clipping to the
// range, and optional dropouts (missing values) and spikes (outliers).
#pragma once

#include <array>
#include <cstdint>

#include "data/sample.hpp"
#include "rig/random.hpp"
#include "rig/rig_model.hpp"

namespace hydrocast::rig {

/// Engineering-unit value of a channel from SI, and back.
double si_to_unit(Channel c, double si);
double unit_to_si(Channel c, double unit_value);

class SensorBank {
 public:
  SensorBank(const RigConfig& rig, uint64_t noise_seed);
  /// Sets every lag to the current true value (a sensor that has been on for long).
  void settle(const TrueSignals& truth);
  /// Advances the sensors by dt [s] to the new true values and returns what
  /// the DAQ reads now, SI units (NaN for a dropout).
  Reading sample(double dt, const TrueSignals& truth);
  /// The fixed systematic error of the displacement sensor at x [m] (linearity), m.
  double linearity_error(double x) const;

 private:
  struct Channel_ {
    SensorConfig cfg;
    double lag = 0.0, prev_in = 0.0;
    bool primed = false;
    double offset = 0.0, gain = 1.0;  // calibration error, unit
    double lin1 = 0.0, lin2 = 0.0;    // linearity shape coefficients, unit
    double step = 0.0;                // quantisation step, unit
  };
  double measure(Channel_& ch, double dt, double true_unit);
  std::array<Channel_, kChannelCount> ch_;
  Random noise_;
};

}  // namespace hydrocast::rig
