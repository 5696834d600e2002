// SPDX-License-Identifier: GPL-3.0-or-later
#include "rig/disturbance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "common/enum_names.hpp"
#include "numeric/text.hpp"
#include "rig/random.hpp"

namespace hydrocast::rig {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kRandomComponents = 32;
constexpr double kFadeIn = 0.05;  // s, raised-cosine fade-in of the oscillating loads

constexpr EnumNames<ScenarioKind, kScenarioCount> kScenarioNames{
    {{{ScenarioKind::steady, "steady"},
      {ScenarioKind::load_step_up, "load_step_up"},
      {ScenarioKind::load_step_down, "load_step_down"},
      {ScenarioKind::load_ramp, "load_ramp"},
      {ScenarioKind::load_sinusoid, "load_sinusoid"},
      {ScenarioKind::load_random, "load_random"},
      {ScenarioKind::flow_step, "flow_step"}}}};

/// Raised-cosine rise from 0 to 1 over [0, width].
double rise(double tau, double width) {
  if (tau <= 0.0) return 0.0;
  if (tau >= width || width <= 0.0) return 1.0;
  return 0.5 * (1.0 - std::cos(kPi * tau / width));
}

}  // namespace

std::string_view to_string(ScenarioKind k) { return kScenarioNames.name(k); }

ScenarioKind scenario_from_string(std::string_view s) {
  return kScenarioNames.parse<std::invalid_argument>(s, "scenario");
}

namespace {
constexpr EnumNames<LoadPath, 2> kLoadPathNames{
    {{{LoadPath::relief25, "relief25"}, {LoadPath::force, "force"}}}};
}  // namespace

std::string_view to_string(LoadPath p) { return kLoadPathNames.name(p); }

LoadPath load_path_from_string(std::string_view s) {
  return kLoadPathNames.parse<std::invalid_argument>(s, "load path");
}

double Disturbance::settle_time() const {
  switch (kind) {
    case Kind::load_step:
    case Kind::flow_step:
      return rise_time;
    case Kind::load_ramp:
      return rate > 0.0 ? std::abs(size) / rate : 0.0;
    case Kind::load_sinusoid:
    case Kind::load_random:
      return kInf;
  }
  return 0.0;
}

double Disturbance::value(double tau) const {
  if (tau <= 0.0) return 0.0;
  switch (kind) {
    case Kind::load_step:
    case Kind::flow_step:
      return size * rise(tau, rise_time);
    case Kind::load_ramp: {
      const double mag = std::min(rate * tau, std::abs(size));
      return size < 0.0 ? -mag : mag;
    }
    case Kind::load_sinusoid:
      return rise(tau, kFadeIn) * amplitude * std::sin(2.0 * kPi * frequency * tau);
    case Kind::load_random: {
      // A stationary process with a flat spectrum over the band: the sum of N
      // cosines of random frequency and phase, each of amplitude rms * sqrt(2 / N),
      // has the stated RMS.
      const size_t n = std::min(freq.size(), phase.size());
      if (n == 0) return 0.0;
      const double a = rms * std::sqrt(2.0 / static_cast<double>(n));
      double v = 0.0;
      for (size_t k = 0; k < n; ++k) v += std::cos(2.0 * kPi * freq[k] * tau + phase[k]);
      return rise(tau, kFadeIn) * a * v;
    }
  }
  return 0.0;
}

void Disturbance::draw_components() {
  Random r(seed ^ 0x52414E444C4F4144ull);
  freq.resize(kRandomComponents);
  phase.resize(kRandomComponents);
  for (int k = 0; k < kRandomComponents; ++k) {
    freq[static_cast<size_t>(k)] = r.uniform(band_lo, band_hi);
    phase[static_cast<size_t>(k)] = r.uniform(0.0, 2.0 * kPi);
  }
}

double Disturbance::max_step() const {
  switch (kind) {
    case Kind::load_step:
    case Kind::flow_step:
      return std::clamp(rise_time / 4.0, 1e-4, 0.05);
    case Kind::load_ramp:
      return 0.05;  // piecewise linear: the error control finds the kinks
    case Kind::load_sinusoid:
      return std::clamp(1.0 / (20.0 * frequency), 1e-4, 0.05);
    case Kind::load_random:
      return std::clamp(1.0 / (20.0 * band_hi), 1e-4, 0.05);
  }
  return 0.05;
}

std::string Disturbance::describe() const {
  std::string where =
      std::isfinite(at_position) ? format_printf(" at %.1f mm", at_position * 1e3) : " at the command";
  const std::string via =
      path == LoadPath::force ? " (external force on load cylinder 16)" : " (relief valve 25 setting)";
  switch (kind) {
    case Kind::load_step:
      return format_printf("load step %+.3f MPa, rise %.1f ms", size / 1e6, rise_time * 1e3) + where + via;
    case Kind::load_ramp:
      return format_printf("load ramp %+.3f MPa at %.1f MPa/s", size / 1e6, rate / 1e6) + where + via;
    case Kind::load_sinusoid:
      return format_printf("load sinusoid %.3f MPa amplitude at %.2f Hz", amplitude / 1e6, frequency) +
             where + via;
    case Kind::load_random:
      return format_printf("random load %.3f MPa RMS over %.1f-%.1f Hz", rms / 1e6, band_lo, band_hi) +
             where + via;
    case Kind::flow_step:
      return format_printf("flow step %+.3f L/min, rise %.1f ms", size * 6e4, rise_time * 1e3) + where;
  }
  return {};
}

