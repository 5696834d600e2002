// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/modbus_map.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "numeric/text.hpp"

namespace hydrocast::io {

namespace shipped_maps {
const char* text(const std::string& name);  // modbus_maps_embedded.cpp (from resources/modbus)
}

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& origin, const std::string& field, const std::string& what) {
  throw std::runtime_error(origin + ": " + field + ": " + what);
}

uint32_t join32(const uint16_t* r, WordOrder o) {
  const uint32_t hi = o == WordOrder::big ? r[0] : r[1];
  const uint32_t lo = o == WordOrder::big ? r[1] : r[0];
  return (hi << 16) | lo;
}

struct UnitFactor {
  const char* unit;
  double factor;  // SI = value * factor (+ offset for temperatures)
  double offset;
};

const std::vector<UnitFactor>& units_for(Channel c) {
  static const std::vector<UnitFactor> pressure = {{"Pa", 1.0, 0},     {"kPa", 1e3, 0},
                                                   {"MPa", 1e6, 0},    {"bar", 1e5, 0},
                                                   {"mbar", 100.0, 0}, {"psi", 6894.757293168, 0}};
  static const std::vector<UnitFactor> flow = {
      {"m3/s", 1.0, 0}, {"L/min", 1.0 / 60000.0, 0}, {"mL/min", 1.0 / 6.0e7, 0}, {"L/s", 1e-3, 0}};
  static const std::vector<UnitFactor> temp = {{"degC", 1.0, 0}, {"K", 1.0, -273.15}};
  static const std::vector<UnitFactor> length = {{"m", 1.0, 0}, {"mm", 1e-3, 0}, {"um", 1e-6, 0}};
  switch (c) {
    case Channel::pn:
    case Channel::pr:
      return pressure;
    case Channel::qs:
      return flow;
    case Channel::temp:
      return temp;
    case Channel::x:
      break;
  }
  return length;
}

const UnitFactor* find_unit(Channel c, const std::string& unit) {
  for (const auto& u : units_for(c))
    if (unit == u.unit) return &u;
  return nullptr;
}

RegisterType parse_type(const std::string& origin, const std::string& f, const std::string& s) {
  if (s == "int16") return RegisterType::int16;
  if (s == "uint16") return RegisterType::uint16;
  if (s == "int32") return RegisterType::int32;
  if (s == "uint32") return RegisterType::uint32;
  if (s == "float32") return RegisterType::float32;
  fail(origin, f, "must be one of int16, uint16, int32, uint32, float32, not '" + s + "'");
}

WordOrder parse_order(const std::string& origin, const std::string& f, const std::string& s) {
  if (s == "big") return WordOrder::big;
  if (s == "little") return WordOrder::little;
  fail(origin, f, "must be big (high word first) or little (low word first), not '" + s + "'");
}

double number(const std::string& origin, const std::string& f, const json& v) {
  if (!v.is_number()) fail(origin, f, "must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(origin, f, "must be finite");
  return d;
}

RegisterField parse_field(const std::string& origin, const std::string& name, const json& j, WordOrder def) {
  if (!j.is_object()) fail(origin, name, "must be an object");
  static const std::vector<std::string> keys = {"table",  "address", "type", "word_order", "scale",
                                                "offset", "missing", "unit", "value"};
  for (const auto& [k, v] : j.items()) {
    (void)v;
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) fail(origin, name + "." + k, "unknown key");
  }
  RegisterField f;
  f.order = def;
  if (j.contains("table")) {
    const json& t = j["table"];
    if (!t.is_string() || (t != "input" && t != "holding"))
      fail(origin, name + ".table", "must be input (FC 04) or holding (FC 03)");
    f.table = t == "input" ? RegisterTable::input : RegisterTable::holding;
  }
  if (!j.contains("address")) fail(origin, name + ".address", "missing");
  const double a = number(origin, name + ".address", j["address"]);
  if (a < 0 || a > 65535 || a != std::floor(a))
    fail(origin, name + ".address", "must be an integer 0..65535");
  f.address = static_cast<uint16_t>(a);
  if (!j.contains("type")) fail(origin, name + ".type", "missing");
  if (!j["type"].is_string()) fail(origin, name + ".type", "must be a string");
  f.type = parse_type(origin, name + ".type", j["type"].get<std::string>());
  if (f.address + f.words() > 65536) fail(origin, name + ".address", "the value runs past register 65535");
  if (j.contains("word_order")) {
    if (!j["word_order"].is_string()) fail(origin, name + ".word_order", "must be a string");
    f.order = parse_order(origin, name + ".word_order", j["word_order"].get<std::string>());
  }
  if (j.contains("scale")) f.scale = number(origin, name + ".scale", j["scale"]);
  if (f.scale == 0) fail(origin, name + ".scale", "must not be 0");
  if (j.contains("offset")) f.offset = number(origin, name + ".offset", j["offset"]);
  if (j.contains("missing")) f.missing = number(origin, name + ".missing", j["missing"]);
  if (j.contains("unit")) {
    if (!j["unit"].is_string()) fail(origin, name + ".unit", "must be a string");
    f.unit = j["unit"].get<std::string>();
  }
  return f;
}

}  // namespace

