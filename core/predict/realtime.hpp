// SPDX-License-Identifier: GPL-3.0-or-later
// Real-time inference of a HydroCast model: the whole cascade of docs/method.md
// section 2 with the ensemble's regime gating, from one set of sensor
// readings, without allocating, throwing or locking.
//
// Everything that can fail or allocate happens in the constructor: the
// networks are copied into one contiguous parameter block laid out for the
// kernel, the regime rule and the envelope become indices into Features, and
// the kernel variant is chosen once. predict() then only reads that block
// and fixed-size stack buffers.
//
// Compiled form of a network: each layer's units in blocks of 4 (padded with
// zero units); a block is its 4 biases followed, for each input, by the 4
// weights of that input side by side, so the kernel does one 4-wide
// multiply-add per input.
//  - Fast mode: the input scaler is folded into the first layer (w / range,
//    bias minus w * min / range; a fixed column gets weight 0, so a
//    non-finite reading still gives NaN), the model's constant input of each
//    stage (the window dt of stage 1, the horizon t1 of stages 2 and 3) into
//    its biases, and the output scaler into a linear output layer (w * range,
//    min plus bias * range); the sums run in four partial sums.
//  - Exact mode: the scalers stay separate ((x - min) / range before, min +
//    y * range after) and each sum runs in the order of the inputs, as in the
//    training code's networks, so that the outputs equal Mlp::forward_one with
//    the scalers bit for bit (tested). Folding would change the rounding by a
//    few units in the last place, which the outputs that are themselves small
//    differences (x1 - x0, dp1) magnify.
//
// Kernels, chosen in the constructor:
//  - AVX2 + FMA (__builtin_cpu_supports), compiled for that target only in
//    its own functions, so the release build needs no -march flag. Every
//    layer with at most kMaxSizedUnits inputs and units runs a layer kernel
//    instantiated for its sizes (a table of 16 x 4 instantiations per mode
//    and activation, picked when the model loads: Layer::run); wider layers
//    run the kernel of runtime sizes. The fast mode runs the paper's shapes
//    (5-12-1, 6-9-10-5, 8-8-1) fully unrolled, hidden values in registers,
//    and the shapes training searches (hidden layers of up to 16 units) as
//    one fused chain of logistic layers (Fused);
//  - a portable scalar kernel (x86-64 baseline and other CPUs), tested
//    against the vector one.
//
// Two exponentials (ExpMode):
//  - Exact: nn::logistic_exp, the exponential of core/nn's logistic units
//    (range reduction and a degree-13 polynomial with every product rounded
//    before the addition), 4 lanes at a time in the AVX2 kernel with the same
//    bits as the scalar function, so the outputs equal those of the training
//    code's single-sample inference exactly. Comparisons with FANN and the
//    exported C use this mode.
//  - Fast: the scalers folded into the weights (above), and every logistic
//    layer's weights and bias scaled by -log2 e, so that a unit is
//    1 / (1 + 2^u) with fast_pow2(): the same degree-13 polynomial in
//    Estrin's scheme with fused multiply-adds, 4 lanes at a time in the AVX2
//    kernel, without the reduction's products (no multiply by log2 e, no
//    split ln 2, no sign flip on the path of a unit). Relative error of
//    fast_pow2 against std::exp2 at most kFastExpMaxRelError on
//    [-1021, 1022] (tested); the
//    outputs of the whole cascade are within 1e-6 relative of the exact mode
//    (tested; measured of the order of 1e-11). The application's live
//    predictions use this mode (latency.hpp, kAppExpMode).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "predict/model.hpp"

