// SPDX-License-Identifier: GPL-3.0-or-later
// Compiled with -std=c++17 (see stiff_solver.hpp).
#include "rig/stiff_solver.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <vector>

namespace hydrocast::rig {

namespace odeint = boost::numeric::odeint;
namespace ublas = boost::numeric::ublas;
using Vec = ublas::vector<double>;
using Mat = ublas::matrix<double>;
using Controller = odeint::rosenbrock4_controller<odeint::rosenbrock4<double>>;
using Dense = odeint::rosenbrock4_dense_output<Controller>;

struct StiffSolver::Impl {
  int n;
  Rhs rhs;
  void* ctx;
  Dense dense;
  std::vector<double> x, f0, f1, tmp;
  bool time_dependent = false;

  Impl(int n_, Rhs r, void* c, double a, double rel, double max_dt)
      : n(n_), rhs(r), ctx(c), dense(Controller(a, rel, max_dt)), x(n_), f0(n_), f1(n_), tmp(n_) {}

  void eval(const Vec& xv, Vec& dxdt, double t) {
    for (int i = 0; i < n; ++i) x[i] = xv[i];
    rhs(t, x.data(), f0.data(), ctx);
    for (int i = 0; i < n; ++i) dxdt[i] = f0[i];
  }

  void jacobian(const Vec& xv, Mat& J, double t, Vec& dfdt) {
    for (int i = 0; i < n; ++i) x[i] = xv[i];
    rhs(t, x.data(), f0.data(), ctx);
    const double sq = std::sqrt(2.2e-16);
    for (int j = 0; j < n; ++j) {
      const double keep = x[j];
      const double h = sq * std::max(std::abs(keep), 1e-2);
      x[j] = keep + h;
      rhs(t, x.data(), f1.data(), ctx);
      x[j] = keep;
      for (int i = 0; i < n; ++i) J(i, j) = (f1[i] - f0[i]) / h;
    }
    if (!time_dependent) {
      for (int i = 0; i < n; ++i) dfdt[i] = 0.0;  // autonomous between events
      return;
    }
    const double ht = 1e-7 * std::max(std::abs(t), 1.0);
    rhs(t + ht, x.data(), f1.data(), ctx);
    for (int i = 0; i < n; ++i) dfdt[i] = (f1[i] - f0[i]) / ht;
  }
};

namespace {
struct Sys {
  StiffSolver::Impl* p;
  void operator()(const Vec& x, Vec& dxdt, double t) const;
};
struct Jac {
  StiffSolver::Impl* p;
  void operator()(const Vec& x, Mat& J, double t, Vec& dfdt) const;
};
}  // namespace

void Sys::operator()(const Vec& x, Vec& dxdt, double t) const { p->eval(x, dxdt, t); }
void Jac::operator()(const Vec& x, Mat& J, double t, Vec& dfdt) const { p->jacobian(x, J, t, dfdt); }

StiffSolver::StiffSolver(int n, Rhs rhs, void* ctx, double abs_tol, double rel_tol, double max_step)
    : n_(n), impl_(std::make_unique<Impl>(n, rhs, ctx, abs_tol, rel_tol, max_step)) {}

StiffSolver::~StiffSolver() = default;

void StiffSolver::initialize(const double* x, double t, double dt0) {
  Vec v(n_);
  for (int i = 0; i < n_; ++i) v[i] = x[i];
  impl_->dense.initialize(v, t, dt0);
}

void StiffSolver::do_step() { impl_->dense.do_step(std::make_pair(Sys{impl_.get()}, Jac{impl_.get()})); }

void StiffSolver::set_time_dependent(bool on) { impl_->time_dependent = on; }

double StiffSolver::current_time() const { return impl_->dense.current_time(); }

void StiffSolver::current_state(double* out) const {
  const auto& s = impl_->dense.current_state();
  for (int i = 0; i < n_; ++i) out[i] = s[i];
}

void StiffSolver::calc_state(double t, double* out) {
  Vec v(n_);
  impl_->dense.calc_state(t, v);
  for (int i = 0; i < n_; ++i) out[i] = v[i];
}

}  // namespace hydrocast::rig
