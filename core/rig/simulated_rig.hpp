// SPDX-License-Identifier: GPL-3.0-or-later
// The digital twin as a device: the rig model integrated in time, read by its
// sensors at a fixed sample period, driven by the operator's settings. Used
// by the protocol runner, the simulated DAQ device and the in-process source.
#pragma once

#include <cstdint>

#include "data/sample.hpp"
#include "rig/sensors.hpp"
#include "rig/simulator.hpp"

namespace hydrocast::rig {

class SimulatedRig {
 public:
  /// At rest: cylinder retracted, oil at temp_c, load cylinder charged to load_pa.
  SimulatedRig(const RigConfig& rig, uint64_t seed, double temp_c, double load_pa, double t0 = 0.0);

  /// Applies the operator's settings now.
  void command(const RigInputs& u) { sim_.set_inputs(u); }
  const RigInputs& inputs() const { return sim_.inputs(); }
  /// Advances by dt and reads the sensors: measured and true channels.
  Sample next_sample(double dt);
  double time() const { return sim_.time(); }
  const State& state() const { return sim_.state(); }
  const RigModel& model() const { return sim_.model(); }
  const RigSimulator& simulator() const { return sim_; }
  RigSimulator& simulator() { return sim_; }
  const SensorBank& sensors() const { return sensors_; }

 private:
  RigSimulator sim_;
  SensorBank sensors_;
};

}  // namespace hydrocast::rig
