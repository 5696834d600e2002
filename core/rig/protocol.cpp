// SPDX-License-Identifier: GPL-3.0-or-later
#include "rig/protocol.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include "numeric/text.hpp"
#include "numeric/units.hpp"

namespace hydrocast::rig {

using nlohmann::json;

namespace {

double get_num(const json& o, const std::string& sec, const std::string& key, double lo, double hi) {
  const std::string p = sec.empty() ? key : sec + "." + key;
  auto it = o.find(key);
  if (it == o.end()) throw ProtocolError(p, "missing");
  if (!it->is_number()) throw ProtocolError(p, "expected a number");
  const double v = it->get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream s;
    s << "value " << v << " outside " << lo << " .. " << hi;
    throw ProtocolError(p, s.str());
  }
  return v;
}

const json& get_obj(const json& o, const std::string& key) {
  auto it = o.find(key);
  if (it == o.end()) throw ProtocolError(key, "missing section");
  if (!it->is_object()) throw ProtocolError(key, "expected an object");
  return *it;
}

std::vector<double> get_list(const json& o, const std::string& sec, const std::string& key, double lo,
                             double hi) {
  const std::string p = sec + "." + key;
  auto it = o.find(key);
  if (it == o.end()) throw ProtocolError(p, "missing");
  if (!it->is_array() || it->empty()) throw ProtocolError(p, "expected a non-empty array of numbers");
  std::vector<double> v;
  for (size_t i = 0; i < it->size(); ++i) {
    const auto& e = (*it)[i];
    const std::string pi = p + "[" + std::to_string(i) + "]";
    if (!e.is_number()) throw ProtocolError(pi, "expected a number");
    const double d = e.get<double>();
    if (!std::isfinite(d) || d < lo || d > hi) throw ProtocolError(pi, "value outside the admissible range");
    v.push_back(d);
  }
  return v;
}
/// A [lo, hi] pair in a unit: "key": [lo, hi] with lo <= hi inside [min, max].
ScenarioMix::Range get_range(const json& o, const std::string& sec, const std::string& key, double to_si,
                             double min, double max) {
  const std::string p = sec + "." + key;
  auto it = o.find(key);
  if (it == o.end()) throw ProtocolError(p, "missing");
  if (!it->is_array() || it->size() != 2 || !(*it)[0].is_number() || !(*it)[1].is_number())
    throw ProtocolError(p, "expected [low, high]");
  const double lo = (*it)[0].get<double>(), hi = (*it)[1].get<double>();
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo < min || hi > max) {
    std::ostringstream s;
    s << "values outside " << min << " .. " << max;
    throw ProtocolError(p, s.str());
  }
  if (lo > hi) throw ProtocolError(p, "low above high");
  return {lo * to_si, hi * to_si};
}

