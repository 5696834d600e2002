// SPDX-License-Identifier: GPL-3.0-or-later
#include "accept/twin_runner.hpp"

#include <cmath>
#include <cstdio>
#include <deque>
#include <set>
#include <stdexcept>

#include "numeric/units.hpp"
#include "rig/campaign_runner.hpp"
#include "rig/setpoints.hpp"

namespace hydrocast::accept {

namespace {

constexpr double kVentedLoad = 0.1e6;  ///< relief valve 25 while the load cylinder is vented

/// The safety monitor tripped, or the rig did not get where the procedure sent it.
struct StepAbort : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The rig as the procedures drive it (a RigPort: the twin in process or a device over its link): set
/// points, sampling, the current record and the safety monitor.
class Driver {
 public:
  Driver(RigPort& port, const Plan& plan)
      : port_(port),
        cfg_(port.config()),
        temperature_(plan.temperature),
        dt_(port.period()),
        alarm_(cfg_.max_pressure_alarm) {
    u_.heater_on = true;
    u_.heater_set = plan.temperature;
    u_.valve17 = -1;  // load cylinder vented: no load unless a step sets one
    u_.relief25 = kVentedLoad;
    port_.apply(u_);
  }

  const rig::RigConfig& config() const { return cfg_; }
  rig::Setpoints& inputs() { return u_; }
  void apply() { port_.apply(u_); }
  double time() const { return last_.t; }
  double temperature() const { return temperature_; }
  bool recording() const { return recording_; }
  void set_alarm(double pa) { alarm_ = pa; }
  void begin(StepId step, const std::string& part, Condition c = {}) {
    rec_ = Record{};
    rec_.step = step;
    rec_.part = part;
    rec_.condition = c;
    recording_ = true;
  }
  void mark(const std::string& name) { rec_.marks[name] = last_.t; }
  Record end() {
    recording_ = false;
    return std::move(rec_);
  }

