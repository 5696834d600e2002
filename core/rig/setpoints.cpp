// SPDX-License-Identifier: GPL-3.0-or-later
#include "rig/setpoints.hpp"

#include <algorithm>

#include "rig/campaign_runner.hpp"

namespace hydrocast::rig {

RigInputs inputs_for(const RigConfig& rig, const Setpoints& s, const RigInputs& base) {
  RigInputs u = base;
  u.valve7 = s.valve7;
  u.valve17 = s.valve17;
  u.relief25_set = s.relief25;
  u.relief23_set = s.relief23;
  u.valve8_flow = s.valve8;
  u.line_a_shut = s.line_a_shut;
  u.heater_on = s.heater_on;
  u.heater_set = s.heater_set;
  if (s.throttle9 <= 0.0) {
    u.throttle9_area = 0.0;
  } else if (s.throttle9 >= kThrottleOpen) {
    u.throttle9_area = rig.flow_control.throttle_max_area;
  } else {
    RigConfig c = rig;
    if (s.relief23 > 0.0) c.relief23.set_pressure = s.relief23;
    const double load = s.valve17 < 0 ? 0.0 : std::max(s.relief25, 1e5);
    u.throttle9_area = throttle_area_for(c, load, s.throttle9);
  }
  return u;
}

}  // namespace hydrocast::rig
