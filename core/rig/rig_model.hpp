// SPDX-License-Identifier: GPL-3.0-or-later
// The rig's equations: a dynamic model of the whole test rig of docs/rig.md as a
// system of ordinary differential equations dx/dt = f(x, u). One body for
// the coupled pistons of cylinders 12 and 16, chamber pressures with the
// entrained-air bulk modulus, valve spools, relief valves, the oil's
// temperature. The sensors' lags are applied at their sample times (sensors.hpp).
//
// The state is held in scaled units so that every component is O(1) for the
// solver's error control: positions in mm, pressures in MPa, flows in L/min.
#pragma once

#include <array>

#include "rig/rig_config.hpp"

namespace hydrocast::rig {

/// Indices into the scaled state vector.
enum StateIndex : int {
  kX = 0,  ///< piston displacement of cylinder 12 [mm]
  kV,      ///< piston speed [m/s]
  kPA,     ///< cap-side pressure of cylinder 12 [MPa]
  kPB,     ///< rod-side pressure of cylinder 12 [MPa]
  kPL,     ///< cap-side pressure of load cylinder 16 [MPa]
  kPS,     ///< supply pressure after pump 3 [MPa]
  kPT,     ///< return-line pressure before the tank [MPa]
  kY7,     ///< valve 7 spool position (-1 retract .. 0 centre .. +1 extend)
  kW7,     ///< valve 7 spool speed [1/s] / 100
  kY17,    ///< valve 17 spool position
  kW17,    ///< valve 17 spool speed [1/s] / 100
  kZ23,    ///< relief valve 23 opening (0..1)
  kZ25,    ///< relief valve 25 opening (0..1)
  kT,      ///< oil temperature [degC]
  kStateCount
};

using State = std::array<double, kStateCount>;

/// The operator's (or controller's) settings, held constant between events.
struct RigInputs {
  int valve7 = 0;               ///< -1 retract, 0 centre, +1 extend
  int valve17 = 0;              ///< -1 retract load cylinder, 0 centre, +1 extend it (push 12 back)
  double relief25_set = 1.5e6;  ///< Pa
  double throttle9_area = 0.0;  ///< m^2, 0 closed
  double valve8_flow = 0.0;     ///< m^3/s set point of speed-control valve 8, 0 closed
  bool heater_on = true;        ///< thermostat active
  double heater_set = 24.0;     ///< degC
  double load_force = 0.0;      ///< external force on load cylinder 16's rod, pushing rod 12 back [N]
  double pump_factor = 1.0;     ///< pump flow over its mean (flow ripple; rig/disturbance.hpp)
  /// Relief valve 23's set point, the system pressure [Pa]; 0: the rig file's setting. The operator turns
  /// it for the acceptance tests (slow pressure ramps, proof pressure) within relief_23.max_set_MPa.
  double relief23_set = 0.0;
  /// Shut-off valve 26 in line A (between the flow meter and the cap port) closed: the cap chamber is
  /// blocked whatever valve 7 does (acceptance tests: pressure decay, creep under load).
  bool line_a_shut = false;
  bool operator==(const RigInputs&) const = default;
};

/// The true values the five sensors look at, SI units.
struct TrueSignals {
  double pn = 0, pr = 0, qa = 0, temp = 0, x = 0, v = 0;
};

/// Instantaneous flows and forces of a state, SI units, for tests and balances.
struct RigFlows {
  double q_inlet = 0;     ///< flow into the cap side through line A (what the turbine sees) [m^3/s]
  double q_internal = 0;  ///< internal leakage cap -> rod, eq. 13 [m^3/s]
  double q_external = 0;  ///< external leakage from the rod side, eq. 15 [m^3/s]
  double q_rod_out = 0;   ///< rod side -> return line through valve 7 [m^3/s]
  double q_relief23 = 0, q_relief25 = 0, q_throttle9 = 0, q_valve8 = 0;
  double eb_cap = 0, eb_rod = 0;  ///< bulk modulus at the chamber pressures [Pa]
  double v_cap = 0, v_rod = 0;    ///< chamber volumes [m^3]
  double k1 = 0;                  ///< internal leakage coefficient at T and p [m^3/(s*Pa)]
  double friction = 0;            ///< friction force opposing motion [N]
  double load_force = 0;          ///< force of cylinder 16 on rod 12 [N]
  double heat_in = 0;             ///< dissipated hydraulic power [W]
};

class RigModel {
 public:
  explicit RigModel(RigConfig config);
  const RigConfig& config() const { return cfg_; }

  /// dx/dt of the scaled state.
  void derivatives(const State& x, const RigInputs& u, State& dxdt) const;
  /// Flows and forces at a state (SI).
  RigFlows flows(const State& x, const RigInputs& u) const;
  /// What the sensors see at a state.
  TrueSignals true_signals(const State& x, const RigInputs& u) const;
  /// A resting state: cylinder retracted, pressures at rest, oil at temp_c.
  State rest_state(double temp_c, double load_pa) const;
  /// Viscosity of the oil at temperature T [degC] and pressure p [Pa] (eq. 10, with the rig's air).
  double viscosity(double temp_c, double p) const;
  /// Bulk modulus at gauge pressure p with the rig's entrained air [Pa].
  double bulk_modulus(double p) const;
  /// Relief valve 23's set point in force under the settings u [Pa].
  double relief23_set(const RigInputs& u) const;

  /// Scale of each state component: SI value = scaled * scale[i] (temperatures 1).
  static const State& scale();

 private:
  RigConfig cfg_;
  double s0_, sa_, sl_;
  double mu_ref_;  // viscosity at the leakage reference temperature, p = 0
};

}  // namespace hydrocast::rig
