// SPDX-License-Identifier: GPL-3.0-or-later
// Per-channel calibration applied to samples on input: zero and span, or a
// 4-20 mA transmitter's scaling, and a pressure tare. Stored with the
// campaign (sensor table zero/span and the metadata key "calibration").
#pragma once

#include <array>
#include <string>
#include <vector>

#include "data/sample.hpp"

namespace hydrocast::io {

/// SI value out = (SI value in - zero) * span.
struct ChannelCalibration {
  double zero = 0.0;  ///< SI units of the channel
  double span = 1.0;
  /// A 4-20 mA transmitter whose input arrives in mA: 4 mA -> lo, 20 mA -> hi (SI).
  static ChannelCalibration from_4_20mA(double lo_si, double hi_si);
  bool operator==(const ChannelCalibration&) const = default;
};

struct Calibration {
  std::array<ChannelCalibration, kChannelCount> channel{};
  double pn_tare = 0.0;  ///< Pa subtracted from pn after zero/span
  double pr_tare = 0.0;  ///< Pa subtracted from pr

  bool identity() const;
  /// Applies zero/span then the tare to a sample's measured channels (NaN stays NaN).
  void apply(Sample& s) const;
  /// Sets the tares so that `at_rest` (pressures with the rig vented) reads zero.
  void tare(const Reading& at_rest);
  /// JSON text for the campaign metadata; parse() reads it back (throws std::invalid_argument).
  std::string to_json() const;
  static Calibration parse(const std::string& json);
  /// The sensors' metadata with this calibration's zero and span filled in.
  std::vector<SensorInfo> annotate(std::vector<SensorInfo> sensors) const;
};

}  // namespace hydrocast::io