RigInputs DisturbanceSchedule::apply(double t, const RigInputs& base, double load_area) const {
  RigInputs u = base;
  for (const Active& a : active_) {
    const double v = a.d.value(t - a.onset);
    if (v == 0.0) continue;
    if (a.d.is_load()) {
      if (a.d.path == LoadPath::force) {
        u.load_force += v * load_area;
      } else {
        u.relief25_set = std::max(u.relief25_set + v, 0.05e6);
      }
    } else if (a.on_valve8) {
      u.valve8_flow = std::max(u.valve8_flow + v, 0.0);
    } else {
      u.throttle9_area = std::max(u.throttle9_area + v * a.throttle_area_per_flow, 0.0);
    }
  }
  return u;
}

double DisturbanceSchedule::max_step() const {
  double h = 0.05;
  for (const Active& a : active_) h = std::min(h, a.d.max_step());
  return h;
}

Scenario draw_scenario(const ScenarioMix& mix, const Condition& c, uint64_t seed) {
  Random r(seed ^ 0x5343454E4152494Full);
  const double load = c.load_pa;
  const double up_room = mix.max_load - load, down_room = load - mix.min_load;
  const double smallest = mix.step_size.lo;
  std::vector<double> w = mix.weights;
  w.resize(kScenarioCount, 0.0);
  auto kind_at = [](int i) { return static_cast<ScenarioKind>(i); };
  for (int i = 0; i < kScenarioCount; ++i) {
    const ScenarioKind k = kind_at(i);
    if (k == ScenarioKind::load_step_up && up_room < smallest) w[i] = 0.0;
    if (k == ScenarioKind::load_step_down && down_room < smallest) w[i] = 0.0;
    if (k == ScenarioKind::load_ramp && std::max(up_room, down_room) < mix.ramp_change.lo) w[i] = 0.0;
  }
  double total = 0.0;
  for (double x : w) total += std::max(x, 0.0);
  Scenario s;
  if (!(total > 0.0)) return s;
  double pick = r.uniform(0.0, total);
  int chosen = kScenarioCount - 1;
  for (int i = 0; i < kScenarioCount; ++i) {
    pick -= std::max(w[i], 0.0);
    if (pick < 0.0) {
      chosen = i;
      break;
    }
  }
  while (w[chosen] <= 0.0) chosen = (chosen + 1) % kScenarioCount;  // round-off at the end of the draw
  s.kind = kind_at(chosen);
  if (s.kind == ScenarioKind::steady) return s;

  s.disturbances = draw_disturbance(mix, c, s.kind, r.next());
  return s;
}

std::vector<Disturbance> draw_disturbance(const ScenarioMix& mix, const Condition& c, ScenarioKind kind,
                                          uint64_t seed) {
  if (kind == ScenarioKind::steady) return {};
  Random r(seed ^ 0x44495354555242ull);
  const double load = c.load_pa;
  const double up_room = mix.max_load - load, down_room = load - mix.min_load;
  auto draw = [&](const ScenarioMix::Range& rg) { return r.uniform(rg.lo, rg.hi); };
  Disturbance d;
  d.path = mix.path;
  d.at_position = draw(mix.onset);
  switch (kind) {
    case ScenarioKind::load_step_up:
      d.kind = Disturbance::Kind::load_step;
      d.size = std::min(draw(mix.step_size), up_room);
      d.rise_time = draw(mix.step_rise);
      break;
    case ScenarioKind::load_step_down:
      d.kind = Disturbance::Kind::load_step;
      d.size = -std::min(draw(mix.step_size), down_room);
      d.rise_time = draw(mix.step_rise);
      break;
    case ScenarioKind::load_ramp: {
      d.kind = Disturbance::Kind::load_ramp;
      d.rate = draw(mix.ramp_rate);
      const double change = draw(mix.ramp_change);
      // up where there is room for it (the draw's sign otherwise)
      bool up = r.uniform() < 0.5;
      if (up && up_room < mix.ramp_change.lo) up = false;
      if (!up && down_room < mix.ramp_change.lo) up = true;
      d.size = up ? std::min(change, up_room) : -std::min(change, down_room);
      break;
    }
    case ScenarioKind::load_sinusoid:
      d.kind = Disturbance::Kind::load_sinusoid;
      d.amplitude = std::min(draw(mix.sine_amplitude), std::min(up_room, down_room) * 0.9);
      d.amplitude = std::max(d.amplitude, 0.0);
      d.frequency = draw(mix.sine_frequency);
      break;
    case ScenarioKind::load_random:
      d.kind = Disturbance::Kind::load_random;
      d.rms = draw(mix.random_rms) * load;
      d.band_lo = mix.random_band.lo;
      d.band_hi = mix.random_band.hi;
      d.seed = r.next();
      d.draw_components();
      break;
    case ScenarioKind::flow_step: {
      d.kind = Disturbance::Kind::flow_step;
      const double frac = draw(mix.flow_change);
      d.size = (r.uniform() < 0.5 ? -frac : frac) * c.flow_m3s;
      d.rise_time = draw(mix.flow_rise);
      break;
    }
    case ScenarioKind::steady:
      break;
  }
  return {d};
}

}  // namespace hydrocast::rig