ScenarioMix parse_scenarios(const json& o) {
  const std::string sec = "scenarios";
  ScenarioMix m;
  auto wi = o.find("weights");
  if (wi == o.end() || !wi->is_object())
    throw ProtocolError(sec + ".weights", "expected an object of scenario weights");
  const json& w = *wi;
  m.weights.assign(kScenarioCount, 0.0);
  double total = 0.0;
  for (auto it = w.begin(); it != w.end(); ++it) {
    const std::string p = sec + ".weights." + it.key();
    ScenarioKind k;
    try {
      k = scenario_from_string(it.key());
    } catch (const std::invalid_argument& e) {
      throw ProtocolError(p, e.what());
    }
    if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < 0.0)
      throw ProtocolError(p, "expected a weight >= 0");
    m.weights[static_cast<size_t>(k)] = it->get<double>();
    total += it->get<double>();
  }
  if (!(total > 0.0)) throw ProtocolError(sec + ".weights", "at least one weight must be above 0");
  auto it = o.find("load_path");
  if (it == o.end() || !it->is_string())
    throw ProtocolError(sec + ".load_path", "expected \"relief25\" or \"force\"");
  try {
    m.path = load_path_from_string(it->get<std::string>());
  } catch (const std::invalid_argument& e) {
    throw ProtocolError(sec + ".load_path", e.what());
  }
  m.onset = get_range(o, sec, "onset_mm", 1e-3, 0.0, 10000.0);
  const auto lim = get_range(o, sec, "load_limits_MPa", kMPa, 0.0, 100.0);
  m.min_load = lim.lo;
  m.max_load = lim.hi;
  auto sub = [&](const char* name) -> const json& {
    auto s = o.find(name);
    if (s == o.end()) throw ProtocolError(sec + "." + name, "missing section");
    if (!s->is_object()) throw ProtocolError(sec + "." + name, "expected an object");
    return *s;
  };
  const std::string st = sec + ".load_step", rp = sec + ".load_ramp", sn = sec + ".load_sinusoid",
                    rn = sec + ".load_random", fs = sec + ".flow_step";
  m.step_size = get_range(sub("load_step"), st, "size_MPa", kMPa, 0.001, 100.0);
  m.step_rise = get_range(sub("load_step"), st, "rise_ms", 1e-3, 0.1, 10000.0);
  m.ramp_rate = get_range(sub("load_ramp"), rp, "rate_MPa_s", kMPa, 0.001, 10000.0);
  m.ramp_change = get_range(sub("load_ramp"), rp, "change_MPa", kMPa, 0.001, 100.0);
  m.sine_amplitude = get_range(sub("load_sinusoid"), sn, "amplitude_MPa", kMPa, 0.0, 100.0);
  m.sine_frequency = get_range(sub("load_sinusoid"), sn, "frequency_Hz", 1.0, 0.01, 500.0);
  m.random_rms = get_range(sub("load_random"), rn, "rms_pct", 0.01, 0.0, 50.0);
  m.random_band = get_range(sub("load_random"), rn, "band_Hz", 1.0, 0.01, 500.0);
  m.flow_change = get_range(sub("flow_step"), fs, "change_pct", 0.01, 0.0, 90.0);
  m.flow_rise = get_range(sub("flow_step"), fs, "rise_ms", 1e-3, 0.1, 10000.0);
  return m;
}

json scenarios_to_json(const ScenarioMix& m) {
  json w = json::object();
  for (int i = 0; i < kScenarioCount; ++i)
    w[std::string(to_string(static_cast<ScenarioKind>(i)))] = m.weights[static_cast<size_t>(i)];
  auto r = [](const ScenarioMix::Range& x, double to_si) {
    return json::array({std::round(x.lo / to_si * 1e9) / 1e9, std::round(x.hi / to_si * 1e9) / 1e9});
  };
  return {{"weights", w},
          {"load_path", std::string(to_string(m.path))},
          {"onset_mm", r(m.onset, 1e-3)},
          {"load_limits_MPa", r({m.min_load, m.max_load}, kMPa)},
          {"load_step", {{"size_MPa", r(m.step_size, kMPa)}, {"rise_ms", r(m.step_rise, 1e-3)}}},
          {"load_ramp", {{"rate_MPa_s", r(m.ramp_rate, kMPa)}, {"change_MPa", r(m.ramp_change, kMPa)}}},
          {"load_sinusoid",
           {{"amplitude_MPa", r(m.sine_amplitude, kMPa)}, {"frequency_Hz", r(m.sine_frequency, 1.0)}}},
          {"load_random", {{"rms_pct", r(m.random_rms, 0.01)}, {"band_Hz", r(m.random_band, 1.0)}}},
          {"flow_step", {{"change_pct", r(m.flow_change, 0.01)}, {"rise_ms", r(m.flow_rise, 1e-3)}}}};
}
}  // namespace

std::vector<Condition> Protocol::matrix() const {
  std::vector<Condition> m;
  int idx = 0;
  for (double t : temperatures)
    for (const auto& f : flows)
      for (double l : loads) {
        Condition c;
        c.index = idx++;
        c.load_pa = l;
        c.flow_m3s = f.flow;
        c.temp_c = t;
        c.valve8_only = f.valve8_only;
        m.push_back(c);
      }
  return m;
}

