// SPDX-License-Identifier: GPL-3.0-or-later
#include "rig/campaign_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "data/phases.hpp"
#include "data/stroke_detector.hpp"
#include "numeric/text.hpp"
#include "numeric/units.hpp"
#include "physics/orifice.hpp"
#include "rig/random.hpp"

namespace hydrocast::rig {

namespace {

Event make_event(double t, const std::string& kind, const std::string& msg, double ambient) {
  Event e;
  e.device_time = t;
  e.wall_time = simulated_wall_time(t);
  e.kind = kind;
  e.message = msg;
  e.ambient_c = ambient;
  return e;
}

bool all_finite(const Reading& r) {
  return std::isfinite(r.pn) && std::isfinite(r.pr) && std::isfinite(r.qs) && std::isfinite(r.temp) &&
         std::isfinite(r.x);
}

/// Samples that judge the flow: the steady ones before the first disturbance
/// (all steady ones when there are too few), or the middle 80 % when the
/// stroke has no phases.
std::vector<size_t> flow_judged_samples(const std::vector<Sample>& smp, bool by_phase) {
  std::vector<size_t> idx;
  if (!by_phase) {
    for (size_t i = smp.size() / 10; i < smp.size() - smp.size() / 10; ++i) idx.push_back(i);
    return idx;
  }
  for (size_t i = 0; i < smp.size(); ++i) {
    if (smp[i].phase == Phase::disturbed) break;
    if (smp[i].phase == Phase::steady) idx.push_back(i);
  }
  if (idx.size() >= 10) return idx;
  idx.clear();
  for (size_t i = 0; i < smp.size(); ++i) {
    if (smp[i].phase == Phase::steady) idx.push_back(i);
  }
  return idx;
}

}  // namespace

std::string simulated_wall_time(double device_time) {
  const long long base = 8 * 3600;  // 08:00:00 of day 0
  long long s = base + static_cast<long long>(std::floor(device_time));
  const int ms = static_cast<int>(std::floor((device_time - std::floor(device_time)) * 1000.0));
  const long long day = s / 86400;
  s %= 86400;
  char b[64];
  std::snprintf(b, sizeof b, "2026-01-%02lldT%02lld:%02lld:%02lld.%03dZ", 5 + day, s / 3600, (s / 60) % 60,
                s % 60, ms);
  return b;
}

double throttle_area_for(const RigConfig& rig, double load_pa, double flow) {
  const double s0 = rig.piston_area(), sa = rig.annulus_area(), sl = rig.load_area();
  const double v = flow / s0;
  const double pr = rig.return_line.back_pressure + 0.08e6 * (flow / (6 * kLmin));
  const double p_load =
      load_pa * (1.0 + rig.relief25.override_frac * std::min(1.0, sl * v / rig.relief25.rated_flow));
  const double pa = (p_load * sl + pr * sa + rig.friction.coulomb + rig.friction.viscous * v) / s0;
  const double q_relief = std::max(rig.pump.flow - flow, 0.0);
  const double ps =
      rig.relief23.set_pressure * (1.0 + rig.relief23.override_frac * q_relief / rig.relief23.rated_flow);
  const double dp = std::max(ps - pa, 0.2e6);
  const double a_eff = physics::orifice_area_for_flow(rig.flow_control.cq, flow, dp, rig.oil.density);
  const double a7 = rig.valve7.max_area;
  if (a_eff >= 0.999 * a7) return rig.flow_control.throttle_max_area;
  return std::min(a_eff * a7 / std::sqrt(a7 * a7 - a_eff * a_eff), rig.flow_control.throttle_max_area);
}

std::string validate_stroke(const Stroke& s, const Protocol& p) {
  const auto& v = p.validation;
  const auto& smp = s.samples;
  if (static_cast<int>(smp.size()) < v.min_samples)
    return "too few samples (" + std::to_string(smp.size()) + " < " + std::to_string(v.min_samples) + ")";
  size_t missing = 0;
  for (const auto& x : smp) missing += all_finite(x.measured) ? 0 : 1;
  if (static_cast<double>(missing) > v.max_missing * static_cast<double>(smp.size()))
    return "missing values in " + std::to_string(missing) + " of " + std::to_string(smp.size()) + " samples";
  // complete: covers the recording window
  double xmin = 1e9, xmax = -1e9, tmin = 1e9, tmax = -1e9;
  for (const auto& x : smp) {
    if (std::isfinite(x.measured.x)) {
      xmin = std::min(xmin, x.measured.x);
      xmax = std::max(xmax, x.measured.x);
    }
    if (std::isfinite(x.measured.temp)) {
      tmin = std::min(tmin, x.measured.temp);
      tmax = std::max(tmax, x.measured.temp);
    }
  }
  const double res = 0.5e-3;
  if (xmin > p.record_from + res || xmax < p.record_to - res)
    return "incomplete stroke (did not cover the window)";
  if (tmax - tmin > v.max_temp_range)
    return "temperature not stable (" + format_printf("%.2f", tmax - tmin) + " degC)";
  // flow over the middle 80 %, or over the steady samples of a disturbed or whole stroke
  double sum = 0, sum2 = 0;
  int n = 0;
  for (size_t i : flow_judged_samples(smp, p.whole_stroke || p.scenarios.has_value())) {
    const double q = smp[i].measured.qs;
    if (!std::isfinite(q)) continue;
    sum += q;
    sum2 += q * q;
    ++n;
  }
  if (n < 2) return "no flow readings";
  const double mean = sum / n, sd = std::sqrt(std::max(sum2 / n - mean * mean, 0.0));
  if (mean <= 0.0 || sd / mean > v.max_flow_cv)
    return "flow not stable (CV " + format_printf("%.3f", sd / std::max(mean, 1e-12)) + ")";
  if (std::abs(mean - s.condition.flow_m3s) > v.max_flow_error * s.condition.flow_m3s)
    return "flow off set point (" + format_printf("%.2f", mean / kLmin) + " L/min)";
  return {};
}

RigInputs retract_and_set_flow(SimulatedRig& rig, const Condition& c, double dt, std::vector<Event>* events) {
  const double amb = rig.model().config().thermal.ambient;
  RigInputs u = rig.inputs();
  // steps 4 and 6: relief valve 25 to the load, load cylinder 16 up against rod 12, cylinder 12 retracted
  u.relief25_set = c.load_pa;
  u.valve17 = 1;
  u.valve7 = -1;
  u.heater_on = true;
  u.heater_set = c.temp_c;
  rig.command(u);
  if (events)
    events->push_back(make_event(rig.time(), "setpoint",
                                 "relief valve 25 set to " + format_printf("%.1f MPa", c.load_pa / kMPa),
                                 amb));
  const double t_ret = rig.time();
  double still_since = -1;
  while (rig.time() - t_ret < 20.0) {
    const Sample s = rig.next_sample(dt);
    if (std::isfinite(s.measured.x) && s.measured.x < 0.5e-3 && std::abs(rig.state()[kV]) < 1e-3) {
      if (still_since < 0) still_since = s.t;
      if (s.t - still_since > 0.3) break;
    } else {
      still_since = -1;
    }
  }
  // valves centred, flow set
  u.valve17 = 0;
  u.valve7 = 0;
  if (c.valve8_only) {
    u.throttle9_area = 0.0;
    u.valve8_flow = c.flow_m3s;
  } else {
    u.throttle9_area = throttle_area_for(rig.model().config(), c.load_pa, c.flow_m3s);
    u.valve8_flow = 0.0;
  }
  rig.command(u);
  if (events)
    events->push_back(make_event(rig.time(), "setpoint",
                                 std::string(c.valve8_only ? "speed-control valve 8" : "throttle valve 9") +
                                     " set to " + format_printf("%.1f L/min", c.flow_m3s / kLmin),
                                 amb));
  return u;
}

uint64_t scenario_seed(uint64_t campaign_seed, int condition_index) {
  uint64_t s =
      campaign_seed * 0xA24BAED4963EE407ull + static_cast<uint64_t>(condition_index) * 0x9FB21C651E98DF25ull;
  return splitmix64(s);
}

/// Starts a disturbance at the current time: the schedule grows by one and the solver restarts.
void start_disturbance(SimulatedRig& rig, const Condition& c, const Disturbance& d,
                       DisturbanceSchedule& sched) {
  DisturbanceSchedule::Active a;
  a.d = d;
  a.onset = rig.time();
  if (d.kind == Disturbance::Kind::flow_step) {
    a.on_valve8 = c.valve8_only;
    if (!c.valve8_only && d.size != 0.0) {
      const auto& cfg = rig.model().config();
      const double a0 = throttle_area_for(cfg, c.load_pa, c.flow_m3s);
      const double a1 = throttle_area_for(cfg, c.load_pa, c.flow_m3s + d.size);
      a.throttle_area_per_flow = (a1 - a0) / d.size;
    }
  }
  sched.add(a);
  rig.simulator().set_disturbances(sched);
}

std::vector<Disturbance> start_due_disturbances(SimulatedRig& rig, const Condition& c,
                                                std::vector<Disturbance>& pending, DisturbanceSchedule& sched,
                                                const Sample& s) {
  std::vector<Disturbance> started;
  for (auto it = pending.begin(); it != pending.end();) {
    if (std::isnan(it->at_position) || (std::isfinite(s.measured.x) && s.measured.x >= it->at_position)) {
      start_disturbance(rig, c, *it, sched);
      started.push_back(*it);
      it = pending.erase(it);
    } else {
      ++it;
    }
  }
  return started;
}

std::vector<Sample> recording_window(const std::vector<Sample>& rec, const Protocol& p) {
  size_t first = rec.size(), last = 0;
  for (size_t i = 0; i < rec.size(); ++i) {
    const double x = rec[i].measured.x;
    if (!std::isfinite(x)) continue;
    if (first == rec.size() && x >= p.record_from) first = i;
    if (x <= p.record_to) last = i;
  }
  if (first >= rec.size() || last < first) return {};
  return {rec.begin() + static_cast<long>(first), rec.begin() + static_cast<long>(last) + 1};
}

RecordedStroke run_stroke(SimulatedRig& rig, const Condition& c, const Protocol& p,
                          const Scenario* scenario) {
  RecordedStroke out;
  out.stroke.condition = c;
  if (scenario) out.stroke.scenario = std::string(to_string(scenario->kind));
  const double dt = 1.0 / p.sample_rate;
  const double amb = rig.model().config().thermal.ambient;
  auto& ev = out.events;

  retract_and_set_flow(rig, c, dt, &ev);
  RigInputs u = rig.inputs();
  // the one rule of the wizard and the acquisition too, fed from the rest on (its rest position)
  StrokeDetector detector;
  auto rest_sample = [&] {
    const Sample s = rig.next_sample(dt);
    detector.feed(s);
    return s;
  };
  const double t_rest = rig.time();
  double last_temp = c.temp_c;
  while (rig.time() - t_rest < p.rest_time) last_temp = rest_sample().measured.temp;
  // the operator waits for the oil temperature to come back to its set point
  const double t_wait = rig.time();
  while (std::isfinite(last_temp) && std::abs(last_temp - c.temp_c) > p.temp_tolerance &&
         rig.time() - t_wait < 300.0)
    last_temp = rest_sample().measured.temp;

  // whole strokes: the rest before the command is recorded too (the predictor's history at the command)
  std::vector<Sample> rec;
  rec.reserve(static_cast<size_t>((20.0 + p.pre_command) * p.sample_rate));
  if (p.whole_stroke) {
    const int n_pre = static_cast<int>(std::lround(p.pre_command * p.sample_rate));
    for (int k = 0; k < n_pre; ++k) rec.push_back(rest_sample());
  }

  // step 5: extend cylinder 12, record
  u.valve7 = 1;
  rig.command(u);
  const double t_command = rig.time();
  ev.push_back(make_event(rig.time(), "command", "directional valve 7 to extend", amb));
  if (scenario) ev.push_back(make_event(rig.time(), "info", "scenario " + out.stroke.scenario, amb));
  std::vector<Disturbance> pending = scenario ? scenario->disturbances : std::vector<Disturbance>{};
  DisturbanceSchedule sched;
  PhaseMarks marks;
  marks.t_command = t_command;
  detector.expect_motion();
  bool moving = false, closed = false;
  while (rig.time() - t_command < p.stroke_timeout) {
    Sample s = rig.next_sample(dt);
    rec.push_back(s);
    for (const Disturbance& d : start_due_disturbances(rig, c, pending, sched, s)) {
      marks.disturbances.push_back({s.t, s.t + d.settle_time()});
      ev.push_back(make_event(s.t, "disturbance", d.describe(), amb));
    }
    if (p.whole_stroke && !closed && std::isfinite(s.measured.x) && s.measured.x >= p.close_at) {
      u.valve7 = 0;
      rig.command(u);
      closed = true;
      marks.t_close = s.t;
      ev.push_back(make_event(s.t, "command", "directional valve 7 to centre", amb));
    }
    const StrokeDetector::Step step = detector.feed(s);
    if (step == StrokeDetector::Step::started) moving = true;
    // a whole stroke ends at rest after the close command (a stall before it is not its end)
    if (step == StrokeDetector::Step::finished && (closed || !p.whole_stroke)) break;
  }
  if (!closed) {
    u.valve7 = 0;
    rig.command(u);
    ev.push_back(make_event(rig.time(), "command", "directional valve 7 to centre", amb));
  }
  if (!sched.empty()) {
    rig.simulator().set_disturbances({});
    ev.push_back(make_event(rig.time(), "disturbance", "disturbances end with the stroke", amb));
  }
  label_phases(rec, marks);

  if (p.whole_stroke) {
    out.stroke.samples = std::move(rec);
  } else {
    out.stroke.samples = recording_window(rec, p);
  }
  const std::string why = !moving ? std::string("no motion detected") : validate_stroke(out.stroke, p);
  out.stroke.status = why.empty() ? StrokeStatus::complete : StrokeStatus::rejected;
  out.stroke.reason = why;
  ev.push_back(make_event(rig.time(), "info",
                          "stroke " + std::to_string(c.index) + " " +
                              std::string(to_string(out.stroke.status)) + (why.empty() ? "" : ": " + why),
                          amb));
  return out;
}

namespace {

struct Block {
  double temp = 0;
  std::vector<Condition> conds;
  std::vector<RecordedStroke> result;
  double simulated = 0;
  long long steps = 0;
  bool done = false;
};

void run_block(const RigConfig& rig, const Protocol& p, uint64_t seed, uint64_t campaign_seed, Block& b,
               double start_temp, const std::atomic<bool>& cancel) {
  SimulatedRig sim(rig, seed, start_temp, b.conds.front().load_pa);
  const double dt = 1.0 / p.sample_rate;
  const double amb = rig.thermal.ambient;
  RigInputs u = sim.inputs();
  u.heater_on = true;
  u.heater_set = b.temp;
  sim.command(u);
  RecordedStroke heat;
  heat.events.push_back(
      make_event(sim.time(), "setpoint", "heater set to " + format_printf("%.1f degC", b.temp), amb));
  // heat (cylinders at rest) until the Pt100 reads the set point for 5 s
  double ok_since = -1;
  while (sim.time() < 3600.0) {
    const Sample s = sim.next_sample(dt * 10);
    if (std::isfinite(s.measured.temp) && std::abs(s.measured.temp - b.temp) < p.temp_tolerance) {
      if (ok_since < 0) ok_since = s.t;
      if (s.t - ok_since > 5.0) break;
    } else {
      ok_since = -1;
    }
  }
  bool first = true;
  for (const auto& c : b.conds) {
    if (cancel.load()) break;
    std::optional<Scenario> sc;
    if (p.scenarios) sc = draw_scenario(*p.scenarios, c, scenario_seed(campaign_seed, c.index));
    RecordedStroke r = run_stroke(sim, c, p, sc ? &*sc : nullptr);
    if (first) {
      r.events.insert(r.events.begin(), heat.events.begin(), heat.events.end());
      first = false;
    }
    b.result.push_back(std::move(r));
  }
  b.simulated = sim.time();
  b.steps = static_cast<long long>(sim.simulator().steps());
}

}  // namespace

RunStats run_campaign(const RigConfig& rig, const Protocol& p, const RunOptions& opt,
                      const std::function<void(RecordedStroke&&)>& sink) {
  const auto wall0 = std::chrono::steady_clock::now();
  std::vector<Condition> m = p.matrix();
  if (opt.max_strokes >= 0 && static_cast<size_t>(opt.max_strokes) < m.size())
    m.resize(static_cast<size_t>(opt.max_strokes));
  // blocks of consecutive conditions with the same temperature
  std::vector<Block> blocks;
  for (const auto& c : m) {
    if (blocks.empty() || blocks.back().temp != c.temp_c) {
      blocks.emplace_back();
      blocks.back().temp = c.temp_c;
    }
    blocks.back().conds.push_back(c);
  }
  int threads =
      opt.threads > 0 ? opt.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min<int>(threads, static_cast<int>(blocks.size()));
  std::mutex mu;
  std::condition_variable cv;
  std::atomic<size_t> next{0};
  std::atomic<bool> cancel{false};
  std::vector<std::thread> pool;
  for (int w = 0; w < threads; ++w) {
    pool.emplace_back([&] {
      while (true) {
        const size_t i = next.fetch_add(1);
        if (i >= blocks.size() || cancel.load()) break;
        const double start_temp = i == 0 ? blocks[i].temp - 1.0 : blocks[i - 1].temp;
        const uint64_t seed =
            opt.seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(i) * 0xD1B54A32D192ED03ull;
        run_block(rig, p, seed, opt.seed, blocks[i], start_temp, cancel);
        std::lock_guard<std::mutex> lk(mu);
        blocks[i].done = true;
        cv.notify_all();
      }
    });
  }
  RunStats st;
  const int total = static_cast<int>(m.size());
  int done_strokes = 0;
  double t_offset = 0.0;
  for (auto& b : blocks) {
    {
      std::unique_lock<std::mutex> lk(mu);
      cv.wait(lk, [&] {
        return b.done || (cancel.load() && next.load() > static_cast<size_t>(&b - blocks.data()));
      });
      if (!b.done) break;
    }
    for (auto& r : b.result) {
      // one campaign clock: blocks follow one another in device time
      for (auto& s : r.stroke.samples) s.t += t_offset;
      for (auto& e : r.events) {
        e.device_time += t_offset;
        e.wall_time = simulated_wall_time(e.device_time);
      }
      ++st.strokes;
      if (r.stroke.status == StrokeStatus::complete) ++st.complete;
      if (r.stroke.status == StrokeStatus::rejected) ++st.rejected;
      if (r.stroke.status == StrokeStatus::aborted) ++st.aborted;
      st.samples += static_cast<long long>(r.stroke.samples.size());
      if (!r.stroke.scenario.empty()) ++st.scenarios[r.stroke.scenario];
      sink(std::move(r));
      ++done_strokes;
      if (opt.progress && !opt.progress(done_strokes, total)) cancel.store(true);
    }
    b.result.clear();
    b.result.shrink_to_fit();
    t_offset += b.simulated;
    st.simulated_s += b.simulated;
    st.solver_steps += b.steps;
    if (cancel.load()) break;
  }
  if (cancel.load()) {
    st.cancelled = true;
    std::lock_guard<std::mutex> lk(mu);
    next.store(blocks.size());
  }
  for (auto& t : pool) t.join();
  st.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return st;
}

}  // namespace hydrocast::rig
