// SPDX-License-Identifier: GPL-3.0-or-later
// The operator's set points (rig::Setpoints) as the DAQ protocol's commands
// (docs/daq-protocol.md, "Commands"), both ways: SetpointCommands turns new
// set points into the frames that change a device's settings, and
// apply_command() is the device's side, which the simulated rig runs. One
// conversion for the GUI's live source (ui::IoSource), the acceptance runner's
// device port (RigLinkPort) and the simulated device.
#pragma once

#include <cstdint>
#include <vector>

#include "daq/frame.hpp"
#include "rig/setpoints.hpp"

namespace hydrocast::io {

/// The wire units of the commands: kPa, mL/min (throttle 9's set point at
/// most rig::kThrottleOpen, its fully open value), 0.01 degC; rounded.
int32_t wire_kpa(double pa);
int32_t wire_ml_min(double m3s);
int32_t wire_cdeg(double degc);

class SetpointCommands {
 public:
  /// Relief valve 23 (the system pressure) and shut-off valve 26: sent with
  /// the others the first time (first_too), or only when they change
  /// (on_change: a device map without those commands never sees them while
  /// the operator leaves them alone).
  enum class Optional { first_too, on_change };
  explicit SetpointCommands(Optional optional = Optional::first_too) : optional_(optional) {}

  /// The frames that bring the device from the set points last sent to `s`:
  /// one per set point whose wire value changed (all of them the first time
  /// and after reset()). A directional valve that centres goes first, one
  /// that opens goes last, the pressure, flow and heater settings between,
  /// so the cylinder stops before and moves after the other settings change.
  std::vector<daq::Frame> frames(const rig::Setpoints& s);
  /// The next frames() sends every set point again (a device that came back).
  void reset() { sent_any_ = false; }
  /// The device went to its safe state (EmergencyStop): both directional
  /// valves centred and the heater off, as it holds them now.
  void device_safe();
  bool sent_any() const { return sent_any_; }
  /// The set points last sent (the initial ones before the first frames()).
  const rig::Setpoints& last() const { return last_; }
  void set_last(const rig::Setpoints& s) { last_ = s; }

 private:
  Optional optional_;
  rig::Setpoints last_;
  bool sent_any_ = false;
};

/// The device's side: a set-point command applied to `sp` (back from the wire
/// units); false (and sp unchanged) for any other frame.
bool apply_command(const daq::Frame& f, rig::Setpoints& sp);

}  // namespace hydrocast::io
