// SPDX-License-Identifier: GPL-3.0-or-later
// The trained HydroCast model: the three-stage cascade of docs/method.md section 2,
// the regime ensemble, the single-network baseline and the fitted physics
// baselines, with everything needed to use them on new sensor readings.
// This is the in-memory form of the model file (model_file.hpp).
//
// Units: networks see raw inputs in the units of the feature tables below
// (SI: Pa, m^3/s, degC, m, s) through their min-max scalers.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "nn/min_max_scaler.hpp"
#include "nn/mlp.hpp"
#include "numeric/line_fit.hpp"

namespace hydrocast::predict {

/// A network with its input and output scalers (eq. 21).
struct ScaledNet {
  nn::Mlp net;
  nn::MinMaxScaler in;   ///< one column per input feature
  nn::MinMaxScaler out;  ///< one column per output
  /// -1: output 0 is the predicted quantity itself. k >= 0: output 0 is the
  /// change over raw input k, so the prediction is input[k] + output 0 (the
  /// displacement networks predict x1 - x0 and add the measured x0; see
  /// docs/training.md "Displacement target").
  int residual_input = -1;
  /// true: every output k is the change over raw input k (stage 2 predicts
  /// pn1 - pn, pr1 - pr, dp1 - dp, T1 - T, Qs1 - Qs; docs/training.md
  /// "Stage 2's target"), so the prediction is input[k] + output k.
  bool residual_all = false;
  /// With residual_input >= 0: output 0 is also over slope_gain x raw input
  /// slope_input (-1: none). The single network with --residual kinematic
  /// learns x1 - (x0 + dx h / window), the change over the kinematic
  /// extrapolation (docs/training.md "Displacement target").
  int slope_input = -1;
  double slope_gain = 0.0;
};

/// Inputs and outputs of each stage, in this order (docs/method.md's table):
///  stage 1 (flow):   pn, T, dp, dx, dt              -> Qs(t0)
///  stage 2 (state):  pn, pr, dp, T, Qs, t1          -> pn1, pr1, dp1, T1, Qs1
///                    (or their changes over the horizon: ScaledNet::residual_all)
///  stage 3 (displ.): pn1, pr1, dp1, T1, Qs1, dpn, x0, t1 -> x1
/// with dp = pn - pr, dx the displacement change over the feature window
/// dt (dt and the horizon t1 are fixed inputs), dpn = pn1 - pn (the change of
/// cap pressure over the horizon, from stage 2), all at t0 unless marked 1.
inline constexpr int kStage1Inputs = 5, kStage1Outputs = 1;
inline constexpr int kStage2Inputs = 6, kStage2Outputs = 5;
inline constexpr int kStage3Inputs = 8, kStage3Outputs = 1;

struct Cascade {
  ScaledNet stage1, stage2, stage3;
  /// 0: stage 3 predicts x1 - x0 (the paper's). > 0 (`train --residual
  /// kinematic`): stage 3 learns x1 - (x0 + stage3_dx_gain x dx), what the
  /// kinematic extrapolation misses, with dx the cascade's window feature
  /// (stage 1's input) and the gain horizon / window; the prediction adds
  /// stage3_dx_gain x dx after stage 3's x0 (docs/training.md "Displacement
  /// target").
  double stage3_dx_gain = 0.0;
};

/// One set of raw sensor readings at t0 plus the window feature: what every
/// model is fed (measured channels only).
struct Features {
  double pn = 0, pr = 0, qs = 0, temp = 0, x = 0;  ///< measured at t0 (SI)
  double dx = 0;                                   ///< displacement change over the window [m] (dx_feature())
};

/// The dx feature at sample i of a displacement series x sampled every
/// `period`: x[i] - x[i - window/period] when slope_span is 0 (the paper's
/// two-point change), else the least-squares slope of x over the samples of
/// the last slope_span seconds, times the window (the same quantity, less
/// noisy: `train --history N`, docs/training.md "History"). Needs
/// dx_samples_back() samples before i.
double dx_feature(const double* x, std::size_t i, double period, double window, double slope_span);
/// Samples before t0 that dx_feature reads.
std::size_t dx_samples_back(double period, double window, double slope_span);
/// dx_feature on any indexable series: x_at(j) is the displacement of sample j.
template <class XAt>
double dx_feature_of(const XAt& x_at, std::size_t i, double period, double window, double slope_span) {
  const std::size_t back = dx_samples_back(period, window, slope_span);
  if (!(slope_span > 0.0)) return x_at(i) - x_at(i - back);
  const numeric::LineFit f = numeric::fit_line(
      back + 1, [](std::size_t k) { return static_cast<double>(k); },
      [&](std::size_t k) { return x_at(i - back + k); });
  return f.slope * (window / period);  // m per sample, times the window's samples
}

/// Gating of the ensemble: regime = 0 (low) if value < thresholds[0],
/// 1 (mid) if < thresholds[1], else 2 (high). `variable` names the input the
/// rule reads: "pn" (cap pressure, default: terciles of the training set's
/// load), "T", "qs".
struct RegimeRule {
  std::string variable = "pn";
  std::array<double, 2> thresholds{0.0, 0.0};
  int regime(const Features& f) const;
};

struct Ensemble {
  RegimeRule rule;
  std::array<Cascade, 3> members;  ///< low, mid, high
};

/// Single BP network (paper Table 2): the same external inputs at t0
/// (pn, pr, dp, T, qs, dx, x0, t1) straight to x1.
inline constexpr int kSingleInputs = 8;
/// The single network on the cascade's raw inputs (train --single-inputs
/// cascade): the same without the measured flow (pn, pr, dp, T, dx, x0, t1),
/// so that single network and cascade differ in architecture only.
inline constexpr int kSingleInputsNoFlow = 7;

/// Physics and kinematic baselines, fitted on training strokes.
struct Baselines {
  int kinematic_n = 5;                           ///< samples in the least-squares speed fit
  double eq17_k1 = 0, eq17_k2 = 0, eq17_eb = 0;  ///< identified eq. 17 parameters (SI)
};

/// Range of each raw input seen in training (for out-of-envelope flags).
struct Envelope {
  std::vector<std::string> names;  ///< pn, pr, qs, T, x, dx
  std::vector<double> lo, hi;
};

struct RigIdentity {
  std::string id;
  double bore = 0, rod = 0, stroke = 0;  ///< m
};

struct Model {
  /// The file's version when loaded (model_file.hpp); files are written at the newest.
  int format_version = 2;
  double horizon = 0.1;         ///< t1 - t0 [s]
  double window = 0.05;         ///< dx feature window [s]
  double stride = 0.01;         ///< rows of the stage datasets every stride [s]
  double sample_period = 0.01;  ///< of the campaign it was trained on [s]
  double slope_span = 0.0;      ///< dx by a least-squares slope over this span [s]; 0: two-point (dx_feature)
  RigIdentity rig;
  Cascade cascade;
  Ensemble ensemble;
  bool has_ensemble = false;
  ScaledNet single_bp;
  bool has_single_bp = false;
  Baselines baselines;
  Envelope envelope;
  std::string trainer;       ///< "paper" or "lm"
  std::string best;          ///< name of the model chosen on validation strokes
  std::string summary_json;  ///< training data summary, picks, CV curves, metrics (JSON text)
};

}  // namespace hydrocast::predict
