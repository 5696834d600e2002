// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/text_profile.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "numeric/text.hpp"

namespace hydrocast::io {

namespace {

using json = nlohmann::json;

/// The units each channel accepts and their factor to SI.
const std::map<std::string, std::map<std::string, double>>& units() {
  static const std::map<std::string, std::map<std::string, double>> u = {
      {"t", {{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}}},
      {"seq", {{"", 1.0}}},
      {"pn", {{"Pa", 1.0}, {"kPa", 1e3}, {"MPa", 1e6}, {"bar", 1e5}, {"psi", 6894.757293168}}},
      {"pr", {{"Pa", 1.0}, {"kPa", 1e3}, {"MPa", 1e6}, {"bar", 1e5}, {"psi", 6894.757293168}}},
      {"qs", {{"L/min", 1.0 / 60000.0}, {"mL/min", 1.0 / 60e6}, {"m3/s", 1.0}}},
      {"temp", {{"degC", 1.0}}},
      {"x", {{"m", 1.0}, {"mm", 1e-3}, {"um", 1e-6}}},
      {"skip", {{"", 1.0}}},
  };
  return u;
}

std::string list_of(const std::map<std::string, double>& m) {
  std::string s;
  for (const auto& [k, v] : m) {
    (void)v;
    if (!s.empty()) s += ", ";
    s += k.empty() ? "(none)" : k;
  }
  return s;
}

char one_char(const json& j, const char* key, char def) {
  if (!j.contains(key)) return def;
  if (!j.at(key).is_string()) throw TextProfileError(std::string(key) + ": not a string");
  const std::string s = j.at(key).get<std::string>();
  if (s == "\\t" || s == "tab") return '\t';
  if (s.size() != 1) throw TextProfileError(std::string(key) + ": one character, not '" + s + "'");
  return s[0];
}

bool number(std::string_view f, char decimal, double& out) {
  std::string buf;  // a copy only for a decimal comma
  if (decimal == ',') {
    buf.assign(f);
    for (char& c : buf)
      if (c == ',') c = '.';
    f = buf;
  }
  const char* b = f.data();
  const char* e = f.data() + f.size();
  if (b != e && *b == '+') ++b;
  const auto r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e && std::isfinite(out);
}

}  // namespace

int TextProfile::column_of(std::string_view channel) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i].channel == channel) return static_cast<int>(i);
  return -1;
}

TextProfile parse_text_profile(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw TextProfileError(std::string("not JSON: ") + e.what());
  }
  try {
    if (!j.is_object()) throw TextProfileError("not a JSON object");
    if (j.value("format", std::string()) != "hydrocast-text-profile")
      throw TextProfileError("format: must be \"hydrocast-text-profile\"");
    TextProfile p;
    p.name = j.value("name", std::string());
    p.delimiter = one_char(j, "delimiter", ',');
    p.decimal = one_char(j, "decimal", '.');
    if (p.decimal != '.' && p.decimal != ',') throw TextProfileError("decimal: '.' or ','");
    if (p.decimal == p.delimiter) throw TextProfileError("decimal: the same as the delimiter");
    p.prefix = j.value("prefix", std::string());
    p.baud = j.value("baud", 115200);
    if (p.baud <= 0) throw TextProfileError("baud: must be positive");
    if (!j.contains("columns") || !j.at("columns").is_array() || j.at("columns").empty())
      throw TextProfileError("columns: missing (a list of {channel, unit, scale, offset})");
    std::size_t k = 0;
    for (const json& c : j.at("columns")) {
      const std::string where = "columns[" + std::to_string(k++) + "]";
      TextColumn col;
      if (c.is_string()) {
        col.channel = c.get<std::string>();
      } else if (c.is_object()) {
        col.channel = c.value("channel", std::string());
        col.unit = c.value("unit", std::string());
        col.scale = c.value("scale", 1.0);
        col.offset = c.value("offset", 0.0);
      } else {
        throw TextProfileError(where + ": a channel name or an object");
      }
      const auto u = units().find(col.channel);
      if (u == units().end())
        throw TextProfileError(where + ".channel: '" + col.channel +
                               "' is not one of t, seq, pn, pr, qs, temp, x, skip");
      if (col.unit.empty() && u->second.size() == 1) col.unit = u->second.begin()->first;
      const auto f = u->second.find(col.unit);
      if (f == u->second.end())
        throw TextProfileError(where + ".unit: '" + col.unit + "' for " + col.channel + " (one of " +
                               list_of(u->second) + ")");
      if (!std::isfinite(col.scale) || col.scale == 0.0 || !std::isfinite(col.offset))
        throw TextProfileError(where + ": scale must be finite and not 0, offset finite");
      col.to_si = f->second;
      if (col.channel != "skip" && p.column_of(col.channel) >= 0)
        throw TextProfileError(where + ".channel: " + col.channel + " twice");
      p.columns.push_back(col);
    }
    if (p.column_of("x") < 0)
      throw TextProfileError("columns: no x (the displacement is what HydroCast predicts)");
    return p;
  } catch (const json::exception& e) {
    throw TextProfileError(std::string("a value of the wrong type: ") + e.what());
  }
}