Protocol paper_protocol() {
  Protocol p;
  p.id = "paper";
  p.name = "Cai et al. 2025, section 3.1: load pressure, flow and temperature steps";
  const char* steps[] = {
      "Check components and connectors, open valves 8 and 9, cylinder 12 retracted.",
      "Release both relief valves, start pump 3, set relief valves 23 and 25 to 12 MPa, extend and retract "
      "both "
      "cylinders several times to fill them.",
      "Power the sensors, connect the DAQ, set relief valve 23 to 12 MPa, check every sensor answers.",
      "Set relief valve 25 to the load pressure; extend load cylinder 16 until it meets rod 12.",
      "Extend cylinder 12 through valve 7 with the inlet flow set (throttle 9); record pressure, flow, "
      "temperature "
      "and displacement.",
      "When cylinder 12 stops, retract it quickly through the check valve of speed-control valve 8.",
      "Raise relief valve 25 by one step, repeat steps 4-6, keep the flow with the speed-control valve.",
      "Repeat, raising the load pressure each time, fine-tuning the flow.",
      "Same temperature and flow, rising load pressure in 0.5 MPa steps up to 10 MPa.",
      "Lower the flow by 1 L/min (throttle 9) and repeat; below 3 L/min close 9 and use valve 8 alone. Then "
      "heat "
      "the oil by 1 degC and repeat everything, up to 53 degC."};
  for (int i = 0; i < 10; ++i) p.steps.push_back({i + 1, steps[i]});
  for (int i = 0; i < 18; ++i) p.loads.push_back((1.5 + 0.5 * i) * kMPa);
  for (double f : {6.0, 5.0, 4.0, 3.0}) p.flows.push_back({f * kLmin, false});
  p.flows.push_back({2.0 * kLmin, true});
  for (int t = 24; t <= 53; ++t) p.temperatures.push_back(t);
  return p;
}

Protocol parse_protocol_json(std::string_view text) {
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers like 1e400
    throw ProtocolError("", std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object()) throw ProtocolError("", "the protocol file must be a JSON object");
  if (!root.contains("format") || root["format"] != "hydrocast-protocol")
    throw ProtocolError("format", "must be \"hydrocast-protocol\"");
  if (root.value("kind", std::string()) == "acceptance")
    throw ProtocolError("kind",
                        "this is an acceptance-test plan, not an experiment protocol (docs/acceptance.md)");
  if (!root.contains("version") || root["version"] != 1)
    throw ProtocolError("version", "unsupported (expected 1)");
  Protocol p;
  p.id = root.value("id", "");
  if (p.id.empty()) throw ProtocolError("id", "missing or empty");
  p.name = root.value("name", "");
  if (!root.contains("steps") || !root["steps"].is_array()) throw ProtocolError("steps", "expected an array");
  for (size_t i = 0; i < root["steps"].size(); ++i) {
    const auto& s = root["steps"][i];
    const std::string pi = "steps[" + std::to_string(i) + "]";
    if (!s.is_object() || !s.contains("text") || !s["text"].is_string() || !s.contains("step") ||
        !s["step"].is_number_integer())
      throw ProtocolError(pi, "expected {\"step\": N, \"text\": \"...\"}");
    p.steps.push_back({s["step"].get<int>(), s["text"].get<std::string>()});
  }
  const json& m = get_obj(root, "matrix");
  for (double v : get_list(m, "matrix", "load_MPa", 0.01, 100.0)) p.loads.push_back(v * kMPa);
  for (double v : get_list(m, "matrix", "temperature_C", -20.0, 120.0)) p.temperatures.push_back(v);
  auto fl = m.find("flows");
  if (fl == m.end() || !fl->is_array() || fl->empty())
    throw ProtocolError("matrix.flows", "expected a non-empty array");
  for (size_t i = 0; i < fl->size(); ++i) {
    const auto& f = (*fl)[i];
    const std::string pi = "matrix.flows[" + std::to_string(i) + "]";
    if (!f.is_object()) throw ProtocolError(pi, "expected {\"flow_Lmin\": F, \"valve8_only\": B}");
    FlowSetting s;
    s.flow = get_num(f, pi, "flow_Lmin", 0.01, 1000.0) * kLmin;
    auto v8 = f.find("valve8_only");
    if (v8 == f.end() || !v8->is_boolean())
      throw ProtocolError(pi + ".valve8_only", "expected true or false");
    s.valve8_only = v8->get<bool>();
    p.flows.push_back(s);
  }
  const json& r = get_obj(root, "recording");
  p.sample_rate = get_num(r, "recording", "sample_rate_Hz", 1.0, 20000.0);
  p.record_from = get_num(r, "recording", "record_from_mm", -1000.0, 10000.0) * 1e-3;
  p.record_to = get_num(r, "recording", "record_to_mm", -1000.0, 10000.0) * 1e-3;
  if (p.record_to <= p.record_from)
    throw ProtocolError("recording.record_to_mm", "must be above record_from_mm");
  p.rest_time = get_num(r, "recording", "rest_s", 0.0, 600.0);
  p.temp_tolerance = get_num(r, "recording", "temperature_tolerance_C", 0.01, 10.0);
  p.stroke_timeout = get_num(r, "recording", "stroke_timeout_s", 1.0, 3600.0);
  if (auto ws = r.find("whole_stroke"); ws != r.end()) {
    if (!ws->is_boolean()) throw ProtocolError("recording.whole_stroke", "expected true or false");
    p.whole_stroke = ws->get<bool>();
    if (p.whole_stroke) {
      p.close_at = get_num(r, "recording", "close_at_mm", 1.0, 10000.0) * 1e-3;
      p.pre_command = get_num(r, "recording", "pre_command_s", 0.0, 60.0);
    }
  }
  if (auto sc = root.find("scenarios"); sc != root.end()) {
    if (!sc->is_object()) throw ProtocolError("scenarios", "expected an object");
    p.scenarios = parse_scenarios(*sc);
  }
  const json& v = get_obj(root, "validation");
  p.validation.max_flow_cv = get_num(v, "validation", "max_flow_cv", 0.0, 10.0);
  p.validation.max_flow_error = get_num(v, "validation", "max_flow_error", 0.0, 10.0);
  p.validation.max_temp_range = get_num(v, "validation", "max_temperature_range_C", 0.0, 100.0);
  p.validation.max_missing = get_num(v, "validation", "max_missing_fraction", 0.0, 1.0);
  p.validation.min_samples = static_cast<int>(get_num(v, "validation", "min_samples", 1.0, 1e7));
  return p;
}