namespace hydrocast::predict {

enum class ExpMode { Exact, Fast };

/// Bound of |fast_pow2(u) / std::exp2(u) - 1| for u in [-1021, 1022], both
/// kernels (the polynomial's truncation is below 1e-17; the rest is rounding).
inline constexpr double kFastExpMaxRelError = 6e-16;

/// 2^u, the fast mode's exponential (its logistic layers carry the factor
/// -log2 e in their weights, so a unit is 1 / (1 + 2^u)): u = n + f with n the
/// nearest integer, |f| <= 1/2, 2^f by the degree-13 Taylor polynomial of
/// exp(f ln 2), times 2^n built in the exponent bits; u clamped to
/// [-1021, 1022] (NaN stays NaN). Relative error against std::exp2 at most
/// kFastExpMaxRelError there (tested). simd = true: the AVX2 + FMA lane code
/// the predictor uses, when the CPU has it; false: the portable kernel's.
double fast_pow2(double u, bool simd = true) noexcept;

/// The exact mode's exponential: nn::logistic_exp (core/nn's), computed by the
/// AVX2 kernel's lane code when simd is true and the CPU has it, else by the
/// scalar function; both give the same bits (tested).
double exact_exp(double x, bool simd = true) noexcept;

/// True when this CPU runs the AVX2 + FMA kernel.
bool simd_available() noexcept;

/// The raw inputs the envelope flags, in this order (Features' fields).
inline constexpr int kEnvelopeInputs = 6;
inline constexpr std::array<const char*, kEnvelopeInputs> kEnvelopeNames{"pn", "pr", "qs", "T", "x", "dx"};

struct Prediction {
  double x1 = 0;                      ///< predicted displacement one horizon ahead [m]
  double qs = 0;                      ///< stage 1: estimated flow at t0 [m^3/s]
  std::array<double, 5> state{};      ///< stage 2: pn1, pr1, dp1, T1, Qs1 at t1
  int regime = -1;                    ///< ensemble member used (0 low, 1 mid, 2 high), -1 without ensemble
  std::uint32_t out_of_envelope = 0;  ///< bit i set: input kEnvelopeNames[i] outside the training range
  /// Per input: 0 inside the range, value - hi above it, value - lo (negative)
  /// below it, NaN for a non-finite reading (also flagged).
  std::array<double, kEnvelopeInputs> excess{};
  bool in_envelope() const { return out_of_envelope == 0; }
};

/// Compile-time capacity of one network in the predictor.
inline constexpr int kMaxUnits = 64;        ///< units per layer (and inputs)
inline constexpr int kMaxWeightLayers = 5;  ///< hidden layers + output
/// Layers with at most this many inputs and units run a kernel instantiated
/// for their sizes (RealtimePredictor::Layer::run).
inline constexpr int kMaxSizedUnits = 16;

class RealtimePredictor {
 public:
  /// Throws std::invalid_argument if a network exceeds the capacity above or
  /// the envelope names an unknown input. simd = false forces the portable
  /// kernel (for tests and comparisons); true picks AVX2 + FMA when the CPU
  /// has it.
  explicit RealtimePredictor(const Model& m, ExpMode mode = ExpMode::Exact, bool simd = true);

  /// The cascade (the ensemble member chosen by the regime rule if the model
  /// has an ensemble) on one set of readings. Allocation-free, noexcept.
  Prediction predict(const Features& f) const noexcept;
  /// Envelope flags alone (also filled in by predict()).
  void check_envelope(const Features& f, Prediction& p) const noexcept;

  ExpMode mode() const { return mode_; }
  /// True when predict() runs the AVX2 + FMA kernel.
  bool simd() const { return simd_; }
  bool has_ensemble() const { return has_ensemble_; }
  double horizon() const { return horizon_; }
  /// Layers (over all cascades) that run a kernel instantiated for their
  /// sizes; 0 in the portable kernel.
  int sized_layer_count() const noexcept;
  /// Networks (over all cascades) that run a whole-network kernel.
  int whole_net_count() const noexcept;
  /// Cascades (the single one or the ensemble's members) that run as one
  /// fused chain (Fused); 0 in the exact mode and the portable kernel.
  int fused_cascade_count() const noexcept;