TextProfile load_text_profile(const std::string& path) {
  const std::optional<std::string> text = read_whole_file(path);
  if (!text) throw TextProfileError("cannot read " + path);
  try {
    return parse_text_profile(*text);
  } catch (const TextProfileError& e) {
    throw TextProfileError(path + ": " + e.what());
  }
}

std::string text_profile_to_json(const TextProfile& p) {
  json cols = json::array();
  for (const auto& c : p.columns) {
    json o = {{"channel", c.channel}};
    if (!c.unit.empty()) o["unit"] = c.unit;
    if (c.scale != 1.0) o["scale"] = c.scale;
    if (c.offset != 0.0) o["offset"] = c.offset;
    cols.push_back(o);
  }
  json j = {{"format", "hydrocast-text-profile"},
            {"name", p.name},
            {"delimiter", p.delimiter == '\t' ? std::string("\\t") : std::string(1, p.delimiter)},
            {"decimal", std::string(1, p.decimal)},
            {"baud", p.baud},
            {"columns", cols}};
  if (!p.prefix.empty()) j["prefix"] = p.prefix;
  return j.dump(2);
}

TextLine parse_text_line(const TextProfile& p, std::string_view line) {
  TextLine out;
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r' || line.back() == ' '))
    line.remove_suffix(1);
  while (!line.empty() && line.front() == ' ' && p.delimiter != ' ') line.remove_prefix(1);
  if (line.empty()) return out;
  if (!p.prefix.empty()) {
    if (line.substr(0, p.prefix.size()) != p.prefix) return out;  // a line of another kind
    line.remove_prefix(p.prefix.size());
  }
  std::vector<std::string_view> fields;
  if (p.delimiter == ' ') {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      const std::size_t b = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
      if (i > b) fields.push_back(line.substr(b, i - b));
    }
  } else {
    std::size_t b = 0;
    for (std::size_t i = 0; i <= line.size(); ++i)
      if (i == line.size() || line[i] == p.delimiter) {
        std::string_view f = line.substr(b, i - b);
        while (!f.empty() && f.front() == ' ') f.remove_prefix(1);
        while (!f.empty() && f.back() == ' ') f.remove_suffix(1);
        fields.push_back(f);
        b = i + 1;
      }
  }
  out.kind = TextLine::Kind::malformed;
  if (fields.size() != p.columns.size()) {
    out.reason =
        std::to_string(fields.size()) + " fields, the profile has " + std::to_string(p.columns.size());
    return out;
  }
  Sample& s = out.sample;
  s.t = kNaN;  // the readings start NaN: a channel the profile lacks stays missing
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const TextColumn& c = p.columns[i];
    if (c.channel == "skip") continue;
    double raw = 0;
    if (!number(fields[i], p.decimal, raw)) {
      out.reason = "field " + std::to_string(i + 1) + " '" + std::string(fields[i].substr(0, 24)) +
                   "' is not a number";
      return out;
    }
    const double v = (raw * c.scale + c.offset) * c.to_si;
    if (c.channel == "t") {
      s.t = v;
    } else if (c.channel == "seq") {
      if (raw < 0 || raw > 4294967295.0 || raw != std::floor(raw)) {
        out.reason = "field " + std::to_string(i + 1) + ": a sequence number is a whole number ≥ 0";
        return out;
      }
      s.seq = static_cast<uint32_t>(raw);
      out.has_seq = true;
    } else if (c.channel == "pn") {
      s.measured.pn = v;
    } else if (c.channel == "pr") {
      s.measured.pr = v;
    } else if (c.channel == "qs") {
      s.measured.qs = v;
    } else if (c.channel == "temp") {
      s.measured.temp = v;
    } else if (c.channel == "x") {
      s.measured.x = v;
    }
  }
  s.truth = s.measured;
  out.kind = TextLine::Kind::sample;
  return out;
}

}  // namespace hydrocast::io
