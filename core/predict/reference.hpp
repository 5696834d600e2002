// SPDX-License-Identifier: GPL-3.0-or-later
// Reference predictions of every learned HydroCast model, one sample at a
// time with Eigen (allocations allowed): the definition the real-time
// predictor is checked against. Stage wiring as in model.hpp:
//   stage 1: (pn, T, dp, dx, window)                 -> Qs0
//   stage 2: (pn, pr, dp, T, Qs0, horizon)           -> pn1, pr1, dp1, T1, Qs1
//   stage 3: (pn1, pr1, dp1, T1, Qs1, pn1 - pn, x0, horizon) -> x1
// A network with residual_input = k predicts the change over raw input k.
// Fixed inputs (window, horizon) are checked by the scalers: a model trained
// for another horizon or window throws nn::ScalingError.
#pragma once

#include <Eigen/Core>
#include <array>

#include "predict/model.hpp"

namespace hydrocast::predict {

/// Raw (unscaled) output vector of a scaled network for raw inputs.
Eigen::VectorXd predict_scaled(const ScaledNet& s, const Eigen::Ref<const Eigen::VectorXd>& raw_inputs);

/// Raw input vectors of each stage, in model.hpp's order.
Eigen::VectorXd stage1_inputs(const Features& f, double window);
Eigen::VectorXd stage2_inputs(const Features& f, double qs0, double horizon);
Eigen::VectorXd stage3_inputs(const Features& f, const std::array<double, 5>& state1, double horizon);
/// with_flow false: without the measured flow (kSingleInputsNoFlow).
Eigen::VectorXd single_inputs(const Features& f, double horizon, bool with_flow = true);

/// Every intermediate of one cascade prediction.
struct CascadeTrace {
  double qs0 = 0;                  ///< stage 1: flow at t0 [m^3/s]
  std::array<double, 5> state1{};  ///< stage 2: pn1, pr1, dp1, T1, Qs1
  double x1 = 0;                   ///< stage 3: displacement at t0 + horizon [m]
};

CascadeTrace trace_cascade(const Cascade& c, const Features& f, double horizon, double window);
/// Displacement one horizon ahead [m].
double predict_cascade(const Cascade& c, const Features& f, double horizon, double window);
/// The single BP network (paper Table 2) [m].
double predict_single(const ScaledNet& net, const Features& f, double horizon);
/// The regime ensemble: the member chosen by the rule predicts [m].
double predict_ensemble(const Ensemble& e, const Features& f, double horizon, double window);

}  // namespace hydrocast::predict