  /// One sample: recorded when a record is open; the alarm checked on the measured pressures.
  const Sample& sample() {
    last_ = port_.next();
    if (recording_) rec_.samples.push_back(last_);
    recent_.push_back({last_.t, last_.measured.x});
    while (recent_.size() > 1 && recent_.front().first < last_.t - kStillWindow) recent_.pop_front();
    const double p = std::max(last_.measured.pn, last_.measured.pr);
    if (std::isfinite(p) && p > alarm_) {
      u_.valve7 = 0;
      u_.relief23 = 0.0;
      port_.apply(u_);
      char b[128];
      std::snprintf(b, sizeof b, "pressure alarm: %.2f MPa above %.2f MPa", p / kMPa, alarm_ / kMPa);
      throw StepAbort(b);
    }
    return last_;
  }
  void run_for(double s) {
    const double t_end = last_.t + s - 0.5 * dt_;
    while (last_.t < t_end) sample();
  }
  /// Whether the measured displacement moved less than 0.02 mm over the last 0.2 s.
  bool still() const {
    if (recent_.size() < 2 || recent_.back().first - recent_.front().first < kStillWindow - 1.5 * dt_)
      return false;
    double lo = 1e9, hi = -1e9;
    for (const auto& [t, x] : recent_) {
      if (!std::isfinite(x)) return false;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    return hi - lo < 0.02 * kMm;
  }
  double x() const { return last_.measured.x; }
  const Sample& last() const { return last_; }

  /// Valve 7 to dir (+1 extend, -1 retract) until the piston rests at that end of the stroke.
  void to_end(int dir, double timeout = 60.0) {
    u_.valve7 = dir;
    apply();
    const double t0 = last_.t, stroke = cfg_.cylinder.stroke;
    while (true) {
      sample();
      const bool at_end = dir > 0 ? x() > stroke - 2.0 * kMm : x() < 2.0 * kMm;
      if (at_end && still() && last_.t - t0 > 0.3) break;
      if (last_.t - t0 > timeout)
        throw StepAbort(dir > 0 ? "the piston did not reach the extended end"
                                : "the piston did not reach the retracted end");
    }
  }
  void centre() {
    u_.valve7 = 0;
    apply();
  }

 private:
  static constexpr double kStillWindow = 0.2;
  RigPort& port_;
  const rig::RigConfig& cfg_;
  double temperature_, dt_, alarm_;
  rig::Setpoints u_;
  bool recording_ = false;
  Record rec_;
  Sample last_;
  std::deque<std::pair<double, double>> recent_;
};

Condition condition_of(const Driver& d, double load, double flow) {
  Condition c;
  c.load_pa = load;
  c.flow_m3s = flow;
  c.temp_c = d.temperature();
  return c;
}

void trial_run(Driver& d, const StepPlan& s, std::vector<Record>& out) {
  auto& u = d.inputs();
  u.throttle9 = s.flow;
  u.relief23 = 0.0;
  d.to_end(-1);
  for (int k = 1; k <= s.cycles; ++k) {
    d.begin(s.id, "extend_" + std::to_string(k), condition_of(d, 0.0, s.flow));
    d.to_end(+1);
    out.push_back(d.end());
    d.begin(s.id, "retract_" + std::to_string(k), condition_of(d, 0.0, s.flow));
    d.to_end(-1);
    out.push_back(d.end());
  }
  d.centre();
}

/// Relief valve 23 from `from` upward at `rate` with valve 7 open towards dir, until the piston moved
/// by 5 x the motion threshold or the set point passed `until`.
void starting_pressure(Driver& d, const StepPlan& s, int dir, std::vector<Record>& out) {
  auto& u = d.inputs();
  u.relief23 = 0.0;
  u.throttle9 = rig::kThrottleOpen;
  d.to_end(-dir);
  d.centre();
  const double p0 = 0.02 * kMPa, until = std::max(3.0 * s.limit, 1.0 * kMPa);
  u.relief23 = p0;
  d.apply();
  d.run_for(1.0);
  d.begin(s.id, "ramp", condition_of(d, 0.0, 0.0));
  d.run_for(0.3);
  const double x_rest = d.x();
  u.valve7 = dir;
  d.apply();
  d.mark("ramp_start");
  const double t0 = d.time();
  while (true) {
    u.relief23 = p0 + s.ramp * (d.time() - t0);
    d.apply();
    d.sample();
    if (std::abs(d.x() - x_rest) > std::max(20.0 * s.motion, 0.5 * kMm)) break;
    if (u.relief23 > until) break;  // no motion: the judge reports it
  }
  d.mark("ramp_end");
  d.run_for(0.1);
  out.push_back(d.end());
  u.relief23 = 0.0;
  d.centre();
}

void proof_pressure(Driver& d, const Plan& plan, const StepPlan& s, std::vector<Record>& out) {
  auto& u = d.inputs();
  const double proof = s.factor * plan.rated_pressure;
  u.throttle9 = rig::kThrottleOpen;
  for (int dir : {+1, -1}) {
    u.relief23 = 0.0;
    d.to_end(dir);
    u.relief23 = 1.0 * kMPa;
    d.apply();
    d.run_for(0.5);
    d.begin(s.id, dir > 0 ? "extended" : "retracted", condition_of(d, 0.0, 0.0));
    d.set_alarm(s.alarm);
    const double t0 = d.time(), p0 = u.relief23;
    while (u.relief23 < proof) {
      u.relief23 = std::min(proof, p0 + s.ramp * (d.time() - t0));
      d.apply();
      d.sample();
    }
    d.run_for(0.5);
    d.mark("hold_start");
    d.run_for(s.hold);
    d.mark("hold_end");
    u.relief23 = 1.0 * kMPa;
    d.apply();
    d.run_for(0.5);
    d.set_alarm(d.config().max_pressure_alarm);
    out.push_back(d.end());
  }
  u.relief23 = 0.0;
  d.centre();
}

void internal_leakage(Driver& d, const Plan& plan, const StepPlan& s, std::vector<Record>& out) {
  auto& u = d.inputs();
  const auto& cfg = d.config();
  if (s.decay) {
    // piston at the extended end, cap side at the rated pressure, then line A shut: the cap
    // chamber's pressure decays by the leakage past the piston into the vented rod side
    u.relief23 = 0.0;
    u.throttle9 = rig::kThrottleOpen;
    d.to_end(+1);
    u.relief23 = plan.rated_pressure;
    d.apply();
    d.run_for(1.0);
    d.begin(s.id, "decay", condition_of(d, 0.0, 0.0));
    d.run_for(0.5);
    u.line_a_shut = true;
    d.apply();
    d.mark("shut");
    d.run_for(s.settle + s.measure);
    u.line_a_shut = false;
    u.relief23 = 0.0;
    d.apply();
    out.push_back(d.end());
  }
  if (s.creep) {
    // piston to the settle position, line A shut, rod side vented, the load cylinder pushing with the
    // force that holds the cap side at the rated pressure: the piston creeps back by the leakage
    u.relief23 = 0.0;
    u.throttle9 = 4e-3 / 60.0;
    d.to_end(-1);
    u.valve7 = +1;
    d.apply();
    const double t0 = d.time();
    while (d.x() < s.position) {
      d.sample();
      if (d.time() - t0 > 60.0) throw StepAbort("the piston did not reach the settle position");
    }
    d.centre();
    d.run_for(0.3);
    const double p_load = plan.rated_pressure * cfg.piston_area() / cfg.load_area();
    d.begin(s.id, "settle", condition_of(d, p_load, 0.0));
    u.line_a_shut = true;
    u.valve7 = +1;
    u.relief23 = std::min(cfg.relief23.max_set, 1.15 * plan.rated_pressure);
    u.relief25 = p_load;
    u.valve17 = +1;
    d.apply();
    d.mark("load_on");
    d.run_for(s.settle);
    d.mark("measure_start");
    d.run_for(s.measure);
    d.mark("measure_end");
    u.valve17 = -1;
    u.relief25 = kVentedLoad;
    d.apply();
    d.run_for(0.5);
    u.line_a_shut = false;
    u.relief23 = 0.0;
    d.centre();
    out.push_back(d.end());
  }
}

void low_pressure_run(Driver& d, const StepPlan& s, std::vector<Record>& out) {
  auto& u = d.inputs();
  u.relief23 = 0.0;
  d.to_end(-1);
  u.throttle9 = s.flow;  // converted at the low supply pressure in force
  for (int k = 1; k <= s.cycles; ++k) {
    u.relief23 = s.pressure;
    d.begin(s.id, "extend_" + std::to_string(k), condition_of(d, 0.0, s.flow));
    d.to_end(+1, 300.0);
    out.push_back(d.end());
    u.relief23 = 0.0;  // back at the system pressure: only the extension is judged
    d.to_end(-1);
  }
  u.relief23 = 0.0;
  d.centre();
}

void load_efficiency(Driver& d, const StepPlan& s, std::vector<Record>& out) {
  auto& u = d.inputs();
  u.relief23 = 0.0;
  int k = 0;
  for (double load : s.loads) {
    // the load cylinder pushes the rod back, then holds its pressure at the load while the piston extends
    u.relief25 = load;
    u.valve17 = +1;
    d.to_end(-1);
    u.valve17 = 0;
    u.throttle9 = s.flow;
    d.centre();
    d.run_for(0.3);
    d.begin(s.id, "load_" + std::to_string(++k), condition_of(d, load, s.flow));
    u.valve7 = +1;
    d.apply();
    const double t0 = d.time();
    while (d.x() < d.config().cylinder.stroke - 5.0 * kMm) {
      d.sample();
      if (d.time() - t0 > 120.0) throw StepAbort("the piston did not extend against the load");
    }
    d.centre();
    d.run_for(0.2);
    out.push_back(d.end());
  }
  u.valve17 = -1;
  u.relief25 = kVentedLoad;
  d.apply();
}

void stroke_check(Driver& d, const StepPlan& s, std::vector<Record>& out) {
  auto& u = d.inputs();
  u.relief23 = s.pressure;
  u.throttle9 = s.flow;  // converted at the low supply pressure in force
  d.begin(s.id, "retract", condition_of(d, 0.0, s.flow));
  d.to_end(-1);
  d.run_for(0.3);
  out.push_back(d.end());
  d.begin(s.id, "extend", condition_of(d, 0.0, s.flow));
  d.to_end(+1);
  d.run_for(0.3);
  out.push_back(d.end());
  u.relief23 = 0.0;
  d.centre();
}

}  // namespace

Run run_plan(RigPort& port, const Plan& plan, const RunInfo& info, const TwinRunOptions& opt) {
  const rig::RigConfig& rig = port.config();
  validate_plan(plan, rig);
  Run run;
  run.plan = plan;
  run.info = info;
  if (run.info.rig_id.empty()) run.info.rig_id = rig.id;
  std::set<StepId> finished;
  if (opt.resume) {
    if (plan_to_json(opt.resume->plan) != plan_to_json(plan))
      throw PlanError("", "the interrupted run was made with another plan");
    if (opt.resume->info.serial != info.serial)
      throw PlanError("serial", "the interrupted run is of cylinder '" + opt.resume->info.serial + "'");
    run.info = opt.resume->info;
    run.answers = opt.resume->answers;
    // a step finished when it has records and was not aborted; an aborted step runs again from its start
    for (const auto& r : opt.resume->records) {
      if (opt.resume->aborted.count(std::string(to_string(r.step)))) continue;
      finished.insert(r.step);
      run.records.push_back(r);
    }
  }
  Driver d(port, plan);
  d.run_for(0.5);
  const int n = static_cast<int>(plan.steps.size());
  // steps from `from` on that will not run (those a resumed run finished keep their records)
  auto stop_from = [&](int from, const std::string& why) {
    for (int j = from; j < n; ++j) {
      const StepId id = plan.steps[static_cast<size_t>(j)].id;
      if (!finished.count(id)) run.aborted[std::string(to_string(id))] = why;
    }
  };
  // the oil at the test temperature before anything is measured
  try {
    const double t_warm = d.time();
    while (!(std::abs(d.last().measured.temp - plan.temperature) <= 1.0)) {
      d.sample();
      if (d.time() - t_warm > opt.warmup_s) {
        char b[160];
        std::snprintf(b, sizeof b, "not run: the oil did not reach %.1f degC within %.0f s (%.1f degC)",
                      plan.temperature, opt.warmup_s, d.last().measured.temp);
        stop_from(0, b);
        return run;
      }
    }
  } catch (const StepAbort& e) {
    stop_from(0, std::string("not run: ") + e.what());
    return run;
  }
  for (int i = 0; i < n; ++i) {
    const StepPlan& s = plan.steps[static_cast<size_t>(i)];
    const std::string id(to_string(s.id));
    if (finished.count(s.id)) continue;
    if (opt.progress && !opt.progress(i, n, s.id)) {
      stop_from(i, "cancelled");
      break;
    }
    bool answered = true;
    for (const Prompt& p : s.prompts) {
      const std::optional<std::string> a =
          opt.ask ? opt.ask(s.id, p) : std::optional<std::string>(p.default_answer);
      if (!a) {
        answered = false;
        break;
      }
      run.answers[id + "." + p.id] = *a;
    }
    if (!answered) {
      stop_from(i, "cancelled");
      break;
    }
    std::vector<Record> recs;
    try {
      switch (s.id) {
        case StepId::trial_run:
          trial_run(d, s, recs);
          break;
        case StepId::starting_pressure_extend:
          starting_pressure(d, s, +1, recs);
          break;
        case StepId::starting_pressure_retract:
          starting_pressure(d, s, -1, recs);
          break;
        case StepId::proof_pressure:
          proof_pressure(d, plan, s, recs);
          break;
        case StepId::internal_leakage:
          internal_leakage(d, plan, s, recs);
          break;
        case StepId::low_pressure_run:
          low_pressure_run(d, s, recs);
          break;
        case StepId::load_efficiency:
          load_efficiency(d, s, recs);
          break;
        case StepId::stroke:
          stroke_check(d, s, recs);
          break;
      }
    } catch (const StepAbort& e) {
      run.aborted[id] = e.what();
      if (d.recording()) recs.push_back(d.end());
      for (auto& r : recs) run.records.push_back(std::move(r));
      stop_from(i + 1, "not run: the plan stopped at " + id);
      break;
    }
    for (auto& r : recs) run.records.push_back(std::move(r));
    if (opt.step_done) opt.step_done(run);
  }
  if (opt.progress) opt.progress(n, n, plan.steps.empty() ? StepId::trial_run : plan.steps.back().id);
  return run;
}

TwinPort::TwinPort(const rig::RigConfig& rig, const Plan& plan, uint64_t seed)
    : cfg_(rig), rig_(rig, seed, plan.temperature, kVentedLoad), dt_(1.0 / plan.sample_rate) {}

void TwinPort::apply(const rig::Setpoints& s) { rig_.command(rig::inputs_for(cfg_, s, rig_.inputs())); }

Sample TwinPort::next() { return rig_.next_sample(dt_); }

Run run_plan_on_twin(const rig::RigConfig& rig, const Plan& plan, const RunInfo& info,
                     const TwinRunOptions& opt) {
  validate_plan(plan, rig);
  TwinPort port(rig, plan, opt.seed);
  return run_plan(port, plan, info, opt);
}

}  // namespace hydrocast::accept
