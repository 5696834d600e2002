// SPDX-License-Identifier: GPL-3.0-or-later
// The operator's settings in the DAQ protocol's terms (docs/daq-protocol.md,
// "Commands"): valve positions, relief-valve set points, flow set points,
// the shut-off valve, the heater. The twin turns them into its internal
// inputs (throttle areas) in one place, here, for the in-process runs and
// for the simulated device alike.
#pragma once

#include "rig/rig_model.hpp"

namespace hydrocast::rig {

struct Setpoints {
  int valve7 = 0;         ///< -1 retract, 0 centre, +1 extend
  int valve17 = 0;        ///< -1 vents the load cylinder, 0 centre, +1 extends it
  double relief25 = 0.0;  ///< Pa, the load pressure
  double relief23 = 0.0;  ///< Pa, the system pressure; 0: the rig file's setting
  double throttle9 =
      0.0;              ///< m^3/s flow set point of throttle valve 9; 0 closed; >= kThrottleOpen fully open
  double valve8 = 0.0;  ///< m^3/s set point of speed-control valve 8
  bool line_a_shut = false;  ///< shut-off valve 26 closed
  bool heater_on = true;
  double heater_set = 24.0;  ///< degC
  bool operator==(const Setpoints&) const = default;
};

/// A flow set point far above any throttle's capacity: throttle valve 9 fully open.
inline constexpr double kThrottleOpen = 1e-3;  // 60 L/min (fits the Modbus map's 16-bit mL/min register)

/// The twin's inputs for the set points: throttle 9's opening for its flow set point at the load in force
/// (none while valve 17 vents the load cylinder, else relief valve 25's setting, at least 0.1 MPa) and the
/// supply pressure in force (relief valve 23's set point, or the rig file's). Fields the protocol does not
/// set (external force, pump ripple) are taken from `base`.
RigInputs inputs_for(const RigConfig& rig, const Setpoints& s, const RigInputs& base = {});

}  // namespace hydrocast::rig