  // Compiled form, public for the kernels.
  /// A layer kernel for sizes fixed at compile time: reads the layer's
  /// parameter blocks from `blocks` and its inputs from `in`, writes its
  /// units (rounded up to a multiple of 4) to `out`.
  using LayerKernel = void (*)(const double* blocks, const double* in, double* out) noexcept;
  struct Layer {
    int n_in = 0, n_out = 0, blocks = 0;  ///< blocks = ceil(n_out / 4)
    bool sigmoid = true;
    /// Offset into params of block 0; block i starts at w + i * (4 + 4 * n_in):
    /// 4 biases, then n_in groups of 4 weights.
    std::size_t w = 0;
    /// The vector kernel instantiated for this layer's sizes (both up to
    /// kMaxSizedUnits), chosen when the model loads; null: the kernel of
    /// runtime sizes (and always in the portable kernel).
    LayerKernel run = nullptr;
  };
  struct Net;
  /// A whole-network kernel for sizes fixed at compile time (the fast mode's,
  /// hidden values in registers): x the stage's inputs, y its outputs.
  using NetKernel = void (*)(const Net& n, const double* params, const double* x, double* y) noexcept;
  struct Net {
    /// Chosen when the model loads for one or two hidden layers of 4, 8, 12
    /// or 16 units (fast mode, AVX2); null: layer after layer.
    NetKernel run = nullptr;
    /// n_in: inputs the first layer reads (in the fast mode the stage's inputs
    /// without its constant last one, which is folded into the biases).
    int n_in = 0, n_out = 0, n_layers = 0;
    int residual = -1;          ///< >= 0: raw input added to output 0 (ScaledNet::residual_input)
    bool residual_all = false;  ///< raw input k added to output k (ScaledNet::residual_all)
    /// Input scaler and constant input folded into the first layer (fast
    /// mode); else x' = (x - min) / range first (fixed column: range +inf).
    bool in_folded = true;
    bool out_folded = true;  ///< output scaler folded into the last layer; else y = min + y' * range
    std::array<Layer, kMaxWeightLayers> layers{};
    std::array<double, kMaxUnits> in_min{}, in_range{};
    std::array<double, kMaxUnits> out_min{}, out_range{};
  };
  /// The fast mode's cascade as one chain of logistic layers (AVX2 kernel):
  /// stage 1's linear output layer is folded into stage 2's first layer and
  /// stage 2's into stage 3's, so that the next stage reads the previous
  /// stage's last hidden units directly; qs and the state are computed beside
  /// the chain, off its critical path. Chosen when the model loads for linear
  /// outputs and hidden layers of at most kMaxSizedUnits units, one in stages
  /// 1 and 3, one or two in stage 2 (the shapes training searches); a layer
  /// after a hidden layer whose width is not a multiple of 4 reads the padding
  /// units too, with weight 0.
  struct Fused {
    bool on = false;
    /// f1: stage 1's hidden layers over (pn, T, dp, dx), its output h1.
    /// f2: stage 2's hidden layers, the first over (pn, pr, dp, T, h1).
    /// f3: stage 3 over (pn, pr, dp, T, qs, x, h2), its output x1.
    Net f1, f2, f3;
    Layer q1;                      ///< stage 1's output layer on h1: qs
    Layer o2;                      ///< stage 2's output layer on h2 (before its residual inputs)
    bool o2_residual_all = false;  ///< stage 2's residual inputs (pn, pr, dp, T, qs) added to o2
  };
  struct CompiledCascade {
    Net s1, s2, s3;
    double dx_gain = 0.0;  ///< Cascade::stage3_dx_gain, added to x1 after the kernel
    Fused fused;
  };
  using Kernel = void (*)(const CompiledCascade&, const double* params, const Features&, double horizon,
                          double window, Prediction&) noexcept;

 private:
  ExpMode mode_;
  bool simd_ = false;
  Kernel kernel_ = nullptr;
  double horizon_ = 0, window_ = 0;
  bool has_ensemble_ = false;
  int rule_field_ = 0;  // index into the Features fields (pn, pr, qs, temp, x, dx)
  double th0_ = 0, th1_ = 0;
  std::array<CompiledCascade, 4> cascades_{};  // [0] the single cascade, [1..3] ensemble members
  // Range of each input, (-inf, +inf) for one the envelope does not name;
  // padded to 8 for the vector check.
  std::array<double, 8> env_lo_{}, env_hi_{};
  std::vector<double> params_;  // sized once in the constructor
};

/// Computes the window feature dx = x(t0) - x(t0 - window) from a stream of
/// samples at a fixed period, with a ring buffer sized in the constructor.
class FeatureStream {
 public:
  /// window / sample_period must be close to an integer >= 1 (rel. 1e-6);
  /// throws std::invalid_argument otherwise.
  FeatureStream(double window, double sample_period);
  /// Adds one sample; returns true and fills `out` once a full window is
  /// available. Allocation-free.
  bool push(double pn, double pr, double qs, double temp, double x, Features& out) noexcept;
  void reset() noexcept;
  int lag() const { return lag_; }

 private:
  int lag_;
  std::vector<double> ring_;
  std::size_t head_ = 0, count_ = 0;
};

}  // namespace hydrocast::predict
