// SPDX-License-Identifier: GPL-3.0-or-later
// The test rig's description (docs/rig.md): geometry, oil, valves, pump, thermal
// plant and sensors. Read from a JSON rig file whose keys carry their units
// (bore_mm, dead_volume_cap_L, ...); held here in SI units.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "data/sample.hpp"
#include "physics/friction.hpp"

namespace hydrocast::rig {

/// A bad rig file: `field` is the JSON path (e.g. "cylinder.bore_mm").
struct RigFileError : std::runtime_error {
  RigFileError(std::string field_path, const std::string& reason)
      : std::runtime_error(field_path.empty() ? reason : field_path + ": " + reason),
        field(std::move(field_path)) {}
  std::string field;
};

struct CylinderConfig {
  double bore = 0.050, rod = 0.028, stroke = 0.250;       // m
  double dead_volume_cap = 1e-4, dead_volume_rod = 1e-4;  // m^3
  double moving_mass = 10.0;                              // kg, both pistons and rods
  double k1_ref = 2e-13;                                  // internal leakage at ref temp [m^3/(s*Pa)]
  double k1_ref_temp = 40.0;                              // degC
  double k2 = 1e-14;                                      // external leakage [m^3/(s*Pa)]
};

struct LoadCylinderConfig {
  double bore = 0.050, rod = 0.028, stroke = 0.250;
  double dead_volume = 1e-4;
};

struct EndStopConfig {
  double stiffness = 1e8;  // N/m
  double damping = 4e4;    // N*s/m
};

struct OilConfig {
  double density = 870.0;       // kg/m^3
  double bulk_modulus = 1.5e9;  // pure oil El [Pa]
  double air_fraction = 0.005;  // at atmosphere (0..1)
  double polytropic = 1.4;
  double viscosity_40 = 0.040;        // Pa*s at 40 degC
  double lambda = 0.025;              // 1/degC (eq. 7)
  double alpha = 2.5e-8;              // 1/Pa (eq. 8)
  double thermal_expansion = 6.2e-4;  // 1/K (eq. 5-6)
};

struct ValveConfig {                 // 4/3 directional valve 7 or 17
  double natural_frequency = 100.0;  // rad/s
  double damping = 1.0;
  double cq = 0.67;
  double max_area = 8e-6;   // m^2, each metering edge at full stroke
  double leak_area = 2e-9;  // m^2, closed-centre leakage
};

struct ReliefConfig {
  double set_pressure = 12e6;    // Pa
  double override_frac = 0.05;   // fully open 5 % above set point
  double time_constant = 0.010;  // s
  double rated_flow = 2.5e-4;    // m^3/s at full opening
  double max_set = 16e6;         // Pa, the highest setting the valve's spring allows (acceptance tests)
};

struct PumpConfig {
  double flow = 1.6667e-4;      // m^3/s (10 L/min)
  double leakage = 1e-12;       // m^3/(s*Pa)
  double supply_volume = 5e-4;  // m^3 of line between pump and valves
  // flow ripple (docs/disturbances.md): q = flow * (1 + ripple * sin(2 pi f t)), f = pulses * n / 60
  double ripple = 0.0;                  // amplitude, fraction of the mean flow (0: none)
  double shaft_speed_rpm = 1450.0;      // 4-pole motor at 50 Hz
  double ripple_pulses_per_rev = 18.0;  // axial piston pump with 9 pistons: 2 z
  double ripple_frequency() const { return ripple_pulses_per_rev * shaft_speed_rpm / 60.0; }
};

struct FlowControlConfig {
  double cq = 0.67;
  double throttle_max_area = 1e-5;     // throttle 9 [m^2]
  double compensator_dp = 0.6e6;       // valve 8 regulating pressure drop [Pa]
  double compensator_max_area = 4e-6;  // valve 8 metering edge at full [m^2]
  double check_valve_area = 2e-5;      // retract bypass through valve 8's check [m^2]
};

struct ReturnLineConfig {
  double back_pressure = 0.12e6;  // check valve cracking [Pa]
  double resistance = 6e8;        // laminar filter/hose [Pa/(m^3/s)]
};

struct ThermalConfig {
  double heat_capacity = 8.0e4;        // J/K (about 50 L of oil and the tank)
  double loss_conductance = 30.0;      // W/K to ambient
  double ambient = 20.0;               // degC
  double heater_power = 3000.0;        // W
  double cooler_conductance = 1000.0;  // W/K at full cooling (thermostat)
  double controller_gain = 10000.0;    // W/K of the thermostat
};

/// One sensor channel's model (docs/rig.md "Sensors"), in the channel's engineering unit.
struct SensorConfig {
  Channel channel = Channel::pn;
  std::string unit;  // MPa, L/min, degC, mm
  double range_lo = 0.0, range_hi = 1.0;
  double accuracy_fs = 0.0;       // calibration error bound, fraction of full scale
  double accuracy_reading = 0.0;  // calibration gain error bound, fraction of reading
  double noise_fs = 0.0;          // white noise sigma, fraction of full scale
  double noise_reading = 0.0;     // white noise sigma, fraction of reading
  double time_constant = 0.0;     // first-order lag [s]
  int bits = 0;                   // ADC resolution over the range (0: none)
  double resolution = 0.0;        // quantisation step in unit (0: from bits)
  double linearity_fs = 0.0;      // smooth systematic error bound, fraction of FS
  double low_flow_limit = 0.0;    // below it (unit) noise doubles (turbine)
  double dropout_prob = 0.0;      // probability a sample is missing (NaN)
  double spike_prob = 0.0;        // probability of an outlier spike
  std::string serial;
  std::string calibration_date;
};

struct RigConfig {
  std::string id = "paper-rig";
  std::string name;
  CylinderConfig cylinder;
  LoadCylinderConfig load_cylinder;
  physics::StribeckParams friction;
  EndStopConfig end_stops;
  OilConfig oil;
  PumpConfig pump;
  ReliefConfig relief23;
  ReliefConfig relief25;
  ValveConfig valve7;
  ValveConfig valve17;
  FlowControlConfig flow_control;
  ReturnLineConfig return_line;
  ThermalConfig thermal;
  SensorConfig sensors[kChannelCount];
  double solver_rel_tol = 1e-5;
  double solver_abs_tol = 1e-8;
  double max_pressure_alarm = 14e6;  // Pa, per rig safety limits
  double max_temperature_alarm = 60.0;

  double piston_area() const;
  double annulus_area() const;
  double load_area() const;
  const SensorConfig& sensor(Channel c) const { return sensors[static_cast<int>(c)]; }
};

/// The paper's rig with docs/rig.md's defaults (what resources/rigs/paper.json holds).
RigConfig default_rig();
/// Fills the five sensors with docs/rig.md's default sensor models.
void set_default_sensors(RigConfig& r);
/// Parses a rig file; throws RigFileError naming the field and the reason.
RigConfig parse_rig_json(std::string_view text);
/// Reads and parses a rig file from disk.
RigConfig load_rig_file(const std::string& path);
/// The rig as JSON text in the rig-file format (round trip with parse_rig_json).
std::string rig_to_json(const RigConfig& rig);
/// Sensor metadata for the campaign store.
std::vector<SensorInfo> sensor_infos(const RigConfig& rig);

}  // namespace hydrocast::rig
