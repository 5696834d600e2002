// SPDX-License-Identifier: GPL-3.0-or-later
#include "rig/simulated_rig.hpp"

namespace hydrocast::rig {

namespace {
Reading truth_reading(const TrueSignals& t) {
  Reading r;
  r.pn = t.pn;
  r.pr = t.pr;
  r.qs = t.qa;
  r.temp = t.temp;
  r.x = t.x;
  return r;
}

RigInputs rest_inputs(double temp_c, double load_pa) {
  RigInputs u;
  u.heater_set = temp_c;
  u.relief25_set = load_pa;
  return u;
}
}  // namespace

SimulatedRig::SimulatedRig(const RigConfig& rig, uint64_t seed, double temp_c, double load_pa, double t0)
    : sim_(rig, RigModel(rig).rest_state(temp_c, load_pa), rest_inputs(temp_c, load_pa), t0),
      sensors_(rig, seed) {
  sensors_.settle(sim_.model().true_signals(sim_.state(), sim_.inputs()));
}

Sample SimulatedRig::next_sample(double dt) {
  sim_.advance(sim_.time() + dt);
  const TrueSignals t = sim_.model().true_signals(sim_.state(), sim_.effective_inputs(sim_.time()));
  Sample s;
  s.t = sim_.time();
  s.truth = truth_reading(t);
  s.measured = sensors_.sample(dt, t);
  return s;
}

}  // namespace hydrocast::rig
