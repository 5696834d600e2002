// SPDX-License-Identifier: GPL-3.0-or-later
// Time integration of the rig model with Boost.Odeint's Rosenbrock stepper
// (4th order, L-stable, adaptive, with dense output). The pressure states are
// stiff (hydraulic natural frequencies of 140-250+ Hz, relief and sensor
// time constants below a millisecond), so an implicit method with step-size
// control takes steps of milliseconds in steady motion where an explicit one
// would need 0.1 ms throughout (docs/rig.md).
#pragma once

#include <cstddef>
#include <functional>
#include <memory>

#include "rig/disturbance.hpp"
#include "rig/rig_model.hpp"

namespace hydrocast::rig {

class RigSimulator {
 public:
  /// on_sample(t, state): called at each sample time; return false to stop advancing.
  using SampleFn = std::function<bool(double t, const State& x)>;

  RigSimulator(RigConfig config, const State& initial, const RigInputs& inputs, double t0 = 0.0);
  ~RigSimulator();
  RigSimulator(RigSimulator&&) noexcept;
  RigSimulator& operator=(RigSimulator&&) noexcept;

  const RigModel& model() const { return *model_; }
  const RigInputs& inputs() const { return inputs_; }
  /// Changes the settings at the current time (a discontinuity: the stepper restarts).
  void set_inputs(const RigInputs& u);
  /// Replaces the disturbances acting from now on (the stepper restarts; its
  /// largest step shrinks to what the profiles need).
  void set_disturbances(DisturbanceSchedule s);
  const DisturbanceSchedule& disturbances() const { return schedule_; }
  /// The settings in force at time t: inputs(), the disturbances and the pump's flow ripple.
  RigInputs effective_inputs(double t) const;
  /// Whether anything makes the inputs vary in time (disturbances or pump ripple).
  bool time_varying() const;
  double time() const { return t_; }
  const State& state() const { return x_; }

  /// Advances to t_end, calling on_sample at every multiple of sample_dt in
  /// (time(), t_end] (absolute grid k * sample_dt). Stops early, at the
  /// sample time, when on_sample returns false. Returns the time reached.
  double advance(double t_end, double sample_dt, const SampleFn& on_sample);
  /// Advances to t_end without sampling.
  void advance(double t_end);

  /// Solver settings: absolute and relative tolerance on the scaled state, and
  /// the largest step [s].
  void set_tolerances(double abs_tol, double rel_tol, double max_step = 0.05);
  /// Accepted steps so far (a cost figure).
  std::size_t steps() const { return steps_; }

 private:
  struct Impl;
  void restart();
  double effective_max_step() const;
  std::unique_ptr<RigModel> model_;
  RigInputs inputs_;
  DisturbanceSchedule schedule_;
  double t_ = 0.0;
  State x_{};
  double abs_tol_, rel_tol_, max_step_ = 0.05;
  std::size_t steps_ = 0;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hydrocast::rig
