// SPDX-License-Identifier: GPL-3.0-or-later
#include "accept/plan.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/enum_names.hpp"
#include "numeric/text.hpp"
#include "numeric/units.hpp"

namespace hydrocast::accept {

using nlohmann::json;

namespace {

constexpr EnumNames<StepId, kStepCount> kStepNames{{{
    {StepId::trial_run, "trial_run"},
    {StepId::starting_pressure_extend, "starting_pressure_extend"},
    {StepId::starting_pressure_retract, "starting_pressure_retract"},
    {StepId::proof_pressure, "proof_pressure"},
    {StepId::internal_leakage, "internal_leakage"},
    {StepId::low_pressure_run, "low_pressure_run"},
    {StepId::load_efficiency, "load_efficiency"},
    {StepId::stroke, "stroke"},
}}};

/// One number of a step in the file: its key (with the unit), where it goes, the factor to SI and the
/// admissible range in the file's unit. `in_limits`: under the step's "limits" object.
struct Field {
  const char* key;
  double* value;
  double to_si, lo, hi;
  bool in_limits = false;
};

/// The table of a step's numbers: the one place parse and write read.
std::vector<Field> fields_of(StepPlan& s) {
  switch (s.id) {
    case StepId::trial_run:
      return {{"flow_Lmin", &s.flow, kLmin, 0.1, 1000.0},
              {"max_change_pct", &s.limit, kPct, 0.1, 100.0, true}};
    case StepId::starting_pressure_extend:
    case StepId::starting_pressure_retract:
      return {{"ramp_MPa_per_s", &s.ramp, kMPa, 1e-3, 10.0},
              {"motion_mm", &s.motion, kMm, 0.005, 10.0},
              {"max_MPa", &s.limit, kMPa, 0.001, 10.0, true}};
    case StepId::proof_pressure:
      return {{"factor", &s.factor, 1.0, 1.0, 3.0},
              {"ramp_MPa_per_s", &s.ramp, kMPa, 0.01, 100.0},
              {"hold_s", &s.hold, 1.0, 1.0, 3600.0},
              {"max_drop_MPa", &s.limit, kMPa, 0.001, 100.0, true},
              {"max_movement_mm", &s.limit2, kMm, 0.001, 100.0, true},
              {"alarm_MPa", &s.alarm, kMPa, 0.1, 200.0, true}};
    case StepId::internal_leakage:
      return {{"position_mm", &s.position, kMm, 0.0, 10000.0},
              {"settle_s", &s.settle, 1.0, 0.0, 600.0},
              {"measure_s", &s.measure, 1.0, 0.1, 3600.0},
              {"max_mL_min", &s.limit, kMlMin, 1e-3, 1e6, true}};
    case StepId::low_pressure_run:
      return {{"pressure_MPa", &s.pressure, kMPa, 0.05, 10.0},
              {"flow_Lmin", &s.flow, kLmin, 0.01, 1000.0},
              {"max_speed_cv_pct", &s.limit, kPct, 0.1, 1000.0, true}};
    case StepId::load_efficiency:
      return {{"flow_Lmin", &s.flow, kLmin, 0.1, 1000.0}, {"min_pct", &s.limit, kPct, 1.0, 100.0, true}};
    case StepId::stroke:
      return {{"pressure_MPa", &s.pressure, kMPa, 0.05, 100.0},
              {"flow_Lmin", &s.flow, kLmin, 0.1, 1000.0},
              {"max_deviation_mm", &s.limit, kMm, 0.001, 100.0, true}};
  }
  return {};
}

/// A value in the file's unit without the last-digit noise of the unit conversion (4.000000000000001).
double clean(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.12g", v);
  return std::strtod(b, nullptr);
}

bool has_cycles(StepId id) { return id == StepId::trial_run || id == StepId::low_pressure_run; }

double get_num(const json& o, const std::string& path, const char* key, double lo, double hi) {
  const std::string p = path + "." + key;
  auto it = o.find(key);
  if (it == o.end()) throw PlanError(p, "missing");
  if (!it->is_number()) throw PlanError(p, "expected a number");
  const double v = it->get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream s;
    s << "value " << v << " outside " << lo << " .. " << hi;
    throw PlanError(p, s.str());
  }
  return v;
}

const json& get_obj(const json& o, const std::string& path, const char* key) {
  auto it = o.find(key);
  if (it == o.end()) throw PlanError(path + "." + key, "missing");
  if (!it->is_object()) throw PlanError(path + "." + key, "expected an object");
  return *it;
}

std::string get_text(const json& o, const std::string& path, const char* key) {
  auto it = o.find(key);
  if (it == o.end()) throw PlanError(path + "." + key, "missing");
  if (!it->is_string()) throw PlanError(path + "." + key, "expected a string");
  return it->get<std::string>();
}

std::vector<Prompt> parse_prompts(const json& s, const std::string& path) {
  std::vector<Prompt> out;
  auto it = s.find("prompts");
  if (it == s.end()) return out;
  if (!it->is_array()) throw PlanError(path + ".prompts", "expected an array");
  for (size_t i = 0; i < it->size(); ++i) {
    const json& e = (*it)[i];
    const std::string p = path + ".prompts[" + std::to_string(i) + "]";
    if (!e.is_object()) throw PlanError(p, "expected an object");
    Prompt pr;
    pr.id = get_text(e, p, "id");
    pr.text = get_text(e, p, "text");
    pr.default_answer = get_text(e, p, "default");
    if (auto k = e.find("reading"); k != e.end()) {
      if (!k->is_boolean()) throw PlanError(p + ".reading", "expected true or false");
      pr.reading = k->get<bool>();
    }
    if (pr.reading) pr.unit = get_text(e, p, "unit");
    out.push_back(std::move(pr));
  }
  return out;
}

StepPlan parse_step(const json& s, size_t index) {
  std::string path = "steps[" + std::to_string(index) + "]";
  if (!s.is_object()) throw PlanError(path, "expected an object");
  StepPlan st;
  st.id = step_id_from_string(get_text(s, path, "id"));
  path = "steps." + std::string(to_string(st.id));
  const json& limits = get_obj(s, path, "limits");
  for (const Field& f : fields_of(st)) {
    const double v = f.in_limits ? get_num(limits, path + ".limits", f.key, f.lo, f.hi)
                                 : get_num(s, path, f.key, f.lo, f.hi);
    *f.value = v * f.to_si;
  }
  if (has_cycles(st.id)) st.cycles = static_cast<int>(get_num(s, path, "cycles", 1, 100));
  if (st.id == StepId::internal_leakage) {
    auto it = s.find("methods");
    if (it == s.end()) throw PlanError(path + ".methods", "missing");
    if (!it->is_array() || it->empty())
      throw PlanError(path + ".methods", "expected [\"decay\", \"settle\"] or one of them");
    for (const auto& m : *it) {
      if (m == "decay")
        st.decay = true;
      else if (m == "settle")
        st.creep = true;
      else
        throw PlanError(path + ".methods", "unknown method " + m.dump() + " (decay, settle)");
    }
  }
  if (st.id == StepId::load_efficiency) {
    auto it = s.find("loads_MPa");
    if (it == s.end()) throw PlanError(path + ".loads_MPa", "missing");
    if (!it->is_array() || it->empty())
      throw PlanError(path + ".loads_MPa", "expected a non-empty array of numbers");
    for (size_t i = 0; i < it->size(); ++i) {
      const auto& e = (*it)[i];
      const std::string pi = path + ".loads_MPa[" + std::to_string(i) + "]";
      if (!e.is_number() || !std::isfinite(e.get<double>()) || e.get<double>() <= 0.0 ||
          e.get<double>() > 100.0)
        throw PlanError(pi, "expected a load in MPa, 0 .. 100");
      st.loads.push_back(e.get<double>() * kMPa);
    }
  }
  st.prompts = parse_prompts(s, path);
  return st;
}

}  // namespace