double RegisterField::raw(const uint16_t* r) const {
  switch (type) {
    case RegisterType::int16:
      return static_cast<int16_t>(r[0]);
    case RegisterType::uint16:
      return r[0];
    case RegisterType::int32:
      return static_cast<int32_t>(join32(r, order));
    case RegisterType::uint32:
      return join32(r, order);
    case RegisterType::float32:
      return std::bit_cast<float>(join32(r, order));
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double RegisterField::engineering(const uint16_t* r) const {
  const double v = raw(r);
  if (!std::isfinite(v) || (missing && v == *missing)) return std::numeric_limits<double>::quiet_NaN();
  return v * scale + offset;
}

std::vector<uint16_t> encode_raw(RegisterType type, WordOrder order, double raw) {
  uint32_t bits = 0;
  switch (type) {
    case RegisterType::int16:
      if (!(raw >= -32768 && raw <= 32767)) throw std::out_of_range("int16 out of range");
      return {static_cast<uint16_t>(static_cast<int16_t>(std::lround(raw)))};
    case RegisterType::uint16:
      if (!(raw >= 0 && raw <= 65535)) throw std::out_of_range("uint16 out of range");
      return {static_cast<uint16_t>(std::lround(raw))};
    case RegisterType::int32:
      if (!(raw >= -2147483648.0 && raw <= 2147483647.0)) throw std::out_of_range("int32 out of range");
      bits = static_cast<uint32_t>(static_cast<int32_t>(std::llround(raw)));
      break;
    case RegisterType::uint32:
      if (!(raw >= 0 && raw <= 4294967295.0)) throw std::out_of_range("uint32 out of range");
      bits = static_cast<uint32_t>(std::llround(raw));
      break;
    case RegisterType::float32:
      bits = std::bit_cast<uint32_t>(static_cast<float>(raw));
      break;
  }
  const auto hi = static_cast<uint16_t>(bits >> 16), lo = static_cast<uint16_t>(bits & 0xFFFF);
  return order == WordOrder::big ? std::vector<uint16_t>{hi, lo} : std::vector<uint16_t>{lo, hi};
}

bool unit_known(Channel c, const std::string& unit) { return find_unit(c, unit) != nullptr; }

double to_si(Channel c, const std::string& unit, double value) {
  const UnitFactor* u = find_unit(c, unit);
  if (!u) throw std::invalid_argument("unknown unit '" + unit + "'");
  return value * u->factor + u->offset;
}

ModbusMap ModbusMap::parse(const std::string& text, const std::string& origin) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw std::runtime_error(origin + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) fail(origin, "(top level)", "must be an object");
  if (!j.contains("format") || j["format"] != "hydrocast-modbus-map")
    fail(origin, "format", "must be \"hydrocast-modbus-map\"");
  if (!j.contains("version") || j["version"] != 1) fail(origin, "version", "must be 1");
  static const std::vector<std::string> keys = {"format",   "version",  "name",    "line", "word_order",
                                                "identity", "epoch",    "counter", "time", "status",
                                                "channels", "commands", "notes"};
  for (const auto& [k, v] : j.items()) {
    (void)v;
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) fail(origin, k, "unknown key");
  }
  ModbusMap m;
  if (j.contains("name") && j["name"].is_string()) m.name = j["name"].get<std::string>();
  if (j.contains("line")) {
    const json& l = j["line"];
    if (!l.is_object()) fail(origin, "line", "must be an object");
    if (l.contains("slave_id")) {
      const double v = number(origin, "line.slave_id", l["slave_id"]);
      if (v < 1 || v > 247 || v != std::floor(v)) fail(origin, "line.slave_id", "must be 1..247");
      m.slave_id = static_cast<int>(v);
    }
    if (l.contains("baud")) {
      const double v = number(origin, "line.baud", l["baud"]);
      if (v < 300 || v > 4000000 || v != std::floor(v)) fail(origin, "line.baud", "must be 300..4000000");
      m.baud = static_cast<int32_t>(v);
    }
    if (l.contains("parity")) {
      const json& p = l["parity"];
      if (p == "none") {
        m.parity = 'N';
      } else if (p == "even") {
        m.parity = 'E';
      } else if (p == "odd") {
        m.parity = 'O';
      } else {
        fail(origin, "line.parity", "must be none, even or odd");
      }
    }
    if (l.contains("data_bits")) {
      const double v = number(origin, "line.data_bits", l["data_bits"]);
      if (v != 7 && v != 8) fail(origin, "line.data_bits", "must be 7 or 8");
      m.data_bits = static_cast<int>(v);
    }
    if (l.contains("stop_bits")) {
      const double v = number(origin, "line.stop_bits", l["stop_bits"]);
      if (v != 1 && v != 2) fail(origin, "line.stop_bits", "must be 1 or 2");
      m.stop_bits = static_cast<int>(v);
    }
  }
  WordOrder def = WordOrder::big;
  if (j.contains("word_order")) {
    if (!j["word_order"].is_string()) fail(origin, "word_order", "must be a string");
    def = parse_order(origin, "word_order", j["word_order"].get<std::string>());
  }
  for (const char* k : {"epoch", "counter", "time", "status"}) {
    if (!j.contains(k)) continue;
    RegisterField f = parse_field(origin, k, j[k], def);
    if (std::string(k) != "time" && f.type == RegisterType::float32)
      fail(origin, std::string(k) + ".type", "must be an integer type");
    (std::string(k) == "epoch"     ? m.epoch
     : std::string(k) == "counter" ? m.counter
     : std::string(k) == "time"    ? m.time
                                   : m.status) = f;
  }
  if (m.time && !m.time->unit.empty() && m.time->unit != "s")
    fail(origin, "time.unit", "must be s (give the scale to seconds)");
  if (j.contains("identity")) {
    RegisterField f = parse_field(origin, "identity", j["identity"], def);
    if (!j["identity"].contains("value")) fail(origin, "identity.value", "missing");
    m.identity = Identity{f, number(origin, "identity.value", j["identity"]["value"])};
  }
  if (!j.contains("channels") || !j["channels"].is_object()) fail(origin, "channels", "missing");
  static const char* names[] = {"pn", "pr", "qs", "temp", "x"};
  for (const auto& [k, v] : j["channels"].items()) {
    int i = 0;
    while (i < kChannelCount && k != names[i]) ++i;
    if (i == kChannelCount) fail(origin, "channels." + k, "unknown channel (pn, pr, qs, temp, x)");
    RegisterField f = parse_field(origin, "channels." + k, v, def);
    const auto c = static_cast<Channel>(i);
    if (f.unit.empty()) fail(origin, "channels." + k + ".unit", "missing");
    if (!unit_known(c, f.unit)) {
      std::string list;
      for (const auto& u : units_for(c)) list += (list.empty() ? "" : ", ") + std::string(u.unit);
      fail(origin, "channels." + k + ".unit", "'" + f.unit + "' is not one of " + list);
    }
    m.channels[static_cast<std::size_t>(i)] = f;
  }
  bool any = false;
  for (const auto& c : m.channels) any = any || c.has_value();
  if (!any) fail(origin, "channels", "names no channel");
  if (j.contains("commands")) {
    static const std::vector<std::string> cmds = {
        "heartbeat",        "valve7",        "valve17",      "relief25_kpa",
        "throttle9_ml_min", "valve8_ml_min", "heater",       "heater_setpoint_cdeg",
        "command",          "rate_hz",       "relief23_kpa", "shutoff26"};
    if (!j["commands"].is_object()) fail(origin, "commands", "must be an object");
    for (const auto& [k, v] : j["commands"].items()) {
      if (std::find(cmds.begin(), cmds.end(), k) == cmds.end())
        fail(origin, "commands." + k, "unknown command");
      const double a = number(origin, "commands." + k, v);
      if (a < 0 || a > 65535 || a != std::floor(a))
        fail(origin, "commands." + k, "must be a holding register address 0..65535");
      m.commands[k] = static_cast<uint16_t>(a);
    }
  }
  return m;
}

