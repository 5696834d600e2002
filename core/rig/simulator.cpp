// SPDX-License-Identifier: GPL-3.0-or-later
#include "rig/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "rig/stiff_solver.hpp"

namespace hydrocast::rig {

namespace {

struct RhsContext {
  const RigSimulator* sim;
};

void rig_rhs(double t, const double* x, double* dxdt, void* ctx) {
  const RigSimulator* sim = static_cast<RhsContext*>(ctx)->sim;
  State s, d;
  std::copy(x, x + kStateCount, s.begin());
  if (sim->time_varying()) {
    sim->model().derivatives(s, sim->effective_inputs(t), d);
  } else {
    sim->model().derivatives(s, sim->inputs(), d);
  }
  std::copy(d.begin(), d.end(), dxdt);
}

}  // namespace

struct RigSimulator::Impl {
  RhsContext ctx;
  StiffSolver solver;
  bool started = false;
  Impl(const RigSimulator* sim, double a, double r, double max_dt)
      : ctx{sim}, solver(kStateCount, &rig_rhs, &ctx, a, r, max_dt) {
    solver.set_time_dependent(sim->time_varying());
  }
};

RigSimulator::RigSimulator(RigConfig config, const State& initial, const RigInputs& inputs, double t0)
    : model_(std::make_unique<RigModel>(std::move(config))),
      inputs_(inputs),
      t_(t0),
      x_(initial),
      abs_tol_(model_->config().solver_abs_tol),
      rel_tol_(model_->config().solver_rel_tol) {
  impl_ = std::make_unique<Impl>(this, abs_tol_, rel_tol_, effective_max_step());
}

RigSimulator::~RigSimulator() = default;
// The solver's context points at the simulator: a moved simulator rebuilds it.
RigSimulator::RigSimulator(RigSimulator&& o) noexcept
    : model_(std::move(o.model_)),
      inputs_(o.inputs_),
      schedule_(std::move(o.schedule_)),
      t_(o.t_),
      x_(o.x_),
      abs_tol_(o.abs_tol_),
      rel_tol_(o.rel_tol_),
      max_step_(o.max_step_),
      steps_(o.steps_),
      impl_(std::make_unique<Impl>(this, abs_tol_, rel_tol_, effective_max_step())) {}
RigSimulator& RigSimulator::operator=(RigSimulator&& o) noexcept {
  model_ = std::move(o.model_);
  inputs_ = o.inputs_;
  schedule_ = std::move(o.schedule_);
  t_ = o.t_;
  x_ = o.x_;
  abs_tol_ = o.abs_tol_;
  rel_tol_ = o.rel_tol_;
  max_step_ = o.max_step_;
  steps_ = o.steps_;
  impl_ = std::make_unique<Impl>(this, abs_tol_, rel_tol_, effective_max_step());
  return *this;
}

bool RigSimulator::time_varying() const { return !schedule_.empty() || model_->config().pump.ripple > 0.0; }

RigInputs RigSimulator::effective_inputs(double t) const {
  const auto& pump = model_->config().pump;
  RigInputs u = schedule_.empty() ? inputs_ : schedule_.apply(t, inputs_, model_->config().load_area());
  if (pump.ripple > 0.0)
    u.pump_factor *= 1.0 + pump.ripple * std::sin(2.0 * std::numbers::pi * pump.ripple_frequency() * t);
  return u;
}

double RigSimulator::effective_max_step() const {
  double h = std::min(max_step_, schedule_.max_step());
  const auto& pump = model_->config().pump;
  if (pump.ripple > 0.0) h = std::min(h, 1.0 / (12.0 * pump.ripple_frequency()));
  return h;
}

void RigSimulator::set_disturbances(DisturbanceSchedule s) {
  schedule_ = std::move(s);
  impl_ = std::make_unique<Impl>(this, abs_tol_, rel_tol_, effective_max_step());
}

void RigSimulator::set_tolerances(double abs_tol, double rel_tol, double max_step) {
  abs_tol_ = abs_tol;
  rel_tol_ = rel_tol;
  max_step_ = max_step;
  impl_ = std::make_unique<Impl>(this, abs_tol_, rel_tol_, effective_max_step());
}

void RigSimulator::set_inputs(const RigInputs& u) {
  if (u == inputs_) return;
  inputs_ = u;
  impl_->started = false;
}

void RigSimulator::restart() {
  impl_->solver.initialize(x_.data(), t_, 1e-5);
  impl_->started = true;
}

double RigSimulator::advance(double t_end, double sample_dt, const SampleFn& on_sample) {
  if (!(sample_dt > 0.0)) throw std::invalid_argument("RigSimulator::advance: sample_dt must be > 0");
  long long k = static_cast<long long>(std::floor(t_ / sample_dt + 1e-9)) + 1;
  while (t_ < t_end) {
    const double ts = static_cast<double>(k) * sample_dt;
    const double target = std::min(ts, t_end);
    if (!impl_->started) restart();
    while (impl_->solver.current_time() < target) {
      impl_->solver.do_step();
      ++steps_;
      if (!std::isfinite(impl_->solver.current_time()))
        throw std::runtime_error("rig simulation diverged (time not finite)");
    }
    impl_->solver.calc_state(target, x_.data());
    for (double v : x_) {
      if (!std::isfinite(v)) throw std::runtime_error("rig simulation diverged (state not finite)");
    }
    t_ = target;
    if (target == ts) {
      ++k;
      if (on_sample && !on_sample(t_, x_)) return t_;
    }
  }
  return t_;
}

void RigSimulator::advance(double t_end) {
  if (t_end <= t_) return;
  if (!impl_->started) restart();
  while (impl_->solver.current_time() < t_end) {
    impl_->solver.do_step();
    ++steps_;
  }
  impl_->solver.calc_state(t_end, x_.data());
  t_ = t_end;
}

}  // namespace hydrocast::rig