Protocol load_protocol_file(const std::string& path) {
  const std::optional<std::string> text = read_whole_file(path);
  if (!text) throw ProtocolError("", "cannot open protocol file '" + path + "'");
  try {
    return parse_protocol_json(*text);
  } catch (const ProtocolError& e) {
    throw ProtocolError(e.field, "protocol file '" + path + "': " + e.what());
  }
}

std::string protocol_to_json(const Protocol& p) {
  json root;
  root["format"] = "hydrocast-protocol";
  root["version"] = 1;
  root["id"] = p.id;
  root["name"] = p.name;
  root["steps"] = json::array();
  for (const auto& s : p.steps) root["steps"].push_back({{"step", s.number}, {"text", s.text}});
  json m;
  m["load_MPa"] = json::array();
  for (double l : p.loads) m["load_MPa"].push_back(std::round(l / kMPa * 1e6) / 1e6);
  m["flows"] = json::array();
  for (const auto& f : p.flows)
    m["flows"].push_back(
        {{"flow_Lmin", std::round(f.flow / kLmin * 1e6) / 1e6}, {"valve8_only", f.valve8_only}});
  m["temperature_C"] = p.temperatures;
  root["matrix"] = m;
  root["recording"] = {{"sample_rate_Hz", p.sample_rate},
                       {"record_from_mm", p.record_from * 1e3},
                       {"record_to_mm", p.record_to * 1e3},
                       {"rest_s", p.rest_time},
                       {"temperature_tolerance_C", p.temp_tolerance},
                       {"stroke_timeout_s", p.stroke_timeout}};
  if (p.whole_stroke) {
    root["recording"]["whole_stroke"] = true;
    root["recording"]["close_at_mm"] = p.close_at * 1e3;
    root["recording"]["pre_command_s"] = p.pre_command;
  }
  if (p.scenarios) root["scenarios"] = scenarios_to_json(*p.scenarios);
  root["validation"] = {{"max_flow_cv", p.validation.max_flow_cv},
                        {"max_flow_error", p.validation.max_flow_error},
                        {"max_temperature_range_C", p.validation.max_temp_range},
                        {"max_missing_fraction", p.validation.max_missing},
                        {"min_samples", p.validation.min_samples}};
  return root.dump(2) + "\n";
}

}  // namespace hydrocast::rig
