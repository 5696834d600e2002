// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/calibration.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace hydrocast::io {

ChannelCalibration ChannelCalibration::from_4_20mA(double lo_si, double hi_si) {
  // value = lo + (mA - 4) / 16 * (hi - lo) = (mA - zero) * span
  const double span = (hi_si - lo_si) / 16.0;
  if (span == 0.0) throw std::invalid_argument("4-20 mA scaling needs lo != hi");
  return {4.0 - lo_si / span, span};
}

bool Calibration::identity() const {
  for (const auto& c : channel)
    if (!(c == ChannelCalibration{})) return false;
  return pn_tare == 0.0 && pr_tare == 0.0;
}

void Calibration::apply(Sample& s) const {
  for (int i = 0; i < kChannelCount; ++i) {
    const auto ch = static_cast<Channel>(i);
    const auto& c = channel[static_cast<std::size_t>(i)];
    s.measured[ch] = (s.measured[ch] - c.zero) * c.span;
  }
  s.measured.pn -= pn_tare;
  s.measured.pr -= pr_tare;
}

void Calibration::tare(const Reading& at_rest) {
  pn_tare = pr_tare = 0.0;
  Sample s;
  s.measured = at_rest;
  apply(s);
  pn_tare = s.measured.pn;
  pr_tare = s.measured.pr;
}

std::string Calibration::to_json() const {
  nlohmann::json j;
  j["version"] = 1;
  auto& ch = j["channels"];
  for (int i = 0; i < kChannelCount; ++i)
    ch.push_back({{"zero", channel[static_cast<std::size_t>(i)].zero},
                  {"span", channel[static_cast<std::size_t>(i)].span}});
  j["pn_tare_pa"] = pn_tare;
  j["pr_tare_pa"] = pr_tare;
  return j.dump();
}

Calibration Calibration::parse(const std::string& text) {
  Calibration c;
  try {
    const auto j = nlohmann::json::parse(text);
    const auto& ch = j.at("channels");
    if (!ch.is_array() || ch.size() != static_cast<std::size_t>(kChannelCount))
      throw std::invalid_argument("calibration: 'channels' must list 5 channels");
    for (std::size_t i = 0; i < ch.size(); ++i) {
      c.channel[i].zero = ch[i].at("zero").get<double>();
      c.channel[i].span = ch[i].at("span").get<double>();
    }
    c.pn_tare = j.value("pn_tare_pa", 0.0);
    c.pr_tare = j.value("pr_tare_pa", 0.0);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("calibration: ") + e.what());
  }
  return c;
}

std::vector<SensorInfo> Calibration::annotate(std::vector<SensorInfo> sensors) const {
  for (auto& s : sensors) {
    const auto i = static_cast<std::size_t>(s.channel);
    if (i < channel.size()) {
      s.zero = channel[i].zero;
      s.span = channel[i].span;
    }
  }
  return sensors;
}

}  // namespace hydrocast::io