std::string ModbusMap::shipped(const std::string& name) {
  const char* t = shipped_maps::text(name);
  return t ? std::string(t) : std::string();
}

ModbusMap ModbusMap::load(const std::string& path_or_name) {
  const std::string s = shipped(path_or_name);
  if (!s.empty()) return parse(s, path_or_name + ".json (shipped)");
  const std::optional<std::string> text = read_whole_file(path_or_name);
  if (!text)
    throw std::runtime_error(
        path_or_name +
        ": cannot read the register map (a file, or hydrocast-rig / generic-daq / ethernet-io)");
  return parse(*text, path_or_name);
}

std::vector<ReadBlock> ModbusMap::plan() const {
  std::vector<const RegisterField*> fs;
  for (const auto& c : channels)
    if (c) fs.push_back(&*c);
  for (const auto* f : {&epoch, &counter, &time, &status})
    if (*f) fs.push_back(&**f);
  if (identity) fs.push_back(&identity->field);
  std::vector<ReadBlock> out;
  for (RegisterTable t : {RegisterTable::input, RegisterTable::holding}) {
    std::vector<std::pair<uint32_t, uint32_t>> spans;  // [begin, end)
    for (const auto* f : fs)
      if (f->table == t) spans.push_back({f->address, f->address + static_cast<uint32_t>(f->words())});
    std::sort(spans.begin(), spans.end());
    for (const auto& [b, e] : spans) {
      if (!out.empty() && out.back().table == t) {
        ReadBlock& last = out.back();
        const uint32_t lend = last.address + last.count;
        if (b <= lend + 16 && std::max(e, lend) - last.address <= 125) {
          last.count = static_cast<uint16_t>(std::max(e, lend) - last.address);
          continue;
        }
      }
      out.push_back({t, static_cast<uint16_t>(b), static_cast<uint16_t>(e - b)});
    }
  }
  return out;
}

}  // namespace hydrocast::io
