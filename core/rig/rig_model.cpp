// SPDX-License-Identifier: GPL-3.0-or-later
#include "rig/rig_model.hpp"

#include <algorithm>
#include <cmath>

#include "numeric/units.hpp"
#include "physics/flow_balance.hpp"
#include "physics/friction.hpp"
#include "physics/oil.hpp"
#include "physics/orifice.hpp"

namespace hydrocast::rig {

namespace {

constexpr double kDpTransition = 2e4;  // laminar/turbulent blend of orifices [Pa]

/// Smooth max(a, 0) with a rounding width w (softplus with unit slope).
double smooth_pos(double a, double w) { return 0.5 * (a + std::sqrt(a * a + w * w)); }
/// Smooth min(a, b).
double smooth_min(double a, double b, double w) {
  return 0.5 * (a + b - std::sqrt((a - b) * (a - b) + w * w));
}
double clamp01(double a) { return std::clamp(a, 0.0, 1.0); }

}  // namespace

const State& RigModel::scale() {
  static const State s = [] {
    State k{};
    k.fill(1.0);
    k[kX] = 1e-3;
    k[kPA] = k[kPB] = k[kPL] = k[kPS] = k[kPT] = kMPa;
    k[kW7] = k[kW17] = 100.0;
    return k;
  }();
  return s;
}

RigModel::RigModel(RigConfig config) : cfg_(std::move(config)) {
  s0_ = cfg_.piston_area();
  sa_ = cfg_.annulus_area();
  sl_ = cfg_.load_area();
  mu_ref_ = viscosity(cfg_.cylinder.k1_ref_temp, 0.0);
}

double RigModel::viscosity(double temp_c, double p) const {
  const auto& o = cfg_.oil;
  return physics::viscosity_combined(o.viscosity_40, o.air_fraction * 100.0, o.alpha, p, o.lambda, temp_c,
                                     40.0);
}

double RigModel::bulk_modulus(double p) const {
  const auto& o = cfg_.oil;
  // below -0.9 bar gauge the law is not defined (vapour); clamp
  return physics::bulk_modulus_entrained_air(std::max(p, -0.9e5), o.bulk_modulus, o.air_fraction,
                                             o.polytropic);
}

RigFlows RigModel::flows(const State& xs, const RigInputs& u) const {
  const auto& c = cfg_;
  const double x = xs[kX] * 1e-3, v = xs[kV];
  const double pa = xs[kPA] * kMPa, pb = xs[kPB] * kMPa, pl = xs[kPL] * kMPa, ps = xs[kPS] * kMPa,
               pt = xs[kPT] * kMPa;
  const double temp = xs[kT];
  const double rho = c.oil.density;
  RigFlows f;

  // valve 7: closed centre, four metering edges
  const auto& v7 = c.valve7;
  const double y7 = xs[kY7];
  const double a_pa = v7.max_area * std::max(y7, 0.0) + v7.leak_area;
  const double a_bt = a_pa;
  const double a_pb = v7.max_area * std::max(-y7, 0.0) + v7.leak_area;
  const double a_at = a_pb;

  // inlet line A: throttle 9 and pressure-compensated valve 8 in parallel, then valve 7 P->A
  const auto& fc = c.flow_control;
  const bool open_a = !u.line_a_shut;
  f.q_throttle9 = open_a && u.throttle9_area > 0.0
                      ? physics::orifice_flow(fc.cq, physics::series_area(u.throttle9_area, a_pa), ps - pa,
                                              rho, kDpTransition)
                      : 0.0;
  if (open_a && u.valve8_flow > 0.0) {
    const double cap = physics::orifice_flow(fc.cq, physics::series_area(fc.compensator_max_area, a_pa),
                                             ps - pa - fc.compensator_dp, rho, kDpTransition);
    const double w = 0.01 * u.valve8_flow;
    f.q_valve8 = smooth_min(u.valve8_flow, smooth_pos(cap, w), w);
  }
  // retraction: cap side to the return line through valve 8's check valve and valve 7 A->T
  const double q_at = open_a ? physics::orifice_flow(fc.cq, physics::series_area(fc.check_valve_area, a_at),
                                                     pa - pt, rho, kDpTransition)
                             : 0.0;
  f.q_inlet = f.q_throttle9 + f.q_valve8 - q_at;

  // rod side: B->T while extending, P->B while retracting
  const double q_bt = physics::orifice_flow(v7.cq, a_bt, pb - pt, rho, kDpTransition);
  const double q_pb = physics::orifice_flow(v7.cq, a_pb, ps - pb, rho, kDpTransition);
  f.q_rod_out = q_bt - q_pb;

  // leakage (eq. 13 with the viscosity of eq. 10 at the mean chamber pressure; eq. 15)
  const double pmean = 0.5 * (pa + pb);
  const double mu = viscosity(temp, pmean);
  f.k1 = c.cylinder.k1_ref * mu_ref_ / mu;
  f.eb_cap = bulk_modulus(pa);
  f.eb_rod = bulk_modulus(pb);
  f.q_internal = physics::internal_leakage_full(c.cylinder.k1_ref * mu_ref_, pa, pb, 1.0 / mu, f.eb_cap);
  f.q_external = physics::external_leakage(c.cylinder.k2, pb);

  // reliefs
  f.q_relief23 = xs[kZ23] * c.relief23.rated_flow * std::max(ps, 0.0) / relief23_set(u);
  f.q_relief25 = xs[kZ25] * c.relief25.rated_flow * std::max(pl, 0.0) / std::max(u.relief25_set, 1e4);

  f.v_cap = c.cylinder.dead_volume_cap + s0_ * std::max(x, 0.0);
  f.v_rod = c.cylinder.dead_volume_rod + sa_ * std::max(c.cylinder.stroke - x, 0.0);

  physics::StribeckParams fr = c.friction;
  fr.viscous *= mu / c.oil.viscosity_40;
  f.friction = physics::stribeck_friction(fr, v);
  f.load_force = pl * sl_ + u.load_force;
  f.heat_in = f.q_relief23 * ps + (f.q_throttle9 + f.q_valve8) * std::max(ps - pa, 0.0) +
              f.q_relief25 * std::max(pl, 0.0) + std::abs(q_bt * (pb - pt)) + std::abs(q_at * (pa - pt)) +
              std::abs(q_pb * (ps - pb));
  return f;
}

void RigModel::derivatives(const State& xs, const RigInputs& u, State& d) const {
  const auto& c = cfg_;
  const RigFlows f = flows(xs, u);
  const double x = xs[kX] * 1e-3, v = xs[kV];
  const double pl = xs[kPL] * kMPa, ps = xs[kPS] * kMPa, pt = xs[kPT] * kMPa;
  const double pa = xs[kPA] * kMPa, pb = xs[kPB] * kMPa;
  const double temp = xs[kT];
  const double rho = c.oil.density;

  // mechanics of the coupled pistons
  double f_stop = 0.0;
  if (x < 0.0) {
    f_stop = -c.end_stops.stiffness * x - c.end_stops.damping * v;
  } else if (x > c.cylinder.stroke) {
    f_stop = -c.end_stops.stiffness * (x - c.cylinder.stroke) - c.end_stops.damping * v;
  }
  const double force = pa * s0_ - pb * sa_ - f.load_force - f.friction + f_stop;
  d[kX] = v / 1e-3;
  d[kV] = force / c.cylinder.moving_mass;

  // oil temperature: heater thermostat, cooler, losses, hydraulic dissipation
  const auto& th = c.thermal;
  double p_heat = 0.0, p_cool = 0.0;
  if (u.heater_on) {
    p_heat = std::clamp(th.controller_gain * (u.heater_set - temp), 0.0, th.heater_power);
    p_cool = std::clamp(th.controller_gain * (temp - u.heater_set - 0.05), 0.0,
                        th.cooler_conductance * std::max(temp - th.ambient, 0.0));
  }
  const double dT =
      (p_heat - p_cool + f.heat_in - th.loss_conductance * (temp - th.ambient)) / th.heat_capacity;
  d[kT] = dT;
  const double alpha_v = c.oil.thermal_expansion;

  // chamber pressures (eq. 16 with thermal expansion of the trapped oil, eq. 5-6)
  d[kPA] = f.eb_cap / f.v_cap * (f.q_inlet - f.q_internal - s0_ * v + alpha_v * f.v_cap * dT) / kMPa;
  d[kPB] = f.eb_rod / f.v_rod *
           (f.q_internal - f.q_external + sa_ * v - f.q_rod_out + alpha_v * f.v_rod * dT) / kMPa;

  // load cylinder 16 (cap side; its rod side vents to tank)
  const auto& v17 = c.valve17;
  const double y17 = xs[kY17];
  const double a17_pa = v17.max_area * std::max(y17, 0.0) + v17.leak_area;
  const double a17_at = v17.max_area * std::max(-y17, 0.0) + v17.leak_area;
  const double q17_in = physics::orifice_flow(v17.cq, a17_pa, ps - pl, rho, kDpTransition);
  const double q17_out = physics::orifice_flow(v17.cq, a17_at, pl, rho, kDpTransition);
  const double v_load = c.load_cylinder.dead_volume + sl_ * std::max(c.load_cylinder.stroke - x, 0.0);
  const double eb_l = bulk_modulus(pl);
  d[kPL] = eb_l / v_load * (q17_in - q17_out - f.q_relief25 + sl_ * v + alpha_v * v_load * dT) / kMPa;

  // supply node: pump, its leakage, relief 23, consumers
  const double q_pump = c.pump.flow * u.pump_factor - c.pump.leakage * std::max(ps, 0.0);
  const double a_pb = c.valve7.max_area * std::max(-xs[kY7], 0.0) + c.valve7.leak_area;
  const double q_p_to_b = physics::orifice_flow(c.valve7.cq, a_pb, ps - pb, rho, kDpTransition);
  const double eb_s = bulk_modulus(ps);
  d[kPS] = eb_s / c.pump.supply_volume *
           (q_pump - f.q_relief23 - f.q_throttle9 - f.q_valve8 - q_p_to_b - q17_in +
            alpha_v * c.pump.supply_volume * dT) /
           kMPa;

  // return line node: rod flow B->T and cap flow A->T in, out through check valve + filter to tank
  const double q_bt = f.q_rod_out + q_p_to_b;
  const double q_at = f.q_throttle9 + f.q_valve8 - f.q_inlet;
  const double over = smooth_pos(pt - c.return_line.back_pressure, 2e3);
  const double q_tank = over / c.return_line.resistance + 1e-11 * pt;  // small bleed keeps it defined at rest
  const double v_ret = 5e-5;
  d[kPT] = bulk_modulus(pt) / v_ret * (q_bt + q_at - q_tank) / kMPa;

  // valve spools: second order, omega and zeta from the rig file, commanded position u
  auto spool = [](const ValveConfig& vc, double y, double w_scaled, int cmd, double& dy, double& dw) {
    const double w = w_scaled * 100.0;
    const double om = vc.natural_frequency;
    dy = w;
    dw = (om * om * (static_cast<double>(cmd) - y) - 2.0 * vc.damping * om * w) / 100.0;
  };
  spool(c.valve7, xs[kY7], xs[kW7], u.valve7, d[kY7], d[kW7]);
  spool(c.valve17, xs[kY17], xs[kW17], u.valve17, d[kY17], d[kW17]);

  // relief valves: first-order opening toward the linear characteristic
  const double set23 = relief23_set(u);
  d[kZ23] =
      (clamp01((ps - set23) / (c.relief23.override_frac * set23)) - xs[kZ23]) / c.relief23.time_constant;
  d[kZ25] = (clamp01((pl - u.relief25_set) / (c.relief25.override_frac * u.relief25_set)) - xs[kZ25]) /
            c.relief25.time_constant;
}

double RigModel::relief23_set(const RigInputs& u) const {
  return u.relief23_set > 0.0 ? std::max(u.relief23_set, 1e4) : cfg_.relief23.set_pressure;
}

TrueSignals RigModel::true_signals(const State& x, const RigInputs& u) const {
  TrueSignals t;
  t.pn = x[kPA] * kMPa;
  t.pr = x[kPB] * kMPa;
  t.qa = flows(x, u).q_inlet;
  t.temp = x[kT];
  t.x = x[kX] * 1e-3;
  t.v = x[kV];
  return t;
}

State RigModel::rest_state(double temp_c, double load_pa) const {
  State s{};
  s[kX] = 0.0;
  s[kV] = 0.0;
  s[kPA] = cfg_.return_line.back_pressure / kMPa;
  s[kPB] = cfg_.return_line.back_pressure / kMPa;
  s[kPL] = load_pa / kMPa;
  s[kPS] = cfg_.relief23.set_pressure / kMPa;
  s[kPT] = cfg_.return_line.back_pressure / kMPa;
  s[kT] = temp_c;
  return s;
}

}  // namespace hydrocast::rig
