// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/setpoint_commands.hpp"

#include <algorithm>
#include <cmath>

namespace hydrocast::io {

namespace {

daq::ValvePosition position_of(int v) {
  return v > 0   ? daq::ValvePosition::extend
         : v < 0 ? daq::ValvePosition::retract
                 : daq::ValvePosition::centre;
}

int sign_of(daq::ValvePosition p) {
  return p == daq::ValvePosition::extend ? 1 : p == daq::ValvePosition::retract ? -1 : 0;
}

}  // namespace

int32_t wire_kpa(double pa) { return static_cast<int32_t>(std::lround(pa / 1000.0)); }
int32_t wire_ml_min(double m3s) { return static_cast<int32_t>(std::lround(m3s * 60e6)); }
int32_t wire_cdeg(double degc) { return static_cast<int32_t>(std::lround(degc * 100.0)); }

std::vector<daq::Frame> SetpointCommands::frames(const rig::Setpoints& s) {
  const bool all = !sent_any_;
  const bool optional_too = all && optional_ == Optional::first_too;
  const rig::Setpoints& o = last_;
  std::vector<daq::Frame> out;
  const auto valve = [&](uint8_t id, int now, int before, bool centring) {
    if ((all || now != before) && (now == 0) == centring)
      out.emplace_back(daq::SetDirectionalValve{0, id, position_of(now)});
  };
  valve(7, s.valve7, o.valve7, true);
  valve(17, s.valve17, o.valve17, true);
  if (all || wire_kpa(s.relief25) != wire_kpa(o.relief25))
    out.emplace_back(daq::SetRelief25{0, wire_kpa(s.relief25)});
  if (optional_too || wire_kpa(s.relief23) != wire_kpa(o.relief23))
    out.emplace_back(daq::SetRelief23{0, wire_kpa(s.relief23)});
  if (optional_too || s.line_a_shut != o.line_a_shut) out.emplace_back(daq::SetShutoff26{0, s.line_a_shut});
  const auto th9 = [](double q) { return wire_ml_min(std::min(q, rig::kThrottleOpen)); };
  if (all || th9(s.throttle9) != th9(o.throttle9)) out.emplace_back(daq::SetThrottle9{0, th9(s.throttle9)});
  if (all || wire_ml_min(s.valve8) != wire_ml_min(o.valve8))
    out.emplace_back(daq::SetValve8{0, wire_ml_min(s.valve8)});
  if (all || wire_cdeg(s.heater_set) != wire_cdeg(o.heater_set))
    out.emplace_back(daq::SetHeaterSetpoint{0, wire_cdeg(s.heater_set)});
  if (all || s.heater_on != o.heater_on) out.emplace_back(daq::SetHeater{0, s.heater_on});
  valve(17, s.valve17, o.valve17, false);
  valve(7, s.valve7, o.valve7, false);
  last_ = s;
  sent_any_ = true;
  return out;
}

void SetpointCommands::device_safe() {
  last_.valve7 = last_.valve17 = 0;
  last_.heater_on = false;
}

bool apply_command(const daq::Frame& f, rig::Setpoints& sp) {
  if (const auto* v = std::get_if<daq::SetDirectionalValve>(&f)) {
    if (v->valve != 7 && v->valve != 17) return false;
    (v->valve == 7 ? sp.valve7 : sp.valve17) = sign_of(v->position);
  } else if (const auto* r25 = std::get_if<daq::SetRelief25>(&f)) {
    sp.relief25 = r25->kpa * 1000.0;
  } else if (const auto* r23 = std::get_if<daq::SetRelief23>(&f)) {
    sp.relief23 = r23->kpa * 1000.0;
  } else if (const auto* sh = std::get_if<daq::SetShutoff26>(&f)) {
    sp.line_a_shut = sh->shut;
  } else if (const auto* t9 = std::get_if<daq::SetThrottle9>(&f)) {
    sp.throttle9 = t9->ml_min * 1e-3 / 60000.0;
  } else if (const auto* v8 = std::get_if<daq::SetValve8>(&f)) {
    sp.valve8 = v8->ml_min * 1e-3 / 60000.0;
  } else if (const auto* h = std::get_if<daq::SetHeater>(&f)) {
    sp.heater_on = h->on;
  } else if (const auto* hs = std::get_if<daq::SetHeaterSetpoint>(&f)) {
    sp.heater_set = hs->cdeg / 100.0;
  } else {
    return false;
  }
  return true;
}

}  // namespace hydrocast::io
