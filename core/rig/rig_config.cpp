// SPDX-License-Identifier: GPL-3.0-or-later
#include "rig/rig_config.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "numeric/text.hpp"
#include "physics/flow_balance.hpp"

namespace hydrocast::rig {

using nlohmann::json;

double RigConfig::piston_area() const { return physics::piston_area(cylinder.bore); }
double RigConfig::annulus_area() const { return physics::annulus_area(cylinder.bore, cylinder.rod); }
double RigConfig::load_area() const { return physics::piston_area(load_cylinder.bore); }

namespace {

constexpr int kFormatVersion = 1;
const char* const kChannelKeys[kChannelCount] = {"pn", "pr", "qs", "T", "x"};

/// One numeric field of the rig file: JSON path, the SI value it fills, the
/// factor from the file's unit to SI, and the admissible range in SI.
struct Field {
  std::string section;  // "" for top level
  std::string key;
  double* value;
  double to_si;
  double lo, hi;
  bool optional = false;  // keeps its default when the file does not have it (added after version 1)
};

struct IntField {
  std::string section, key;
  int* value;
  int lo, hi;
};

struct TextField {
  std::string section, key;
  std::string* value;
};

struct Schema {
  std::vector<Field> numbers;
  std::vector<IntField> integers;
  std::vector<TextField> texts;
};

constexpr double mm = 1e-3, L = 1e-3, MPa = 1e6, Lmin = 1e-3 / 60.0, ms = 1e-3, mm2 = 1e-6;

Schema schema_for(RigConfig& r) {
  Schema s;
  auto num = [&](const std::string& sec, const std::string& key, double& v, double f, double lo, double hi) {
    s.numbers.push_back(Field{sec, key, &v, f, lo, hi});
  };
  auto opt = [&](const std::string& sec, const std::string& key, double& v, double f, double lo, double hi) {
    s.numbers.push_back(Field{sec, key, &v, f, lo, hi, true});
  };
  auto& c = r.cylinder;
  num("cylinder", "bore_mm", c.bore, mm, 1e-3, 1.0);
  num("cylinder", "rod_mm", c.rod, mm, 1e-3, 1.0);
  num("cylinder", "stroke_mm", c.stroke, mm, 1e-3, 10.0);
  num("cylinder", "dead_volume_cap_L", c.dead_volume_cap, L, 1e-7, 1.0);
  num("cylinder", "dead_volume_rod_L", c.dead_volume_rod, L, 1e-7, 1.0);
  num("cylinder", "moving_mass_kg", c.moving_mass, 1.0, 1e-3, 1e5);
  num("cylinder", "internal_leakage_m3_per_s_Pa", c.k1_ref, 1.0, 0.0, 1e-9);
  num("cylinder", "internal_leakage_ref_temp_C", c.k1_ref_temp, 1.0, -40.0, 150.0);
  num("cylinder", "external_leakage_m3_per_s_Pa", c.k2, 1.0, 0.0, 1e-9);
  auto& lc = r.load_cylinder;
  num("load_cylinder", "bore_mm", lc.bore, mm, 1e-3, 1.0);
  num("load_cylinder", "rod_mm", lc.rod, mm, 1e-3, 1.0);
  num("load_cylinder", "stroke_mm", lc.stroke, mm, 1e-3, 10.0);
  num("load_cylinder", "dead_volume_L", lc.dead_volume, L, 1e-7, 1.0);
  auto& f = r.friction;
  num("friction", "coulomb_N", f.coulomb, 1.0, 0.0, 1e6);
  num("friction", "static_ratio", f.static_ratio, 1.0, 1.0, 10.0);
  num("friction", "stribeck_velocity_mm_s", f.stribeck_velocity, mm, 1e-6, 1.0);
  num("friction", "viscous_Ns_per_m", f.viscous, 1.0, 0.0, 1e7);
  num("friction", "smoothing_velocity_mm_s", f.smoothing_velocity, mm, 1e-9, 1e-1);
  num("end_stops", "stiffness_N_per_m", r.end_stops.stiffness, 1.0, 1e3, 1e12);
  num("end_stops", "damping_Ns_per_m", r.end_stops.damping, 1.0, 0.0, 1e9);
  auto& o = r.oil;
  num("oil", "density_kg_m3", o.density, 1.0, 500.0, 1500.0);
  num("oil", "bulk_modulus_MPa", o.bulk_modulus, MPa, 1e7, 1e10);
  num("oil", "air_fraction_pct", o.air_fraction, 0.01, 0.0, 0.5);
  num("oil", "polytropic_exponent", o.polytropic, 1.0, 1.0, 1.67);
  num("oil", "viscosity_40C_Pa_s", o.viscosity_40, 1.0, 1e-4, 10.0);
  num("oil", "viscosity_temperature_coeff_per_C", o.lambda, 1.0, 0.0, 0.2);
  num("oil", "viscosity_pressure_coeff_per_Pa", o.alpha, 1.0, 0.0, 1e-7);
  num("oil", "thermal_expansion_per_K", o.thermal_expansion, 1.0, 0.0, 1e-2);
  num("pump", "flow_Lmin", r.pump.flow, Lmin, 1e-3 * Lmin, 1e4 * Lmin);
  num("pump", "leakage_m3_per_s_Pa", r.pump.leakage, 1.0, 0.0, 1e-9);
  num("pump", "supply_volume_L", r.pump.supply_volume, L, 1e-6, 1.0);
  opt("pump", "ripple_pct", r.pump.ripple, 0.01, 0.0, 0.5);
  opt("pump", "shaft_speed_rpm", r.pump.shaft_speed_rpm, 1.0, 1.0, 1e5);
  opt("pump", "ripple_pulses_per_rev", r.pump.ripple_pulses_per_rev, 1.0, 1.0, 100.0);
  auto relief = [&](const std::string& sec, ReliefConfig& rv) {
    num(sec, "set_MPa", rv.set_pressure, MPa, 0.01 * MPa, 100 * MPa);
    num(sec, "override_pct", rv.override_frac, 0.01, 1e-3, 1.0);
    num(sec, "time_constant_ms", rv.time_constant, ms, 1e-2 * ms, 10.0);
    num(sec, "rated_flow_Lmin", rv.rated_flow, Lmin, 1e-3 * Lmin, 1e4 * Lmin);
    opt(sec, "max_set_MPa", rv.max_set, MPa, 0.01 * MPa, 100 * MPa);
  };
  relief("relief_23", r.relief23);
  relief("relief_25", r.relief25);
  auto valve = [&](const std::string& sec, ValveConfig& v) {
    num(sec, "natural_frequency_rad_s", v.natural_frequency, 1.0, 1.0, 1e5);
    num(sec, "damping", v.damping, 1.0, 0.05, 10.0);
    num(sec, "discharge_coefficient", v.cq, 1.0, 0.1, 1.0);
    num(sec, "max_area_mm2", v.max_area, mm2, 1e-3 * mm2, 1e4 * mm2);
    num(sec, "leak_area_mm2", v.leak_area, mm2, 0.0, 1.0 * mm2);
  };
  valve("valve_7", r.valve7);
  valve("valve_17", r.valve17);
  auto& fc = r.flow_control;
  num("flow_control", "discharge_coefficient", fc.cq, 1.0, 0.1, 1.0);
  num("flow_control", "throttle_9_max_area_mm2", fc.throttle_max_area, mm2, 1e-3 * mm2, 1e4 * mm2);
  num("flow_control", "valve_8_compensator_dp_MPa", fc.compensator_dp, MPa, 0.01 * MPa, 10 * MPa);
  num("flow_control", "valve_8_max_area_mm2", fc.compensator_max_area, mm2, 1e-3 * mm2, 1e4 * mm2);
  num("flow_control", "check_valve_area_mm2", fc.check_valve_area, mm2, 1e-3 * mm2, 1e4 * mm2);
  num("return_line", "back_pressure_MPa", r.return_line.back_pressure, MPa, 0.0, 5 * MPa);
  num("return_line", "resistance_MPa_per_Lmin", r.return_line.resistance, MPa / Lmin, 0.0, 1e13);
  auto& t = r.thermal;
  num("thermal", "heat_capacity_J_per_K", t.heat_capacity, 1.0, 1.0, 1e9);
  num("thermal", "loss_conductance_W_per_K", t.loss_conductance, 1.0, 0.0, 1e6);
  num("thermal", "ambient_C", t.ambient, 1.0, -40.0, 60.0);
  num("thermal", "heater_power_W", t.heater_power, 1.0, 0.0, 1e6);
  num("thermal", "cooler_conductance_W_per_K", t.cooler_conductance, 1.0, 0.0, 1e6);
  num("thermal", "thermostat_gain_W_per_K", t.controller_gain, 1.0, 0.0, 1e7);
  num("solver", "relative_tolerance", r.solver_rel_tol, 1.0, 1e-12, 1e-2);
  num("solver", "absolute_tolerance", r.solver_abs_tol, 1.0, 1e-15, 1e-2);
  num("safety", "pressure_alarm_MPa", r.max_pressure_alarm, MPa, 0.1 * MPa, 100 * MPa);
  num("safety", "temperature_alarm_C", r.max_temperature_alarm, 1.0, 0.0, 200.0);
  for (int i = 0; i < kChannelCount; ++i) {
    auto& sc = r.sensors[i];
    const std::string sec = std::string("sensors.") + kChannelKeys[i];
    num(sec, "range_lo", sc.range_lo, 1.0, -1e6, 1e6);
    num(sec, "range_hi", sc.range_hi, 1.0, -1e6, 1e6);
    num(sec, "accuracy_pct_fs", sc.accuracy_fs, 0.01, 0.0, 0.2);
    num(sec, "accuracy_pct_reading", sc.accuracy_reading, 0.01, 0.0, 0.5);
    num(sec, "noise_pct_fs", sc.noise_fs, 0.01, 0.0, 0.2);
    num(sec, "noise_pct_reading", sc.noise_reading, 0.01, 0.0, 0.5);
    num(sec, "time_constant_ms", sc.time_constant, ms, 0.0, 1e3);
    num(sec, "resolution", sc.resolution, 1.0, 0.0, 1e3);
    num(sec, "linearity_pct_fs", sc.linearity_fs, 0.01, 0.0, 0.2);
    num(sec, "low_flow_limit", sc.low_flow_limit, 1.0, 0.0, 1e3);
    num(sec, "dropout_probability", sc.dropout_prob, 1.0, 0.0, 0.5);
    num(sec, "spike_probability", sc.spike_prob, 1.0, 0.0, 0.5);
    s.integers.push_back(IntField{sec, "bits", &sc.bits, 0, 32});
    s.texts.push_back(TextField{sec, "unit", &sc.unit});
    s.texts.push_back(TextField{sec, "serial", &sc.serial});
    s.texts.push_back(TextField{sec, "calibration_date", &sc.calibration_date});
  }
  s.texts.push_back(TextField{"", "id", &r.id});
  s.texts.push_back(TextField{"", "name", &r.name});
  return s;
}

std::string path_of(const std::string& sec, const std::string& key) {
  return sec.empty() ? key : sec + "." + key;
}

const json* find_section(const json& root, const std::string& sec) {
  const json* node = &root;
  if (sec.empty()) return node;
  std::stringstream ss(sec);
  std::string part, walked;
  while (std::getline(ss, part, '.')) {
    walked = walked.empty() ? part : walked + "." + part;
    if (!node->is_object()) throw RigFileError(walked, "expected an object");
    auto it = node->find(part);
    if (it == node->end()) throw RigFileError(walked, "missing section");
    if (!it->is_object())
      throw RigFileError(walked, "expected an object, got " + std::string(it->type_name()));
    node = &*it;
  }
  return node;
}

}  // namespace

void set_default_sensors(RigConfig& r) {
  // docs/rig.md "Sensors": defaults of the paper's rig.
  auto& pn = r.sensors[0];
  pn = SensorConfig{Channel::pn, "MPa", 0.0, 25.0, 0.0025, 0.0, 0.0002,       0.0,         0.68e-3,
                    16,          0.0,   0.0, 0.0,  0.0,    0.0, "PT-12-0417", "2026-09-01"};
  auto& pr = r.sensors[1];
  pr = pn;
  pr.channel = Channel::pr;
  pr.serial = "PT-12-0418";
  auto& qs = r.sensors[2];
  qs = SensorConfig{Channel::qs, "L/min", 0.0, 10.0, 0.0, 0.02, 0.0,       0.004,       20e-3,
                    16,          0.0,     0.0, 1.0,  0.0, 0.0,  "TF-0089", "2026-09-01"};
  auto& T = r.sensors[3];
  T = SensorConfig{Channel::temp, "degC", 0.0, 100.0, 0.003, 0.0,        0.0002,      0.0, 2.0, 16,
                   0.0,           0.0,    0.0, 0.0,   0.0,   "PT100-33", "2026-09-01"};
  auto& x = r.sensors[4];
  x = SensorConfig{Channel::x, "mm", 0.0,    300.0, 0.0, 0.0, 0.00001,     0.0,         0.0,
                   0,          0.01, 0.0005, 0.0,   0.0, 0.0, "DW-300-52", "2026-09-01"};
}

RigConfig default_rig() {
  RigConfig r;
  r.name = "Cylinder test rig of the paper (50/28/250 mm)";
  set_default_sensors(r);
  return r;
}

RigConfig parse_rig_json(std::string_view text) {
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers like 1e400
    throw RigFileError("", std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object()) throw RigFileError("", "the rig file must be a JSON object");
  auto fmt = root.find("format");
  if (fmt == root.end() || !fmt->is_string() || fmt->get<std::string>() != "hydrocast-rig")
    throw RigFileError("format", "must be \"hydrocast-rig\"");
  auto ver = root.find("version");
  if (ver == root.end() || !ver->is_number_integer())
    throw RigFileError("version", "missing or not an integer");
  if (ver->get<int>() != kFormatVersion)
    throw RigFileError("version", "unsupported version " + std::to_string(ver->get<int>()) +
                                      " (this HydroCast reads " + std::to_string(kFormatVersion) + ")");
  RigConfig r;
  set_default_sensors(r);
  Schema s = schema_for(r);
  for (const auto& f : s.numbers) {
    const json* sec = find_section(root, f.section);
    auto it = sec->find(f.key);
    const std::string p = path_of(f.section, f.key);
    if (it == sec->end()) {
      if (f.optional) continue;
      throw RigFileError(p, "missing");
    }
    if (!it->is_number()) throw RigFileError(p, std::string("expected a number, got ") + it->type_name());
    const double v = it->get<double>();
    if (!std::isfinite(v)) throw RigFileError(p, "not a finite number");
    const double si = v * f.to_si;
    if (si < f.lo || si > f.hi) {
      std::ostringstream o;
      o << "value " << v << " outside the admissible range " << f.lo / f.to_si << " .. " << f.hi / f.to_si;
      throw RigFileError(p, o.str());
    }
    *f.value = si;
  }
  for (const auto& f : s.integers) {
    const json* sec = find_section(root, f.section);
    auto it = sec->find(f.key);
    const std::string p = path_of(f.section, f.key);
    if (it == sec->end()) throw RigFileError(p, "missing");
    if (!it->is_number_integer()) throw RigFileError(p, "expected an integer");
    const auto v = it->get<long long>();
    if (v < f.lo || v > f.hi)
      throw RigFileError(p, "value " + std::to_string(v) + " outside " + std::to_string(f.lo) + " .. " +
                                std::to_string(f.hi));
    *f.value = static_cast<int>(v);
  }
  for (const auto& f : s.texts) {
    const json* sec = find_section(root, f.section);
    auto it = sec->find(f.key);
    const std::string p = path_of(f.section, f.key);
    if (it == sec->end()) throw RigFileError(p, "missing");
    if (!it->is_string()) throw RigFileError(p, "expected a string");
    *f.value = it->get<std::string>();
  }
  // consistency
  if (r.cylinder.rod >= r.cylinder.bore)
    throw RigFileError("cylinder.rod_mm", "must be smaller than bore_mm");
  if (r.load_cylinder.rod >= r.load_cylinder.bore)
    throw RigFileError("load_cylinder.rod_mm", "must be smaller than bore_mm");
  if (r.load_cylinder.stroke < r.cylinder.stroke)
    throw RigFileError("load_cylinder.stroke_mm", "must be at least the test cylinder's stroke");
  if (r.relief23.max_set < r.relief23.set_pressure)
    throw RigFileError("relief_23.max_set_MPa", "must be at least set_MPa");
  if (r.relief25.max_set < r.relief25.set_pressure)
    throw RigFileError("relief_25.max_set_MPa", "must be at least set_MPa");
  if (r.id.empty()) throw RigFileError("id", "must not be empty");
  for (int i = 0; i < kChannelCount; ++i) {
    const std::string p = std::string("sensors.") + kChannelKeys[i] + ".range_hi";
    if (r.sensors[i].range_hi <= r.sensors[i].range_lo) throw RigFileError(p, "must be above range_lo");
    if (r.sensors[i].bits == 0 && r.sensors[i].resolution <= 0.0)
      throw RigFileError(std::string("sensors.") + kChannelKeys[i] + ".resolution",
                         "give bits or a resolution > 0");
  }
  return r;
}

RigConfig load_rig_file(const std::string& path) {
  const std::optional<std::string> text = read_whole_file(path);
  if (!text) throw RigFileError("", "cannot open rig file '" + path + "'");
  try {
    return parse_rig_json(*text);
  } catch (const RigFileError& e) {
    throw RigFileError(e.field, std::string("rig file '") + path + "': " + e.what());
  }
}

std::string rig_to_json(const RigConfig& rig) {
  RigConfig copy = rig;
  Schema s = schema_for(copy);
  json root = json::object();
  root["format"] = "hydrocast-rig";
  root["version"] = kFormatVersion;
  auto section = [&](const std::string& sec) -> json& {
    json* node = &root;
    if (sec.empty()) return *node;
    std::stringstream ss(sec);
    std::string part;
    while (std::getline(ss, part, '.')) {
      if (!node->contains(part)) (*node)[part] = json::object();
      node = &(*node)[part];
    }
    return *node;
  };
  // 12 significant digits: what a person edits, free of unit-conversion noise
  for (const auto& f : s.numbers) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.12g", *f.value / f.to_si);
    section(f.section)[f.key] = std::strtod(buf, nullptr);
  }
  for (const auto& f : s.integers) section(f.section)[f.key] = *f.value;
  for (const auto& f : s.texts) section(f.section)[f.key] = *f.value;
  return root.dump(2) + "\n";
}

std::vector<SensorInfo> sensor_infos(const RigConfig& rig) {
  std::vector<SensorInfo> out;
  for (const auto& s : rig.sensors) {
    SensorInfo i;
    i.channel = s.channel;
    i.unit = s.unit;
    i.range_lo = s.range_lo;
    i.range_hi = s.range_hi;
    i.serial = s.serial;
    i.calibration_date = s.calibration_date;
    out.push_back(i);
  }
  return out;
}

}  // namespace hydrocast::rig