std::string_view to_string(StepId s) { return kStepNames.name(s); }

StepId step_id_from_string(std::string_view s) {
  if (const auto v = kStepNames.find(s)) return *v;
  throw PlanError("id", "unknown step '" + std::string(s) + "' (" + kStepNames.list() + ")");
}

const StepPlan* Plan::find(StepId id) const {
  for (const auto& s : steps)
    if (s.id == id) return &s;
  return nullptr;
}

bool is_acceptance_plan(std::string_view text) {
  const json j = json::parse(text, nullptr, false);
  return j.is_object() && j.value("kind", std::string()) == "acceptance";
}

Plan parse_plan_json(std::string_view text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // a syntax error, or a number out of range
    throw PlanError("", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw PlanError("", "expected a JSON object");
  if (j.value("format", std::string()) != "hydrocast-protocol")
    throw PlanError("format", "expected \"hydrocast-protocol\"");
  if (j.value("kind", std::string()) != "acceptance") throw PlanError("kind", "expected \"acceptance\"");
  Plan p;
  p.id = get_text(j, "", "id").empty() ? "acceptance" : j["id"].get<std::string>();
  p.name = j.value("name", std::string());
  const json& cyl = get_obj(j, "", "cylinder");
  p.rated_pressure = get_num(cyl, "cylinder", "rated_pressure_MPa", 0.1, 100.0) * kMPa;
  p.temperature = get_num(j, "", "temperature_C", -20.0, 120.0);
  p.sample_rate = get_num(j, "", "sample_rate_Hz", 10.0, 10000.0);
  auto it = j.find("steps");
  if (it == j.end()) throw PlanError("steps", "missing");
  if (!it->is_array() || it->empty()) throw PlanError("steps", "expected a non-empty array of steps");
  for (size_t i = 0; i < it->size(); ++i) {
    StepPlan s = parse_step((*it)[i], i);
    if (p.find(s.id)) throw PlanError("steps." + std::string(to_string(s.id)), "appears twice");
    p.steps.push_back(std::move(s));
  }
  return p;
}

Plan load_plan_file(const std::string& path) {
  const std::optional<std::string> text = read_whole_file(path);
  if (!text) throw PlanError("", "cannot open plan file '" + path + "'");
  try {
    return parse_plan_json(*text);
  } catch (const PlanError& e) {
    throw PlanError(e.field, "plan file '" + path + "': " + e.what());
  }
}

std::string plan_to_json(const Plan& p) {
  json j;
  j["format"] = "hydrocast-protocol";
  j["kind"] = "acceptance";
  j["version"] = 1;
  j["id"] = p.id;
  j["name"] = p.name;
  j["cylinder"] = {{"rated_pressure_MPa", clean(p.rated_pressure / kMPa)}};
  j["temperature_C"] = p.temperature;
  j["sample_rate_Hz"] = p.sample_rate;
  json steps = json::array();
  for (StepPlan s : p.steps) {
    json o;
    o["id"] = std::string(to_string(s.id));
    json limits = json::object();
    for (const Field& f : fields_of(s)) (f.in_limits ? limits : o)[f.key] = clean(*f.value / f.to_si);
    o["limits"] = limits;
    if (has_cycles(s.id)) o["cycles"] = s.cycles;
    if (s.id == StepId::internal_leakage) {
      json m = json::array();
      if (s.decay) m.push_back("decay");
      if (s.creep) m.push_back("settle");
      o["methods"] = m;
    }
    if (s.id == StepId::load_efficiency) {
      json l = json::array();
      for (double v : s.loads) l.push_back(clean(v / kMPa));
      o["loads_MPa"] = l;
    }
    if (!s.prompts.empty()) {
      json pr = json::array();
      for (const auto& q : s.prompts) {
        json e = {{"id", q.id}, {"text", q.text}, {"default", q.default_answer}};
        if (q.reading) {
          e["reading"] = true;
          e["unit"] = q.unit;
        }
        pr.push_back(e);
      }
      o["prompts"] = pr;
    }
    steps.push_back(o);
  }
  j["steps"] = steps;
  return j.dump(2) + "\n";
}

Plan default_plan() {
  Plan p;
  p.id = "acceptance";
  p.name = "Acceptance test of a double-acting cylinder";
  p.rated_pressure = 10e6;
  p.temperature = 40.0;
  p.sample_rate = 200.0;
  auto step = [&](StepId id) -> StepPlan& {
    p.steps.emplace_back();
    p.steps.back().id = id;
    return p.steps.back();
  };
  {
    StepPlan& s = step(StepId::trial_run);
    s.cycles = 3;
    s.flow = 4.0 * kLmin;
    s.limit = 5.0 * kPct;
    s.prompts = {
        {"connect",
         "Connect the cylinder to ports A and B, couple its rod to the load cylinder and bleed the air.",
         false, "", "yes"}};
  }
  for (StepId id : {StepId::starting_pressure_extend, StepId::starting_pressure_retract}) {
    StepPlan& s = step(id);
    s.ramp = 0.02 * kMPa;
    s.motion = 0.02 * kMm;
    s.limit = (id == StepId::starting_pressure_extend ? 0.3 : 0.5) * kMPa;
  }
  {
    StepPlan& s = step(StepId::proof_pressure);
    s.factor = 1.5;
    s.ramp = 2.0 * kMPa;
    s.hold = 10.0;
    s.limit = 0.5 * kMPa;
    s.limit2 = 0.05 * kMm;
    s.alarm = 16.0 * kMPa;
    s.prompts = {{"external_leakage",
                  "Inspect the rod seal, the ports and the welds for external leakage during the hold.", true,
                  "drops", "0"}};
  }
  {
    StepPlan& s = step(StepId::internal_leakage);
    s.decay = s.creep = true;
    s.position = 125.0 * kMm;
    s.settle = 1.0;
    s.measure = 2.0;
    s.limit = 200.0 * kMlMin;
  }
  {
    StepPlan& s = step(StepId::low_pressure_run);
    s.pressure = 0.5 * kMPa;
    s.cycles = 2;
    s.flow = 1.0 * kLmin;
    s.limit = 10.0 * kPct;
  }
  {
    StepPlan& s = step(StepId::load_efficiency);
    s.flow = 4.0 * kLmin;
    s.loads = {2e6, 4e6, 6e6, 8e6, 10e6};
    s.limit = 90.0 * kPct;
  }
  {
    StepPlan& s = step(StepId::stroke);
    s.pressure = 1.0 * kMPa;
    s.flow = 4.0 * kLmin;
    s.limit = 1.0 * kMm;
  }
  return p;
}

void validate_plan(const Plan& p, const rig::RigConfig& rig) {
  auto field = [](StepId id, const std::string& key) {
    return "steps." + std::string(to_string(id)) + "." + key;
  };
  auto mpa = [](double v) {
    std::ostringstream s;
    s.precision(3);
    s << v / kMPa << " MPa";
    return s.str();
  };
  const double range_pn = rig.sensor(Channel::pn).range_hi * kMPa,
               range_pr = rig.sensor(Channel::pr).range_hi * kMPa;
  if (p.rated_pressure > rig.relief23.max_set)
    throw PlanError("cylinder.rated_pressure_MPa", mpa(p.rated_pressure) +
                                                       " is above relief valve 23's highest setting (" +
                                                       mpa(rig.relief23.max_set) + ")");
  if (p.temperature >= rig.max_temperature_alarm)
    throw PlanError("temperature_C", "at or above the rig's temperature alarm");
  for (const StepPlan& s : p.steps) {
    if (s.flow > rig.pump.flow) throw PlanError(field(s.id, "flow_Lmin"), "above the pump's flow");
    if (s.pressure > rig.relief23.max_set)
      throw PlanError(field(s.id, "pressure_MPa"),
                      "above relief valve 23's highest setting (" + mpa(rig.relief23.max_set) + ")");
    switch (s.id) {
      case StepId::proof_pressure: {
        const double proof = s.factor * p.rated_pressure;
        if (proof > rig.relief23.max_set)
          throw PlanError(field(s.id, "factor"), "the proof pressure " + mpa(proof) +
                                                     " is above relief valve 23's highest setting (" +
                                                     mpa(rig.relief23.max_set) + ")");
        if (proof > std::min(range_pn, range_pr))
          throw PlanError(field(s.id, "factor"),
                          "the proof pressure " + mpa(proof) + " is above the pressure sensors' range");
        if (s.alarm < proof * 1.02)
          throw PlanError(field(s.id, "limits.alarm_MPa"),
                          "must be above the proof pressure " + mpa(proof) + " (by 2 %)");
        break;
      }
      case StepId::internal_leakage:
        if (s.creep && (s.position <= 0.1 * rig.cylinder.stroke || s.position >= 0.9 * rig.cylinder.stroke))
          throw PlanError(field(s.id, "position_mm"), "must lie inside the middle 80 % of the stroke");
        if (s.creep && p.rated_pressure * rig.piston_area() / rig.load_area() > rig.relief25.max_set)
          throw PlanError("cylinder.rated_pressure_MPa",
                          "the load cylinder cannot hold the rated pressure (relief valve 25)");
        break;
      case StepId::load_efficiency:
        for (size_t i = 0; i < s.loads.size(); ++i) {
          if (s.loads[i] > rig.relief25.max_set)
            throw PlanError(field(s.id, "loads_MPa[" + std::to_string(i) + "]"),
                            "above relief valve 25's highest setting (" + mpa(rig.relief25.max_set) + ")");
          if (s.loads[i] * rig.load_area() / rig.piston_area() > p.rated_pressure)
            throw PlanError(field(s.id, "loads_MPa[" + std::to_string(i) + "]"),
                            "needs more than the rated pressure");
        }
        break;
      default:
        break;
    }
  }
}

}  // namespace hydrocast::accept
