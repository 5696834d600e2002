// SPDX-License-Identifier: GPL-3.0-or-later
// A thin wrapper over Boost.Odeint's Rosenbrock-4 dense-output stepper
// (adaptive step size, L-stable, for stiff systems) behind a plain interface.
// Its implementation is compiled as C++17: Boost 1.74's uBLAS, which
// Rosenbrock-4 uses for its matrices, relies on std::allocator members that
// C++20 removed. This header stays valid C++17 for that reason.
#pragma once

#include <cstddef>
#include <memory>

namespace hydrocast::rig {

class StiffSolver {
 public:
  /// dx/dt = f(t, x); ctx is passed through.
  using Rhs = void (*)(double t, const double* x, double* dxdt, void* ctx);

  StiffSolver(int n, Rhs rhs, void* ctx, double abs_tol, double rel_tol, double max_step);
  ~StiffSolver();
  StiffSolver(const StiffSolver&) = delete;
  StiffSolver& operator=(const StiffSolver&) = delete;

  /// Starts from state x at time t with a first trial step dt0.
  void initialize(const double* x, double t, double dt0);
  /// One accepted step; the Jacobian is formed by forward differences scaled to the state.
  void do_step();
  /// Whether f depends on t explicitly (then df/dt is formed by a forward difference; else it is 0).
  void set_time_dependent(bool on);
  double current_time() const;
  /// The state at the end of the last step.
  void current_state(double* out) const;
  /// Dense output: the state at t within the last step.
  void calc_state(double t, double* out);
  int size() const { return n_; }

 public:
  struct Impl;  // defined in the C++17 translation unit

 private:
  int n_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hydrocast::rig
