// SPDX-License-Identifier: GPL-3.0-or-later
#include "predict/realtime.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#include "nn/logistic_exp.hpp"
#include "nn/mlp.hpp"

namespace hydrocast::predict {
namespace {

using Net = RealtimePredictor::Net;
using Layer = RealtimePredictor::Layer;
using CompiledCascade = RealtimePredictor::CompiledCascade;
using Fused = RealtimePredictor::Fused;

#define HC_INLINE inline __attribute__((always_inline))

// The constants of core/nn's logistic_exp, which the exact mode reproduces
// lane by lane; the fast mode's 2^u (below) shares its polynomial's degree,
// scheme and shift.
using nn::exp_detail::kC;
using nn::exp_detail::kExpHi;
using nn::exp_detail::kExpLo;
using nn::exp_detail::kLn2Hi;
using nn::exp_detail::kLn2Lo;
using nn::exp_detail::kLog2e;
using nn::exp_detail::kShift;

std::size_t block_stride(const Layer& L) { return 4 + 4 * static_cast<std::size_t>(L.n_in); }

// The fast mode's exponential 2^u (its logistic layers' weights carry the
// factor -log2 e, compile_net, so a unit is 1 / (1 + 2^u)): u = n + f with n the
// nearest integer (exact: u - n needs no rounding) and |f| <= 1/2, 2^f =
// exp(f ln 2) by the same degree-13 polynomial with the coefficients
// (ln 2)^k / k!, times 2^n in the exponent bits. No multiply by log2 e, no
// split ln 2 product and no sign flip on the path of the unit.
constexpr std::array<double, 14> pow2_coefficients() {
  std::array<double, 14> c{};
  long double v = 1.0L;
  for (int k = 0; k < 14; ++k) {
    c[static_cast<std::size_t>(k)] = static_cast<double>(v);
    v = v * 0.693147180559945309417232121458176568L / (k + 1);
  }
  return c;
}
constexpr std::array<double, 14> kC2 = pow2_coefficients();
constexpr double kPow2Lo = -1021.0, kPow2Hi = 1022.0;  // 2^n stays a normal number's exponent
constexpr long double kMinusLog2e = -1.442695040888963407359924681001892137L;

// ---------------------------------------------------------------------------
// Portable kernel.

// c[0] + c[1] r + ... + c[13] r^13 in Estrin's scheme, the same association
// as the AVX2 kernel's (poly13_4).
inline double estrin13(const double* c, double r) noexcept {
  const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const double p01 = c[0] + c[1] * r, p23 = c[2] + c[3] * r, p45 = c[4] + c[5] * r;
  const double p67 = c[6] + c[7] * r, p89 = c[8] + c[9] * r, pab = c[10] + c[11] * r;
  const double pcd = c[12] + c[13] * r;
  const double q0 = p01 + p23 * r2, q1 = p45 + p67 * r2, q2 = p89 + pab * r2;
  const double s0 = q0 + q1 * r4, s1 = q2 + pcd * r4;
  return s0 + s1 * r8;
}

inline double pow2_portable(double u) noexcept {
  u = u < kPow2Lo ? kPow2Lo : u;
  u = u > kPow2Hi ? kPow2Hi : u;
  const double t = u + kShift;
  const double n = t - kShift;
  const double p = estrin13(kC2.data(), u - n);
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(t);
  return p * std::bit_cast<double>((bits << 52) + (std::uint64_t{1023} << 52));
}

template <ExpMode M>
inline double sigmoid_portable(double z) noexcept {
  if constexpr (M == ExpMode::Exact) {
    return nn::logistic(z);  // exactly core/nn's unit
  } else {
    return 1.0 / (1.0 + pow2_portable(z));  // z carries the factor -log2 e (compile_net)
  }
}

template <ExpMode M>
void net_portable(const Net& n, const double* params, const double* x, double* y) noexcept {
  alignas(64) double bufa[kMaxUnits + 4];
  alignas(64) double bufb[kMaxUnits + 4];
  alignas(64) double scaled[kMaxUnits];
  const double* in = x;
  if (!n.in_folded) {
    // Exactly the scaler's (x - min) / (max - min); a fixed column has an
    // infinite range and becomes 0.
    for (int i = 0; i < n.n_in; ++i) {
      const auto c = static_cast<std::size_t>(i);
      scaled[i] = (x[i] - n.in_min[c]) / n.in_range[c];
    }
    in = scaled;
  }
  double* out = bufa;
  for (int l = 0; l < n.n_layers; ++l) {
    const Layer& L = n.layers[static_cast<std::size_t>(l)];
    const double* blk = params + L.w;
    for (int ib = 0; ib < L.blocks; ++ib, blk += block_stride(L)) {
      // As Eigen's matrix-vector product in core/nn: the products summed in
      // the order of j, then the bias added.
      double acc[4] = {0, 0, 0, 0};
      for (int j = 0; j < L.n_in; ++j) {
        const double aj = in[j];
        for (int k = 0; k < 4; ++k) acc[k] += blk[4 + 4 * j + k] * aj;
      }
      for (int k = 0; k < 4; ++k) acc[k] += blk[k];
      for (int k = 0; k < 4; ++k) out[4 * ib + k] = L.sigmoid ? sigmoid_portable<M>(acc[k]) : acc[k];
    }
    in = out;
    out = out == bufa ? bufb : bufa;
  }
  for (int i = 0; i < n.n_out; ++i) {
    const auto c = static_cast<std::size_t>(i);
    y[i] = n.out_folded ? in[i] : n.out_min[c] + in[i] * n.out_range[c];
  }
  if (n.residual >= 0) y[0] += x[n.residual];
  if (n.residual_all)
    for (int i = 0; i < n.n_out; ++i) y[i] += x[i];
}

template <ExpMode M>
void cascade_portable(const CompiledCascade& c, const double* params, const Features& f, double horizon,
                      double window, Prediction& p) noexcept {
  const double dp = f.pn - f.pr;
  const double in1[5] = {f.pn, f.temp, dp, f.dx, window};
  double qs = 0;
  net_portable<M>(c.s1, params, in1, &qs);
  const double in2[6] = {f.pn, f.pr, dp, f.temp, qs, horizon};
  double s[5];
  net_portable<M>(c.s2, params, in2, s);
  const double in3[8] = {s[0], s[1], s[2], s[3], s[4], s[0] - f.pn, f.x, horizon};
  double x1 = 0;
  net_portable<M>(c.s3, params, in3, &x1);
  p.qs = qs;
  for (int i = 0; i < 5; ++i) p.state[static_cast<std::size_t>(i)] = s[i];
  p.x1 = x1;
}

// ---------------------------------------------------------------------------
// AVX2 + FMA kernel. Every function here is compiled for that target alone
// and only called after __builtin_cpu_supports said so.

#if defined(__x86_64__) && defined(__GNUC__)
#define HC_HAVE_AVX2_KERNEL 1
#define HC_AVX2 __attribute__((target("avx2,fma")))

// c[k] + c[k + 1] * r
HC_AVX2 HC_INLINE __m256d coef_pair(const double* c, __m256d r, int k) noexcept {
  return _mm256_fmadd_pd(_mm256_set1_pd(c[k + 1]), r, _mm256_set1_pd(c[k]));
}

// estrin13 on 4 lanes with fused multiply-adds.
HC_AVX2 HC_INLINE __m256d poly13_4(const double* c, __m256d r) noexcept {
  const __m256d r2 = _mm256_mul_pd(r, r), r4 = _mm256_mul_pd(r2, r2), r8 = _mm256_mul_pd(r4, r4);
  const __m256d q0 = _mm256_fmadd_pd(coef_pair(c, r, 2), r2, coef_pair(c, r, 0));
  const __m256d q1 = _mm256_fmadd_pd(coef_pair(c, r, 6), r2, coef_pair(c, r, 4));
  const __m256d q2 = _mm256_fmadd_pd(coef_pair(c, r, 10), r2, coef_pair(c, r, 8));
  const __m256d s0 = _mm256_fmadd_pd(q1, r4, q0);
  const __m256d s1 = _mm256_fmadd_pd(coef_pair(c, r, 12), r4, q2);
  return _mm256_fmadd_pd(s1, r8, s0);
}

// p * 2^n with n in the low bits of t (t = n + kShift), plus 1 if PlusOne.
template <bool PlusOne>
HC_AVX2 HC_INLINE __m256d scale_by_2n(__m256d p, __m256d t) noexcept {
  // t's low bits hold n: shifted into the exponent field, plus the bias.
  const __m256i e = _mm256_add_epi64(_mm256_slli_epi64(_mm256_castpd_si256(t), 52),
                                     _mm256_set1_epi64x(std::int64_t{1023} << 52));
  if constexpr (PlusOne) {
    return _mm256_fmadd_pd(p, _mm256_castsi256_pd(e), _mm256_set1_pd(1.0));
  } else {
    return _mm256_mul_pd(p, _mm256_castsi256_pd(e));
  }
}

// 2^u on 4 lanes (pow2_portable's steps with fused multiply-adds); PlusOne:
// 1 + 2^u.
template <bool PlusOne = false>
HC_AVX2 HC_INLINE __m256d pow2_4(__m256d u) noexcept {
  u = _mm256_min_pd(_mm256_set1_pd(kPow2Hi), _mm256_max_pd(_mm256_set1_pd(kPow2Lo), u));
  const __m256d shift = _mm256_set1_pd(kShift);
  const __m256d t = _mm256_add_pd(u, shift);
  const __m256d r = _mm256_sub_pd(u, _mm256_sub_pd(t, shift));
  return scale_by_2n<PlusOne>(poly13_4(kC2.data(), r), t);
}

// Keeps the compiler from fusing a product with the following addition (the
// exact mode rounds both, as the training code's build does).
HC_AVX2 HC_INLINE __m256d no_contract(__m256d v) noexcept {
  asm("" : "+x"(v));
  return v;
}

// kC[k] + kC[k + 1] * r, product rounded first.
HC_AVX2 HC_INLINE __m256d coef_pair_exact(__m256d r, int k) noexcept {
  return _mm256_add_pd(_mm256_set1_pd(kC[k]), no_contract(_mm256_mul_pd(_mm256_set1_pd(kC[k + 1]), r)));
}

// nn::logistic_exp on 4 lanes: the same IEEE operations in the same order,
// no fused multiply-add, so each lane has the bits of the scalar function.
// The clamp is not on the path of the result: lanes outside [lo, hi] get the
// function's constant values there by a blend at the end (NaN compares false
// and stays NaN through the core).
HC_AVX2 HC_INLINE __m256d exp4_exact(__m256d x) noexcept {
  using nn::exp_detail::kExpAtHi;
  using nn::exp_detail::kExpAtLo;
  const __m256d below = _mm256_cmp_pd(x, _mm256_set1_pd(kExpLo), _CMP_LT_OQ);
  const __m256d above = _mm256_cmp_pd(x, _mm256_set1_pd(kExpHi), _CMP_GT_OQ);
  const __m256d shift = _mm256_set1_pd(kShift);
  const __m256d t = _mm256_add_pd(no_contract(_mm256_mul_pd(x, _mm256_set1_pd(kLog2e))), shift);
  const __m256d n = _mm256_sub_pd(t, shift);
  const __m256d r = _mm256_sub_pd(_mm256_sub_pd(x, no_contract(_mm256_mul_pd(n, _mm256_set1_pd(kLn2Hi)))),
                                  no_contract(_mm256_mul_pd(n, _mm256_set1_pd(kLn2Lo))));
  const __m256d r2 = _mm256_mul_pd(r, r), r4 = _mm256_mul_pd(r2, r2), r8 = _mm256_mul_pd(r4, r4);
  const __m256d q0 =
      _mm256_add_pd(coef_pair_exact(r, 0), no_contract(_mm256_mul_pd(coef_pair_exact(r, 2), r2)));
  const __m256d q1 =
      _mm256_add_pd(coef_pair_exact(r, 4), no_contract(_mm256_mul_pd(coef_pair_exact(r, 6), r2)));
  const __m256d q2 =
      _mm256_add_pd(coef_pair_exact(r, 8), no_contract(_mm256_mul_pd(coef_pair_exact(r, 10), r2)));
  const __m256d s0 = _mm256_add_pd(q0, no_contract(_mm256_mul_pd(q1, r4)));
  const __m256d s1 = _mm256_add_pd(q2, no_contract(_mm256_mul_pd(coef_pair_exact(r, 12), r4)));
  const __m256d p = _mm256_add_pd(s0, no_contract(_mm256_mul_pd(s1, r8)));
  const __m256i e = _mm256_add_epi64(_mm256_slli_epi64(_mm256_castpd_si256(t), 52),
                                     _mm256_set1_epi64x(std::int64_t{1023} << 52));
  const __m256d y = _mm256_mul_pd(p, _mm256_castsi256_pd(e));
  return _mm256_blendv_pd(_mm256_blendv_pd(y, _mm256_set1_pd(kExpAtLo), below), _mm256_set1_pd(kExpAtHi),
                          above);
}

template <ExpMode M>
HC_AVX2 HC_INLINE __m256d sigmoid4(__m256d z) noexcept {
  const __m256d one = _mm256_set1_pd(1.0);
  if constexpr (M == ExpMode::Exact) {
    // 1 / (1 + exp(-z)), as nn::logistic: -z flips the sign bit.
    const __m256d neg = _mm256_xor_pd(z, _mm256_set1_pd(-0.0));
    return _mm256_div_pd(one, _mm256_add_pd(one, exp4_exact(neg)));
  } else {
    return _mm256_div_pd(one, pow2_4<true>(z));  // z carries the factor -log2 e (compile_net)
  }
}

HC_AVX2 HC_INLINE __m256d term(const double* w, const double* in, int j) noexcept {
  return _mm256_mul_pd(_mm256_loadu_pd(w + 4 * j), _mm256_broadcast_sd(in + j));
}
HC_AVX2 HC_INLINE __m256d term_add(const double* w, const double* in, int j, __m256d a) noexcept {
  return _mm256_fmadd_pd(_mm256_loadu_pd(w + 4 * j), _mm256_broadcast_sd(in + j), a);
}

// One block of 4 units: bias + sum_j w_j * in[j]. Exact mode: one sum in
// the order of j, as core/nn; fast mode: four partial sums (a shorter chain).
template <ExpMode M, int NIn, bool LateLast = false>
HC_AVX2 HC_INLINE __m256d block_sum(const double* blk, const double* in, int n_in) noexcept {
  if constexpr (M == ExpMode::Fast && LateLast && NIn > 1) {
    // The last input is ready after the others (stage 2's qs): its term goes
    // on top of the sum of the rest, one multiply-add after it arrives.
    return term_add(blk + 4, in, NIn - 1, block_sum<M, NIn - 1>(blk, in, NIn - 1));
  }
  const int n = NIn > 0 ? NIn : n_in;
  const double* w = blk + 4;
  if constexpr (M == ExpMode::Exact) {
    // As Eigen's matrix-vector product in core/nn: the products summed in the
    // order of j from the first, then the bias added; no fused multiply-add.
    __m256d a = no_contract(term(w, in, 0));
    for (int j = 1; j < n; ++j) a = _mm256_add_pd(a, no_contract(term(w, in, j)));
    return _mm256_add_pd(a, _mm256_loadu_pd(blk));
  }
  __m256d a0 = term_add(w, in, 0, _mm256_loadu_pd(blk));
  if (n == 1) return a0;
  __m256d a1 = term(w, in, 1);
  if (n == 2) return _mm256_add_pd(a0, a1);
  __m256d a2 = term(w, in, 2);
  if (n == 3) return _mm256_add_pd(_mm256_add_pd(a0, a1), a2);
  __m256d a3 = term(w, in, 3);
  int j = 4;
  for (; j + 4 <= n; j += 4) {
    a0 = term_add(w, in, j, a0);
    a1 = term_add(w, in, j + 1, a1);
    a2 = term_add(w, in, j + 2, a2);
    a3 = term_add(w, in, j + 3, a3);
  }
  if (j < n) a0 = term_add(w, in, j, a0);
  if (j + 1 < n) a1 = term_add(w, in, j + 1, a1);
  if (j + 2 < n) a2 = term_add(w, in, j + 2, a2);
  return _mm256_add_pd(_mm256_add_pd(a0, a1), _mm256_add_pd(a2, a3));
}

// One layer; NIn, NOut > 0 fix the sizes at compile time, 0 reads them from L.
// Sig: 1 sigmoid units, -1 as L says.
template <ExpMode M, int NIn, int NOut, int Sig = -1, bool LateLast = false>
HC_AVX2 HC_INLINE void dense(const Layer& L, const double* params, const double* in, double* out) noexcept {
  const int n_in = NIn > 0 ? NIn : L.n_in;
  const int n_out = NOut > 0 ? NOut : L.n_out;
  const int blocks = (n_out + 3) / 4;
  const std::size_t stride = 4 + 4 * static_cast<std::size_t>(n_in);
  const double* blk = params + L.w;
  for (int ib = 0; ib < blocks; ++ib, blk += stride) {
    __m256d z = block_sum<M, NIn, LateLast>(blk, in, n_in);
    if (Sig == 1 || (Sig < 0 && L.sigmoid)) z = sigmoid4<M>(z);
    _mm256_storeu_pd(out + 4 * ib, z);
  }
}

// x[0..3] by four 8-byte loads: the stage's inputs come from different
// earlier stores (the previous stage's 4-wide outputs, its residual, the
// constant inputs), and one 32-byte load across them could not take its data
// from the store buffer: it would wait until they reach the cache, about
// 20 ns per prediction. (The barrier keeps the compiler from merging the
// loads.)
HC_AVX2 HC_INLINE double separate(double v) noexcept {
  asm("" : "+x"(v));
  return v;
}
HC_AVX2 HC_INLINE __m256d load4_separately(const double* x) noexcept {
  const double a = separate(x[0]), b = separate(x[1]), c = separate(x[2]), d = separate(x[3]);
  return _mm256_set_pd(d, c, b, a);
}

// Output scaling when not folded, and the residual input. y holds the last
// layer's values (padded to a multiple of 4).
HC_AVX2 HC_INLINE void finish(const Net& n, const double* x, double* y) noexcept {
  if (!n.out_folded) {
    // min + y * range, rounded as the scaler's inverse_value (no fusing).
    for (int i = 0; i < n.n_out; i += 4) {
      const auto c = static_cast<std::size_t>(i);
      const __m256d t = no_contract(_mm256_mul_pd(_mm256_loadu_pd(y + i), _mm256_loadu_pd(&n.out_range[c])));
      _mm256_storeu_pd(y + i, _mm256_add_pd(_mm256_loadu_pd(&n.out_min[c]), t));
    }
  }
  if (n.residual >= 0) y[0] += x[n.residual];
  if (n.residual_all) {
    // 4 lanes at a time while whole (y's lanes come from one 4-wide store,
    // so the load is forwarded; a load of x across its last block's separate
    // stores would not be), then one by one.
    int i = 0;
    for (; i + 4 <= n.n_out; i += 4)
      _mm256_storeu_pd(y + i, _mm256_add_pd(_mm256_loadu_pd(y + i), load4_separately(x + i)));
    for (; i < n.n_out; ++i) y[i] += x[i];
  }
}

// The exact mode's input scaling, exactly the scaler's (x - min) / (max - min)
// (a fixed column has an infinite range and becomes 0). x holds the stage's
// inputs padded to a multiple of 4.
HC_AVX2 HC_INLINE const double* scale_inputs(const Net& n, const double* x, double* buf) noexcept {
  if (n.in_folded) return x;
  for (int i = 0; i < n.n_in; i += 4) {
    const auto c = static_cast<std::size_t>(i);
    _mm256_store_pd(buf + i,
                    _mm256_div_pd(_mm256_sub_pd(load4_separately(x + i), _mm256_loadu_pd(&n.in_min[c])),
                                  _mm256_loadu_pd(&n.in_range[c])));
  }
  return buf;
}

// Any shape: layer after layer through two stack buffers, each layer by the
// kernel instantiated for its sizes (Layer::run) or, beyond those, by the
// kernel of runtime sizes.
template <ExpMode M>
HC_AVX2 HC_INLINE void net_any(const Net& n, const double* params, const double* x, double* y) noexcept {
  alignas(64) double bufa[kMaxUnits + 4];
  alignas(64) double bufb[kMaxUnits + 4];
  alignas(64) double scaled[kMaxUnits + 4];
  const double* in = scale_inputs(n, x, scaled);
  double* out = bufa;
  for (int l = 0; l < n.n_layers; ++l) {
    const Layer& L = n.layers[static_cast<std::size_t>(l)];
    double* dst = l == n.n_layers - 1 ? y : out;
    if (L.run != nullptr) {
      L.run(params + L.w, in, dst);
    } else {
      dense<M, 0, 0>(L, params, in, dst);
    }
    in = dst;
    out = out == bufa ? bufb : bufa;
  }
  finish(n, x, y);
}

// A network by its whole-network kernel if it has one, else layer by layer.
template <ExpMode M>
HC_AVX2 HC_INLINE void run_net(const Net& n, const double* params, const double* x, double* y) noexcept {
  if (n.run != nullptr) {
    n.run(n, params, x, y);
  } else {
    net_any<M>(n, params, x, y);
  }
}

// Fixed shapes: sizes and input indices known at compile time, so a hidden
// layer's values stay in registers and the next layer broadcasts their lanes
// (no round trip through memory between layers).
struct MemIn {
  const double* p;
};
struct RegIn {
  const __m256d* v;
};
struct MemOut {
  double* p;
};
struct RegOut {
  __m256d* v;
};

template <int J>
HC_AVX2 HC_INLINE __m256d bcast(MemIn s) noexcept {
  return _mm256_broadcast_sd(s.p + J);
}
template <int J>
HC_AVX2 HC_INLINE __m256d bcast(RegIn s) noexcept {
  return _mm256_permute4x64_pd(s.v[J / 4], (J % 4) * 0x55);
}
HC_AVX2 HC_INLINE void put(MemOut d, int ib, __m256d z) noexcept { _mm256_storeu_pd(d.p + 4 * ib, z); }
HC_AVX2 HC_INLINE void put(RegOut d, int ib, __m256d z) noexcept { d.v[ib] = z; }

template <int J, class Src>
HC_AVX2 HC_INLINE __m256d tmul(const double* w, Src s) noexcept {
  return _mm256_mul_pd(_mm256_loadu_pd(w + 4 * J), bcast<J>(s));
}
template <int J, class Src>
HC_AVX2 HC_INLINE __m256d tfma(const double* w, Src s, __m256d a) noexcept {
  return _mm256_fmadd_pd(_mm256_loadu_pd(w + 4 * J), bcast<J>(s), a);
}

// Exact mode: the products in the order of j, unfused (as block_sum).
template <int J, int N, class Src>
HC_AVX2 HC_INLINE __m256d seq_sum(const double* w, Src s, __m256d a) noexcept {
  if constexpr (J >= N) {
    return a;
  } else {
    return seq_sum<J + 1, N>(w, s, _mm256_add_pd(a, no_contract(tmul<J>(w, s))));
  }
}

// Fast mode: four partial sums, term j into sum j % 4 (as block_sum).
template <int J, int N, class Src>
HC_AVX2 HC_INLINE void part_sum(const double* w, Src s, __m256d (&a)[4]) noexcept {
  if constexpr (J < N) {
    a[J % 4] = tfma<J>(w, s, a[J % 4]);
    part_sum<J + 1, N>(w, s, a);
  }
}

template <ExpMode M, int N, bool LateLast, class Src>
HC_AVX2 HC_INLINE __m256d block_sum_fixed(const double* blk, Src s) noexcept {
  const double* w = blk + 4;
  if constexpr (M == ExpMode::Exact) {
    return _mm256_add_pd(seq_sum<1, N>(w, s, no_contract(tmul<0>(w, s))), _mm256_loadu_pd(blk));
  } else if constexpr (LateLast && N > 1) {
    return tfma<N - 1>(w, s, block_sum_fixed<M, N - 1, false>(blk, s));
  } else {
    __m256d a[4] = {tfma<0>(w, s, _mm256_loadu_pd(blk)), _mm256_setzero_pd(), _mm256_setzero_pd(),
                    _mm256_setzero_pd()};
    if constexpr (N > 1) a[1] = tmul<1>(w, s);
    if constexpr (N > 2) a[2] = tmul<2>(w, s);
    if constexpr (N > 3) a[3] = tmul<3>(w, s);
    part_sum<4, N>(w, s, a);
    if constexpr (N == 1) return a[0];
    if constexpr (N == 2) return _mm256_add_pd(a[0], a[1]);
    if constexpr (N == 3) return _mm256_add_pd(_mm256_add_pd(a[0], a[1]), a[2]);
    if constexpr (N > 3) return _mm256_add_pd(_mm256_add_pd(a[0], a[1]), _mm256_add_pd(a[2], a[3]));
  }
}

// Early inputs of the fused stages 2 (pn, pr, dp, T) and 3 (and qs, x).
constexpr int kChainEarly2 = 4, kChainEarly3 = 6;

// Fast mode, the first layer of a fused chain's stage (Fused): its first E
// inputs are ready early (the sensors, qs), the others (a multiple of 4, the
// previous stage's last hidden units, in memory) arrive last. The early terms
// are summed into one vector before the late ones arrive; each late term then
// goes into one of four partial sums.
template <int E>
HC_AVX2 HC_INLINE __m256d block_sum_split(const double* blk, const double* in, int n_in) noexcept {
  const double* w = blk + 4;
  const MemIn s{in};
  __m256d a[4] = {tfma<0>(w, s, _mm256_loadu_pd(blk)), tmul<1>(w, s), tmul<2>(w, s), tmul<3>(w, s)};
  part_sum<4, E>(w, s, a);
  const __m256d early = _mm256_add_pd(_mm256_add_pd(a[0], a[1]), _mm256_add_pd(a[2], a[3]));
  __m256d t[4] = {term_add(w, in, E, early), term(w, in, E + 1), term(w, in, E + 2), term(w, in, E + 3)};
  for (int j = E + 4; j < n_in; j += 4) {
    t[0] = term_add(w, in, j, t[0]);
    t[1] = term_add(w, in, j + 1, t[1]);
    t[2] = term_add(w, in, j + 2, t[2]);
    t[3] = term_add(w, in, j + 3, t[3]);
  }
  return _mm256_add_pd(_mm256_add_pd(t[0], t[1]), _mm256_add_pd(t[2], t[3]));
}

// The residual inputs of a network whose output scaler is folded, added to
// the output layer's values in registers before they are stored (finish()
// would read them back from memory, add and store again: a round trip
// through the store buffer on the cascade's critical path, once for stage
// 2's change-over-input outputs and once for stage 3's x0). The same
// additions as finish(), so the same bits.
struct FusedResidual {
  const double* all = nullptr;  ///< raw input k added to output k (residual_all); padding lanes get junk
  const double* one = nullptr;  ///< this raw input added to output 0 (residual)
};

// Split > 0: a fused chain's first layer (block_sum_split; NIn is L.n_in).
template <ExpMode M, int NIn, int NOut, bool Hidden, bool LateLast, int Split = 0, class Src, class Dst>
HC_AVX2 HC_INLINE void dense_fixed(const Layer& L, const double* params, Src in, Dst out,
                                   FusedResidual res = {}) noexcept {
  constexpr int blocks = (NOut + 3) / 4;
  const std::size_t stride = 4 + 4 * static_cast<std::size_t>(Split > 0 ? L.n_in : NIn);
  const double* blk = params + L.w;
  for (int ib = 0; ib < blocks; ++ib, blk += stride) {
    __m256d z;
    if constexpr (Split > 0) {
      z = block_sum_split<Split>(blk, in.p, L.n_in);
    } else {
      z = block_sum_fixed<M, NIn, LateLast>(blk, in);
    }
    if (Hidden || L.sigmoid) z = sigmoid4<M>(z);
    if constexpr (!Hidden) {
      if (res.all != nullptr) z = _mm256_add_pd(z, load4_separately(res.all + 4 * ib));
      if (res.one != nullptr && ib == 0) z = _mm256_add_pd(z, _mm256_zextpd128_pd256(_mm_load_sd(res.one)));
    }
    put(out, ib, z);
  }
}

constexpr int kMaxBlocks = kMaxUnits / 4;

// A layer of NIn inputs and Blocks blocks of 4 units, every loop unrolled:
// all blocks' sums first (independent chains the CPU overlaps), then all
// their exponentials, then the stores.
template <ExpMode M, int NIn, bool Sig, int... B>
HC_AVX2 HC_INLINE void layer_blocks(const double* blocks, const double* in, double* out,
                                    std::integer_sequence<int, B...>) noexcept {
  constexpr std::size_t stride = 4 + 4 * static_cast<std::size_t>(NIn);
  __m256d z[sizeof...(B)];
  ((z[B] = block_sum_fixed<M, NIn, false>(blocks + B * stride, MemIn{in})), ...);
  if constexpr (Sig) ((z[B] = sigmoid4<M>(z[B])), ...);
  (_mm256_storeu_pd(out + 4 * B, z[B]), ...);
}

template <ExpMode M, int NIn, int Blocks, bool Sig>
HC_AVX2 void layer_sized(const double* blocks, const double* in, double* out) noexcept {
  layer_blocks<M, NIn, Sig>(blocks, in, out, std::make_integer_sequence<int, Blocks>{});
}

constexpr int kSizedBlocks = (kMaxSizedUnits + 3) / 4;
using LayerKernel = RealtimePredictor::LayerKernel;
using SizedTable = std::array<LayerKernel, static_cast<std::size_t>(kMaxSizedUnits* kSizedBlocks)>;

// Entry (n_in - 1) * kSizedBlocks + blocks - 1.
template <ExpMode M, bool Sig, std::size_t... I>
constexpr SizedTable sized_table(std::index_sequence<I...>) {
  return {&layer_sized<M, static_cast<int>(I) / kSizedBlocks + 1, static_cast<int>(I) % kSizedBlocks + 1,
                       Sig>...};
}

template <ExpMode M, bool Sig>
constexpr SizedTable kSized = sized_table<M, Sig>(std::make_index_sequence<std::tuple_size_v<SizedTable>>{});

LayerKernel sized_kernel(ExpMode mode, const Layer& L) {
  if (L.n_in < 1 || L.n_in > kMaxSizedUnits || L.n_out < 1 || L.n_out > kMaxSizedUnits) return nullptr;
  const auto i = static_cast<std::size_t>((L.n_in - 1) * kSizedBlocks + L.blocks - 1);
  if (mode == ExpMode::Exact)
    return L.sigmoid ? kSized<ExpMode::Exact, true>[i] : kSized<ExpMode::Exact, false>[i];
  return L.sigmoid ? kSized<ExpMode::Fast, true>[i] : kSized<ExpMode::Fast, false>[i];
}

// With the output scaler folded (the fast mode's linear outputs) the residual
// is added in the output layer; otherwise finish() adds it after the scaler.
HC_AVX2 HC_INLINE FusedResidual fused_residual(const Net& n, const double* x) noexcept {
  if (!n.out_folded) return {};
  return {n.residual_all ? x : nullptr, n.residual >= 0 ? x + n.residual : nullptr};
}

template <ExpMode M, bool LateLast, int Split, int Last, int L, int NIn, int NOut>
HC_AVX2 HC_INLINE void layer_fixed(const Net& n, const double* params, const double* x, const double* in,
                                   __m256d (&h)[2][kMaxBlocks], double* y) noexcept {
  const Layer& ly = n.layers[static_cast<std::size_t>(L)];
  constexpr bool hidden = L != Last, late = LateLast && L == 0;
  constexpr int split = L == 0 ? Split : 0;
  if constexpr (L == 0 && L == Last) {
    dense_fixed<M, NIn, NOut, hidden, late, split>(ly, params, MemIn{in}, MemOut{y}, fused_residual(n, x));
  } else if constexpr (L == 0) {
    dense_fixed<M, NIn, NOut, hidden, late, split>(ly, params, MemIn{in}, RegOut{h[0]});
  } else if constexpr (L == Last) {
    dense_fixed<M, NIn, NOut, hidden, late>(ly, params, RegIn{h[(L + 1) & 1]}, MemOut{y},
                                            fused_residual(n, x));
  } else {
    dense_fixed<M, NIn, NOut, hidden, late>(ly, params, RegIn{h[(L + 1) & 1]}, RegOut{h[L & 1]});
  }
}

// Fixed shape W = (inputs, hidden..., outputs), unrolled (Split > 0: the
// first layer's input count is L.n_in, see block_sum_split).
template <ExpMode M, bool LateLast, int Split, int... W, int... L>
HC_AVX2 HC_INLINE void net_fixed_layers(const Net& n, const double* params, const double* x, double* y,
                                        std::integer_sequence<int, L...>) noexcept {
  constexpr int w[] = {W...};
  constexpr int last = static_cast<int>(sizeof...(L)) - 1;
  __m256d h[2][kMaxBlocks];
  alignas(64) double scaled[kMaxUnits + 4];
  const double* in = scale_inputs(n, x, scaled);
  (layer_fixed<M, LateLast, Split, last, L, w[L], w[L + 1]>(n, params, x, in, h, y), ...);
  if (!n.out_folded) finish(n, x, y);  // else the residual is added in the output layer (fused_residual)
}

// LateLast: the last input is computed just before the call (see block_sum).
template <ExpMode M, bool LateLast, int... W>
HC_AVX2 HC_INLINE void net_fixed(const Net& n, const double* params, const double* x, double* y) noexcept {
  net_fixed_layers<M, LateLast, 0, W...>(n, params, x, y,
                                         std::make_integer_sequence<int, sizeof...(W) - 1>{});
}

// Whole-network kernels of the fast mode for hidden layers of whole blocks
// (4, 8, 12 or 16 units): hidden values in registers. Tables by the network's
// inputs (NIn, the constant folded; 0 with Split), whether its last input
// arrives late (LateLast: stage 2's flow), Split (a fused chain's first layer
// of Split early inputs and a runtime count of late ones, block_sum_split) and
// its output width (Out; none when the last hidden layer is the output: the
// chain's f1 and f2).
using NetKernel = RealtimePredictor::NetKernel;

template <bool LateLast, int Split, int... W>
HC_AVX2 void net_whole(const Net& n, const double* params, const double* x, double* y) noexcept {
  net_fixed_layers<ExpMode::Fast, LateLast, Split, W...>(n, params, x, y,
                                                         std::make_integer_sequence<int, sizeof...(W) - 1>{});
}

constexpr int kWholeWidths = kMaxSizedUnits / 4;  // widths 4, 8, 12, 16

template <bool LateLast, int Split, int NIn, int... Out, std::size_t... I>
constexpr std::array<NetKernel, sizeof...(I)> whole_one(std::index_sequence<I...>) {
  return {&net_whole<LateLast, Split, NIn, 4 * (static_cast<int>(I) + 1), Out...>...};
}
template <bool LateLast, int Split, int NIn, int... Out, std::size_t... I>
constexpr std::array<NetKernel, sizeof...(I)> whole_two(std::index_sequence<I...>) {
  return {&net_whole<LateLast, Split, NIn, 4 * (static_cast<int>(I) / kWholeWidths + 1),
                     4 * (static_cast<int>(I) % kWholeWidths + 1), Out...>...};
}

struct WholeTables {
  std::array<NetKernel, kWholeWidths> one;
  std::array<NetKernel, kWholeWidths * kWholeWidths> two;  ///< all null when not Two
};

template <bool Two, bool LateLast, int Split, int NIn, int... Out>
constexpr WholeTables whole_tables() {
  WholeTables t{whole_one<LateLast, Split, NIn, Out...>(std::make_index_sequence<kWholeWidths>{}), {}};
  if constexpr (Two)
    t.two = whole_two<LateLast, Split, NIn, Out...>(std::make_index_sequence<kWholeWidths * kWholeWidths>{});
  return t;
}

// The kernel of `hidden` (1 or 2) hidden layers of widths w[] (multiples of 4
// up to kMaxSizedUnits, checked by the caller) in table t.
NetKernel table_kernel(const WholeTables& t, int hidden, const int* w) {
  const auto b0 = static_cast<std::size_t>(w[0] / 4 - 1);
  return hidden == 1 ? t.one[b0] : t.two[b0 * kWholeWidths + static_cast<std::size_t>(w[1] / 4 - 1)];
}

// The per-stage tables: one or two hidden layers.
template <bool LateLast, int NIn, int NOut>
constexpr WholeTables kWhole = whole_tables<true, LateLast, 0, NIn, NOut>();

// The fast mode's whole-network kernel for stage `stage` (1, 2, 3), or null.
NetKernel whole_kernel(int stage, const Net& n) {
  const WholeTables& t = stage == 1   ? kWhole<false, kStage1Inputs - 1, kStage1Outputs>
                         : stage == 2 ? kWhole<true, kStage2Inputs - 1, kStage2Outputs>
                                      : kWhole<false, kStage3Inputs - 1, kStage3Outputs>;
  const int hidden = n.n_layers - 1;
  if (hidden < 1 || hidden > 2 || !n.in_folded) return nullptr;
  int w[2] = {4, 4};
  for (int l = 0; l < hidden; ++l) {
    w[l] = n.layers[static_cast<std::size_t>(l)].n_out;
    if (w[l] % 4 != 0 || w[l] > kMaxSizedUnits) return nullptr;
  }
  return table_kernel(t, hidden, w);
}

// The fused chain's tables (Fused). Stages 1 and 3 have one hidden layer and
// stage 2 one or two (the shapes training searches: train.hpp's grids), so
// only stage 2 has the table of two.
constexpr WholeTables kChain1 = whole_tables<false, false, 0, kStage1Inputs - 1>();
constexpr WholeTables kChain2 = whole_tables<true, false, kChainEarly2, 0>();
constexpr WholeTables kChain3 = whole_tables<false, false, kChainEarly3, 0, kStage3Outputs>();

// The fast mode's fused cascade (Fused): h1, then h2 from the sensors and h1,
// then x1 from the sensors, qs and h2; qs and the state beside the chain.
HC_AVX2 void cascade_fused(const CompiledCascade& c, const double* params, const Features& f,
                           Prediction& p) noexcept {
  const Fused& u = c.fused;
  const double dp = f.pn - f.pr;
  alignas(32) double in1[4] = {f.pn, f.temp, dp, f.dx};
  alignas(32) double in2[kChainEarly2 + kMaxSizedUnits];  // pn, pr, dp, T, h1
  alignas(32) double in3[kChainEarly3 + kMaxSizedUnits];  // pn, pr, dp, T, qs, x, h2
  in2[0] = in3[0] = f.pn;
  in2[1] = in3[1] = f.pr;
  in2[2] = in3[2] = dp;
  in2[3] = in3[3] = f.temp;
  in3[5] = f.x;
  u.f1.run(u.f1, params, in1, in2 + kChainEarly2);
  alignas(32) double qs[4];
  u.q1.run(params + u.q1.w, in2 + kChainEarly2, qs);
  in3[4] = qs[0];
  u.f2.run(u.f2, params, in2, in3 + kChainEarly3);
  alignas(32) double x1[4];
  u.f3.run(u.f3, params, in3, x1);
  alignas(32) double s[8];
  u.o2.run(params + u.o2.w, in3 + kChainEarly3, s);
  p.qs = qs[0];
  for (int i = 0; i < 5; ++i) p.state[static_cast<std::size_t>(i)] = u.o2_residual_all ? s[i] + in3[i] : s[i];
  p.x1 = x1[0];
}

// The cascade. Each stage writes its outputs straight into the next stage's
// input buffer (4-wide stores; the padding lanes are overwritten after).
template <ExpMode M, bool Standard>
HC_AVX2 void cascade_avx2(const CompiledCascade& c, const double* params, const Features& f, double horizon,
                          double window, Prediction& p) noexcept {
  constexpr int k = M == ExpMode::Fast ? 1 : 0;  // the constant input is folded
  if constexpr (M == ExpMode::Fast && !Standard) {
    if (c.fused.on) {
      cascade_fused(c, params, f, p);
      return;
    }
  }
  const double dp = f.pn - f.pr;
  alignas(32) double in1[8] = {f.pn, f.temp, dp, f.dx, window, 0, 0, 0};
  alignas(32) double in2[8] = {f.pn, f.pr, dp, f.temp, 0, 0, 0, 0};
  alignas(32) double in3[8];
  if constexpr (Standard) {
    net_fixed<M, false, kStage1Inputs - k, 12, kStage1Outputs>(c.s1, params, in1, in2 + 4);
  } else {
    run_net<M>(c.s1, params, in1, in2 + 4);
  }
  in2[5] = horizon;
  if constexpr (Standard) {
    net_fixed<M, true, kStage2Inputs - k, 9, 10, kStage2Outputs>(c.s2, params, in2, in3);
  } else {
    run_net<M>(c.s2, params, in2, in3);
  }
  in3[5] = in3[0] - f.pn;
  in3[6] = f.x;
  in3[7] = horizon;
  alignas(32) double out3[4];
  if constexpr (Standard) {
    net_fixed<M, false, kStage3Inputs - k, 8, kStage3Outputs>(c.s3, params, in3, out3);
  } else {
    run_net<M>(c.s3, params, in3, out3);
  }
  p.qs = in2[4];
  for (int i = 0; i < 5; ++i) p.state[static_cast<std::size_t>(i)] = in3[i];
  p.x1 = out3[0];
}

HC_AVX2 double pow2_avx2(double u) noexcept { return _mm256_cvtsd_f64(pow2_4(_mm256_set1_pd(u))); }
HC_AVX2 double exact_exp_avx2(double x) noexcept { return _mm256_cvtsd_f64(exp4_exact(_mm256_set1_pd(x))); }

// RealtimePredictor::check_envelope on 4 + 2 lanes, the same operations.
// Features' fields are the envelope's inputs in order (static_assert below).
HC_AVX2 void envelope_avx2(const Features& f, const double* lo, const double* hi, Prediction& p) noexcept {
  const __m256d zero = _mm256_setzero_pd(), nan = _mm256_set1_pd(std::numeric_limits<double>::quiet_NaN());
  const __m256d x[2] = {_mm256_loadu_pd(&f.pn), _mm256_zextpd128_pd256(_mm_loadu_pd(&f.x))};
  __m256d ex[2];
  int flags = 0;
  for (int h = 0; h < 2; ++h) {
    const __m256d below = _mm256_sub_pd(x[h], _mm256_loadu_pd(lo + 4 * h));
    const __m256d above = _mm256_sub_pd(x[h], _mm256_loadu_pd(hi + 4 * h));
    __m256d e = _mm256_and_pd(above, _mm256_cmp_pd(above, zero, _CMP_GT_OQ));
    e = _mm256_blendv_pd(e, below, _mm256_cmp_pd(below, zero, _CMP_LT_OQ));
    e = _mm256_blendv_pd(nan, e, _mm256_cmp_pd(_mm256_sub_pd(x[h], x[h]), zero, _CMP_EQ_OQ));
    ex[h] = e;
    flags |= _mm256_movemask_pd(_mm256_cmp_pd(e, zero, _CMP_NEQ_UQ)) << (4 * h);
  }
  _mm256_storeu_pd(p.excess.data(), ex[0]);
  _mm_storeu_pd(p.excess.data() + 4, _mm256_castpd256_pd128(ex[1]));
  p.out_of_envelope = static_cast<std::uint32_t>(flags & 0x3f);
}

#endif  // AVX2 kernel

bool cpu_has_avx2() noexcept {
#ifdef HC_HAVE_AVX2_KERNEL
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

// The layer kernels of the vector kernel, by each layer's sizes.
void assign_sized_kernels([[maybe_unused]] ExpMode mode, std::array<CompiledCascade, 4>& cascades) {
#ifdef HC_HAVE_AVX2_KERNEL
  for (CompiledCascade& c : cascades) {
    int stage = 1;
    for (Net* n : {&c.s1, &c.s2, &c.s3}) {
      for (int l = 0; l < n->n_layers; ++l) {
        Layer& L = n->layers[static_cast<std::size_t>(l)];
        L.run = sized_kernel(mode, L);
      }
      if (mode == ExpMode::Fast) n->run = whole_kernel(stage, *n);
      ++stage;
    }
    Fused& u = c.fused;
    if (u.on) {
      // by the hidden layers' widths in whole blocks (fuse_cascade pads the
      // inputs of the layers after them to whole blocks)
      int w[2] = {4, 4};
      const auto widths = [&w](const Net& n, int hidden) {
        for (int l = 0; l < hidden; ++l) w[l] = 4 * n.layers[static_cast<std::size_t>(l)].blocks;
        return hidden;
      };
      u.f1.run = table_kernel(kChain1, widths(u.f1, u.f1.n_layers), w);
      u.f2.run = table_kernel(kChain2, widths(u.f2, u.f2.n_layers), w);
      u.f3.run = table_kernel(kChain3, widths(u.f3, u.f3.n_layers - 1), w);
      u.q1.run = sized_kernel(ExpMode::Fast, u.q1);
      u.o2.run = sized_kernel(ExpMode::Fast, u.o2);
    }
  }
#else
  (void)cascades;
#endif
}

RealtimePredictor::Kernel pick_kernel(ExpMode mode, bool simd, bool standard) {
#ifdef HC_HAVE_AVX2_KERNEL
  if (simd) {
    // The exact mode runs the sized layer kernels for the paper's shapes too
    // (measured faster there than the unrolled cascade: 174 against 187 ns).
    if (mode == ExpMode::Exact) return cascade_avx2<ExpMode::Exact, false>;
    return standard ? cascade_avx2<ExpMode::Fast, true> : cascade_avx2<ExpMode::Fast, false>;
  }
#else
  (void)simd;
  (void)standard;
#endif
  return mode == ExpMode::Exact ? cascade_portable<ExpMode::Exact> : cascade_portable<ExpMode::Fast>;
}

}  // namespace

bool simd_available() noexcept { return cpu_has_avx2(); }

double fast_pow2(double u, bool simd) noexcept {
#ifdef HC_HAVE_AVX2_KERNEL
  if (simd && cpu_has_avx2()) return pow2_avx2(u);
#else
  (void)simd;
#endif
  return pow2_portable(u);
}

double exact_exp(double x, bool simd) noexcept {
#ifdef HC_HAVE_AVX2_KERNEL
  if (simd && cpu_has_avx2()) return exact_exp_avx2(x);
#else
  (void)simd;
#endif
  return nn::logistic_exp(x);
}

namespace {

int field_index(const std::string& name) {
  if (name == "pn") return 0;
  if (name == "pr") return 1;
  if (name == "qs" || name == "Qs") return 2;
  if (name == "T" || name == "temp") return 3;
  if (name == "x" || name == "x0") return 4;
  if (name == "dx") return 5;
  return -1;
}

// The stage's last input is the model's constant (window or horizon): its
// term is folded into the first layer's biases and the kernels read only the
// inputs before it.
Net compile_net(const ScaledNet& s, double constant_input, bool fold, std::vector<double>& params,
                const char* what) {
  const nn::Mlp& m = s.net;
  if (m.inputs() > kMaxUnits || m.outputs() > kMaxUnits || m.layer_count() > kMaxWeightLayers) {
    throw std::invalid_argument(std::string(what) + ": network exceeds the real-time predictor's capacity");
  }
  if (s.in.columns() != m.inputs() || s.out.columns() != m.outputs()) {
    throw std::invalid_argument(std::string(what) + ": scaler columns do not match the network");
  }
  if (s.residual_input >= m.inputs() || s.residual_input < -1) {
    throw std::invalid_argument(std::string(what) + ": residual input out of range");
  }
  Net n;
  n.in_folded = fold;
  n.n_in = fold ? m.inputs() - 1 : m.inputs();
  n.n_out = m.outputs();
  n.n_layers = m.layer_count();
  n.residual = s.residual_input;
  n.residual_all = s.residual_all;
  if (s.residual_all && m.outputs() > m.inputs())
    throw std::invalid_argument(std::string(what) +
                                ": more outputs than inputs for a change-over-input network");
  n.out_folded = fold && m.output_activation() == nn::OutputActivation::Linear;
  // Input scaler x' = (x - min) / range; a fixed column is 0 for any finite x
  // (range +inf): weight 0, no bias term.
  std::vector<double> in_min(static_cast<std::size_t>(m.inputs())), in_range(in_min.size());
  for (int i = 0; i < m.inputs(); ++i) {
    const auto c = static_cast<std::size_t>(i);
    if (s.in.fixed(i)) {
      in_min[c] = s.in.fixed_value(i);
      in_range[c] = std::numeric_limits<double>::infinity();
    } else {
      in_min[c] = s.in.min(i);
      in_range[c] = s.in.max(i) - s.in.min(i);
    }
  }
  for (std::size_t c = 0; c < in_min.size(); ++c) {
    n.in_min[c] = in_min[c];
    n.in_range[c] = in_range[c];
  }
  for (int i = 0; i < n.n_out; ++i) {
    const auto c = static_cast<std::size_t>(i);
    n.out_min[c] = s.out.min(i);
    n.out_range[c] = s.out.max(i) - s.out.min(i);
  }
  for (int l = 0; l < n.n_layers; ++l) {
    Layer& L = n.layers[static_cast<std::size_t>(l)];
    const bool first = fold && l == 0, last = l == n.n_layers - 1;
    const int n_in = m.layer_inputs(l);
    L.n_in = first ? n_in - 1 : n_in;
    L.n_out = m.layer_outputs(l);
    if (L.n_out > kMaxUnits) throw std::invalid_argument(std::string(what) + ": layer wider than kMaxUnits");
    L.blocks = (L.n_out + 3) / 4;
    L.sigmoid = !last || m.output_activation() == nn::OutputActivation::Sigmoid;
    const auto w = m.weights(l);
    const auto b = m.bias(l);
    L.w = params.size();
    for (int ib = 0; ib < L.blocks; ++ib) {
      // Folded biases and weights of the block's units, in long double so that
      // the folding adds no more than the final rounding to double.
      long double bias[4] = {0, 0, 0, 0};
      std::vector<long double> wt(static_cast<std::size_t>(4 * L.n_in), 0.0L);
      for (int k = 0; k < 4; ++k) {
        const int i = 4 * ib + k;
        if (i >= L.n_out) continue;
        long double bi = b[i];
        for (int j = 0; j < n_in; ++j) {
          long double wij = w(i, j);
          if (first) {
            const auto c = static_cast<std::size_t>(j);
            const long double r = in_range[c];
            if (std::isinf(r)) {
              wij = 0;
            } else {
              wij = wij / r;
              bi -= wij * static_cast<long double>(in_min[c]);
            }
            if (j == n_in - 1) {  // the constant input
              bi += wij * static_cast<long double>(constant_input);
              continue;
            }
          }
          wt[static_cast<std::size_t>(4 * j + k)] = wij;
        }
        bias[k] = bi;
        if (last && n.out_folded) {
          const auto c = static_cast<std::size_t>(i);
          const long double r = n.out_range[c];
          bias[k] = static_cast<long double>(n.out_min[c]) + bias[k] * r;
          for (int j = 0; j < L.n_in; ++j) wt[static_cast<std::size_t>(4 * j + k)] *= r;
        }
        if (fold && L.sigmoid) {
          // The fast mode's logistic unit is 1 / (1 + 2^u) with u = -z log2 e
          // (fast_pow2): the factor goes into the weights and the bias.
          bias[k] *= kMinusLog2e;
          for (int j = 0; j < L.n_in; ++j) wt[static_cast<std::size_t>(4 * j + k)] *= kMinusLog2e;
        }
      }
      for (long double v : bias) params.push_back(static_cast<double>(v));
      for (long double v : wt) params.push_back(static_cast<double>(v));
    }
  }
  return n;
}

bool standard_shape(const Net& n, int n_in, std::initializer_list<int> hidden, int n_out) {
  if (n.n_in != n_in || n.n_out != n_out || n.n_layers != static_cast<int>(hidden.size()) + 1) return false;
  int l = 0;
  for (int h : hidden) {
    if (n.layers[static_cast<std::size_t>(l++)].n_out != h) return false;
  }
  return true;
}

bool standard_shape(const RealtimePredictor::CompiledCascade& c, bool fold) {
  const int k = fold ? 1 : 0;
  return standard_shape(c.s1, kStage1Inputs - k, {12}, kStage1Outputs) &&
         standard_shape(c.s2, kStage2Inputs - k, {9, 10}, kStage2Outputs) &&
         standard_shape(c.s3, kStage3Inputs - k, {8}, kStage3Outputs);
}

RealtimePredictor::CompiledCascade compile_cascade(const Cascade& c, double horizon, double window, bool fold,
                                                   std::vector<double>& params, const std::string& what) {
  if (c.stage1.net.inputs() != kStage1Inputs || c.stage1.net.outputs() != kStage1Outputs ||
      c.stage2.net.inputs() != kStage2Inputs || c.stage2.net.outputs() != kStage2Outputs ||
      c.stage3.net.inputs() != kStage3Inputs || c.stage3.net.outputs() != kStage3Outputs) {
    throw std::invalid_argument(what + ": stage shapes differ from the cascade's");
  }
  return {compile_net(c.stage1, window, fold, params, "stage1"),
          compile_net(c.stage2, horizon, fold, params, "stage2"),
          compile_net(c.stage3, horizon, fold, params, "stage3"),
          c.stage3_dx_gain,
          {}};
}

// A compiled layer's parameters by unit and input (block layout of Layer).
struct LayerView {
  const std::vector<double>& p;
  const Layer& L;
  std::size_t at(int u, int slot) const {
    return L.w + static_cast<std::size_t>(u / 4) * block_stride(L) + static_cast<std::size_t>(slot + u % 4);
  }
  long double bias(int u) const { return p[at(u, 0)]; }
  long double w(int u, int j) const { return p[at(u, 4 + 4 * j)]; }
};

// Appends a layer of n_in inputs and n_out units, bias(u) and weight(u, j)
// rounded once to double, in the block layout.
template <class Bias, class Weight>
Layer append_layer(std::vector<double>& params, int n_in, int n_out, bool sigmoid, Bias bias, Weight weight) {
  Layer L;
  L.n_in = n_in;
  L.n_out = n_out;
  L.blocks = (n_out + 3) / 4;
  L.sigmoid = sigmoid;
  std::vector<double> blocks;
  for (int ib = 0; ib < L.blocks; ++ib) {
    for (int k = 0; k < 4; ++k)
      blocks.push_back(4 * ib + k < n_out ? static_cast<double>(bias(4 * ib + k)) : 0.0);
    for (int j = 0; j < n_in; ++j) {
      for (int k = 0; k < 4; ++k)
        blocks.push_back(4 * ib + k < n_out ? static_cast<double>(weight(4 * ib + k, j)) : 0.0);
    }
  }
  L.w = params.size();
  params.insert(params.end(), blocks.begin(), blocks.end());
  return L;
}

// Hidden layers a fused chain has a kernel for: one (or up to max_hidden) of
// at most kMaxSizedUnits units.
bool chain_hidden(const Net& n, int max_hidden) {
  const int hidden = n.n_layers - 1;
  if (hidden < 1 || hidden > max_hidden) return false;
  for (int l = 0; l < hidden; ++l) {
    if (n.layers[static_cast<std::size_t>(l)].n_out > kMaxSizedUnits) return false;
  }
  return true;
}

int whole_blocks(int n) { return (n + 3) / 4 * 4; }

// A copy of layer L that reads n_in >= L.n_in inputs, the extra ones with
// weight 0: a layer after a hidden layer whose width is not a multiple of 4
// reads its padding units too (0.5 each, times 0), so that the chain's
// kernels of whole blocks run it.
Layer widened(std::vector<double>& params, const Layer& L, int n_in) {
  const Layer src = L;
  const LayerView V{params, src};
  return append_layer(
      params, n_in, src.n_out, src.sigmoid, [&](int u) { return V.bias(u); },
      [&](int u, int j) { return j < src.n_in ? V.w(u, j) : 0.0L; });
}

// The fast mode's fused chain of a compiled cascade (Fused), its folded first
// layers appended to params; false (and c unchanged) where the cascade's
// shape has none. Stage 2's first layer reads h1 through stage 1's linear
// output layer (qs = wq . h1 + bq); stage 3's first layer reads h2 through
// stage 2's output layer o = V h2 + c, the residual inputs and its own dpn =
// pn1 - pn input (= o_0 when stage 2 predicts changes), folded in long double.
bool fuse_cascade(CompiledCascade& c, std::vector<double>& params) {
  const Net &s1 = c.s1, &s2 = c.s2, &s3 = c.s3;
  for (const Net* n : {&s1, &s2, &s3}) {
    if (!n->in_folded || !n->out_folded || !chain_hidden(*n, n == &s2 ? 2 : 1)) return false;
  }
  if (s1.residual >= 0 || s1.residual_all || s2.residual >= 0 || s3.residual_all) return false;
  if (s1.n_in != kStage1Inputs - 1 || s2.n_in != kStage2Inputs - 1 || s3.n_in != kStage3Inputs - 1)
    return false;
  if (s3.residual >= 0 && s3.residual != 6) return false;  // x0
  const Layer& q = s1.layers[static_cast<std::size_t>(s1.n_layers - 1)];
  const Layer& o = s2.layers[static_cast<std::size_t>(s2.n_layers - 1)];
  const Layer& a2 = s2.layers[0];
  const Layer& a3 = s3.layers[0];
  const int n1 = q.n_in, n2 = o.n_in;
  const bool ra = s2.residual_all;
  const LayerView Q{params, q}, O{params, o}, A2{params, a2}, A3{params, a3};
  Fused f;
  // Stage 2: z = B + sum_j<4 W_j in_j + W_4 (wq . h1 + bq).
  // (Every logistic layer already carries the factor -log2 e, compile_net;
  // the folds below are linear in the layers' weights and keep it.)
  // The late inputs (h1, h2) in whole blocks: block_sum_split reads them 4 at a time.
  const Layer f2first = append_layer(
      params, kChainEarly2 + whole_blocks(n1), a2.n_out, true,
      [&](int u) { return A2.bias(u) + A2.w(u, 4) * Q.bias(0); },
      [&](int u, int j) {
        if (j >= kChainEarly2 + n1) return 0.0L;
        return j < kChainEarly2 ? A2.w(u, j) : A2.w(u, 4) * Q.w(0, j - kChainEarly2);
      });
  // Stage 3: z = B + sum_i<5 A_i s_i + A_5 (s_0 - pn) + A_6 x, s_i = o_i (+ in_i
  // when stage 2 predicts changes over its inputs in = (pn, pr, dp, T, qs)).
  auto a3o = [&](int u, int i) { return A3.w(u, i) + (i == 0 ? A3.w(u, 5) : 0.0L); };  // o_i's coefficient
  const auto f3weight = [&](int u, int j) {
    if (j == 0) return ra ? A3.w(u, 0) : -A3.w(u, 5);         // pn
    if (j < kChainEarly3 - 1) return ra ? A3.w(u, j) : 0.0L;  // pr, dp, T, qs
    if (j == kChainEarly3 - 1) return A3.w(u, 6);             // x
    long double v = 0;                                        // h2
    if (j >= kChainEarly3 + n2) return v;
    for (int i = 0; i < kStage2Outputs; ++i) v += a3o(u, i) * O.w(i, j - kChainEarly3);
    return v;
  };
  const Layer f3first = append_layer(
      params, kChainEarly3 + whole_blocks(n2), a3.n_out, true,
      [&](int u) {
        long double b = A3.bias(u);
        for (int i = 0; i < kStage2Outputs; ++i) b += a3o(u, i) * O.bias(i);
        return b;
      },
      f3weight);
  f.f1 = s1;
  f.f1.n_layers = s1.n_layers - 1;
  f.f2 = s2;
  f.f2.n_layers = s2.n_layers - 1;
  f.f2.n_in = f2first.n_in;
  f.f2.layers[0] = f2first;
  f.f2.residual_all = false;
  f.f3 = s3;
  f.f3.n_in = f3first.n_in;
  f.f3.layers[0] = f3first;
  f.f3.residual = s3.residual >= 0 ? kChainEarly3 - 1 : -1;
  // The layers after a hidden layer read whole blocks (stage 2's second hidden
  // layer, stage 3's output layer).
  for (Net* n : {&f.f2, &f.f3}) {
    for (int l = 1; l < n->n_layers; ++l) {
      Layer& L = n->layers[static_cast<std::size_t>(l)];
      L = widened(params, L, 4 * n->layers[static_cast<std::size_t>(l - 1)].blocks);
    }
  }
  f.q1 = q;
  f.o2 = o;
  f.o2_residual_all = ra;
  f.on = true;
  c.fused = f;
  return true;
}

}  // namespace

RealtimePredictor::RealtimePredictor(const Model& m, ExpMode mode, bool simd)
    : mode_(mode), horizon_(m.horizon), window_(m.window), has_ensemble_(m.has_ensemble) {
  // The exact mode keeps the scalers separate and the training code's order
  // of summation, so that its rounding stays that of core/nn; the fast mode
  // folds them into the weights.
  const bool fold = mode == ExpMode::Fast;
  params_.reserve(8192);
  cascades_[0] = compile_cascade(m.cascade, horizon_, window_, fold, params_, "cascade");
  bool standard = standard_shape(cascades_[0], fold);
  if (has_ensemble_) {
    for (std::size_t r = 0; r < 3; ++r) {
      cascades_[r + 1] = compile_cascade(m.ensemble.members[r], horizon_, window_, fold, params_, "ensemble");
      standard = standard && standard_shape(cascades_[r + 1], fold);
    }
    rule_field_ = field_index(m.ensemble.rule.variable);
    if (rule_field_ < 0)
      throw std::invalid_argument("ensemble.rule.variable: unknown input '" + m.ensemble.rule.variable + "'");
    th0_ = m.ensemble.rule.thresholds[0];
    th1_ = m.ensemble.rule.thresholds[1];
  }
  simd_ = simd && cpu_has_avx2();
  if (fold && simd_) {
    for (std::size_t i = has_ensemble_ ? 1 : 0; i < (has_ensemble_ ? cascades_.size() : 1); ++i)
      fuse_cascade(cascades_[i], params_);
  }
  params_.shrink_to_fit();
  kernel_ = pick_kernel(mode_, simd_, standard);
  if (simd_) assign_sized_kernels(mode_, cascades_);
  const Envelope& e = m.envelope;
  env_lo_.fill(-std::numeric_limits<double>::infinity());
  env_hi_.fill(std::numeric_limits<double>::infinity());
  if (e.lo.size() != e.names.size() || e.hi.size() != e.names.size()) {
    throw std::invalid_argument("envelope: names, lo and hi differ in length");
  }
  for (std::size_t i = 0; i < e.names.size(); ++i) {
    const int k = field_index(e.names[i]);
    if (k < 0)
      throw std::invalid_argument("envelope.names[" + std::to_string(i) + "]: unknown input '" + e.names[i] +
                                  "'");
    env_lo_[static_cast<std::size_t>(k)] = e.lo[i];
    env_hi_[static_cast<std::size_t>(k)] = e.hi[i];
  }
}

int RealtimePredictor::whole_net_count() const noexcept {
  int k = 0;
  const std::size_t used = has_ensemble_ ? cascades_.size() : 1;
  for (std::size_t i = (has_ensemble_ ? 1 : 0); i < used; ++i) {
    for (const Net* n : {&cascades_[i].s1, &cascades_[i].s2, &cascades_[i].s3}) k += n->run != nullptr;
  }
  return k;
}

int RealtimePredictor::fused_cascade_count() const noexcept {
  int k = 0;
  for (const CompiledCascade& c : cascades_) k += c.fused.on;
  return k;
}

int RealtimePredictor::sized_layer_count() const noexcept {
  int k = 0;
  const std::size_t used = has_ensemble_ ? cascades_.size() : 1;
  for (std::size_t i = (has_ensemble_ ? 1 : 0); i < used; ++i) {
    for (const Net* n : {&cascades_[i].s1, &cascades_[i].s2, &cascades_[i].s3}) {
      for (int l = 0; l < n->n_layers; ++l) k += n->layers[static_cast<std::size_t>(l)].run != nullptr;
    }
  }
  return k;
}

namespace {

// Branch-free: readings outside the range would otherwise cost a
// mispredicted branch each. An input the envelope does not name has the
// range (-inf, +inf) (constructor), so only a non-finite reading flags it.
void envelope_portable(const Features& f, const double* lo, const double* hi, Prediction& p) noexcept {
  const double v[kEnvelopeInputs] = {f.pn, f.pr, f.qs, f.temp, f.x, f.dx};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::uint32_t flags = 0;
  for (int i = 0; i < kEnvelopeInputs; ++i) {
    const auto c = static_cast<std::size_t>(i);
    const double below = v[i] - lo[i], above = v[i] - hi[i];
    double ex = above > 0.0 ? above : 0.0;
    ex = below < 0.0 ? below : ex;
    ex = v[i] - v[i] == 0.0 ? ex : nan;  // inf - inf and NaN - NaN are NaN
    p.excess[c] = ex;
    flags |= static_cast<std::uint32_t>(ex != 0.0) << i;  // NaN != 0 is true
  }
  p.out_of_envelope = flags;
}

}  // namespace

void RealtimePredictor::check_envelope(const Features& f, Prediction& p) const noexcept {
#ifdef HC_HAVE_AVX2_KERNEL
  if (simd_) {
    envelope_avx2(f, env_lo_.data(), env_hi_.data(), p);
    return;
  }
#endif
  envelope_portable(f, env_lo_.data(), env_hi_.data(), p);
}

static_assert(offsetof(Features, pr) == 1 * sizeof(double) && offsetof(Features, qs) == 2 * sizeof(double) &&
                  offsetof(Features, temp) == 3 * sizeof(double) &&
                  offsetof(Features, x) == 4 * sizeof(double) && offsetof(Features, dx) == 5 * sizeof(double),
              "Features' fields are kEnvelopeNames in order");

Prediction RealtimePredictor::predict(const Features& f) const noexcept {
  Prediction p;
  check_envelope(f, p);
  std::size_t idx = 0;
  if (has_ensemble_) {
    const double v[kEnvelopeInputs] = {f.pn, f.pr, f.qs, f.temp, f.x, f.dx};
    const double g = v[rule_field_];
    // 0 below thresholds[0], else 1 below thresholds[1], else 2 (NaN: 2),
    // without branches.
    int r = 2 - static_cast<int>(g < th1_);
    r = g < th0_ ? 0 : r;
    p.regime = r;
    idx = static_cast<std::size_t>(r) + 1;
  }
  const CompiledCascade& c = cascades_[idx];
  kernel_(c, params_.data(), f, horizon_, window_, p);
  if (c.dx_gain != 0.0) p.x1 += c.dx_gain * f.dx;  // the order of predict::trace_cascade
  return p;
}

FeatureStream::FeatureStream(double window, double sample_period) {
  if (!(window > 0) || !(sample_period > 0))
    throw std::invalid_argument("window and sample period must be > 0");
  const double k = window / sample_period;
  const double r = std::round(k);
  if (r < 1 || std::abs(k - r) > 1e-6 * r || r > 1e7) {
    throw std::invalid_argument("window / sample period must be an integer >= 1, got " + std::to_string(k));
  }
  lag_ = static_cast<int>(r);
  ring_.assign(static_cast<std::size_t>(lag_) + 1, 0.0);
}

bool FeatureStream::push(double pn, double pr, double qs, double temp, double x, Features& out) noexcept {
  const std::size_t n = ring_.size();
  ring_[head_] = x;
  head_ = head_ + 1 == n ? 0 : head_ + 1;
  if (count_ < n) ++count_;
  if (count_ < n) return false;
  // Full: the slot after the newest (now at head_) holds the sample `lag` periods ago.
  out.pn = pn;
  out.pr = pr;
  out.qs = qs;
  out.temp = temp;
  out.x = x;
  out.dx = x - ring_[head_];
  return true;
}

void FeatureStream::reset() noexcept {
  head_ = 0;
  count_ = 0;
}

}  // namespace hydrocast::predict
