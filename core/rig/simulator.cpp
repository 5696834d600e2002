#include "rig/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rig/stiff_solver.hpp"

namespace hydrocast::rig {

namespace {

struct RhsContext {
  const RigModel* model;
  const RigInputs* u;
};

void rig_rhs(const double* x, double* dxdt, void* ctx) {
  auto* c = static_cast<RhsContext*>(ctx);
  State s, d;
  std::copy(x, x + kStateCount, s.begin());
  c->model->derivatives(s, *c->u, d);
  std::copy(d.begin(), d.end(), dxdt);
}

}  // namespace

struct RigSimulator::Impl {
  RhsContext ctx;
  StiffSolver solver;
  bool started = false;
  Impl(const RigModel* m, const RigInputs* u, double a, double r, double max_dt)
      : ctx{m, u}, solver(kStateCount, &rig_rhs, &ctx, a, r, max_dt) {}
};

RigSimulator::RigSimulator(RigConfig config, const State& initial, const RigInputs& inputs, double t0)
    : model_(std::make_unique<RigModel>(std::move(config))),
      inputs_(inputs),
      t_(t0),
      x_(initial),
      abs_tol_(model_->config().solver_abs_tol),
      rel_tol_(model_->config().solver_rel_tol) {
  impl_ = std::make_unique<Impl>(model_.get(), &inputs_, abs_tol_, rel_tol_, max_step_);
}

RigSimulator::~RigSimulator() = default;
RigSimulator::RigSimulator(RigSimulator&&) noexcept = default;
RigSimulator& RigSimulator::operator=(RigSimulator&&) noexcept = default;

void RigSimulator::set_tolerances(double abs_tol, double rel_tol, double max_step) {
  abs_tol_ = abs_tol;
  rel_tol_ = rel_tol;
  max_step_ = max_step;
  impl_ = std::make_unique<Impl>(model_.get(), &inputs_, abs_tol_, rel_tol_, max_step_);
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
