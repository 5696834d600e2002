// SPDX-License-Identifier: GPL-3.0-or-later
// The exponential of the logistic units in Mlp::forward_one (and so in every
// single-sample prediction of core/nn and in the real-time predictor's exact
// mode, which reproduces it lane by lane in its AVX2 kernel).
//
// Algorithm: x clamped to [kExpLo, kExpHi] (NaN stays NaN; the vector code
// computes the clamped lanes alongside and blends them in), range reduction
// x = n ln2 + r with |r| <= ln2 / 2 (ln 2 in a high part exact in the product
// with n and a low part), exp(r) by its Taylor polynomial of degree 13 in
// Estrin's scheme, times 2^n built in the exponent bits. Every product is
// rounded to double before the following addition (never fused), so the
// same sequence of IEEE operations gives the same bits in scalar code, in
// 4-wide vector code and under any -march. Relative error against std::exp
// below kLogisticExpMaxRelError on [-708, 709] (tested).
#pragma once

#include <bit>
#include <cstdint>
#include <type_traits>

namespace hydrocast::nn {

/// Bound of |logistic_exp(x) / std::exp(x) - 1| for x in [-708, 709].
inline constexpr double kLogisticExpMaxRelError = 6e-16;

namespace exp_detail {

// Coefficients 1/k! of the degree-13 Taylor polynomial of exp(r).
inline constexpr double kC[14] = {1.0,
                                  1.0,
                                  0.5,
                                  1.0 / 6.0,
                                  1.0 / 24.0,
                                  1.0 / 120.0,
                                  1.0 / 720.0,
                                  1.0 / 5040.0,
                                  1.0 / 40320.0,
                                  1.0 / 362880.0,
                                  1.0 / 3628800.0,
                                  1.0 / 39916800.0,
                                  1.0 / 479001600.0,
                                  1.0 / 6227020800.0};
inline constexpr double kLog2e = 1.4426950408889634074;
inline constexpr double kLn2Hi = 6.93147180369123816490e-01;  // high bits of ln 2 (exact product with n)
inline constexpr double kLn2Lo = 1.90821492927058770002e-10;
inline constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52: rounds to an integer in the low bits
inline constexpr double kExpLo = -708.0, kExpHi = 709.0;

/// v as a double in a register: the compiler cannot fuse the product that
/// made it with the addition that uses it. (Constant evaluation rounds every
/// operation anyway.)
constexpr double rounded(double v) noexcept {
  if (!std::is_constant_evaluated()) {
#if defined(__GNUC__) && defined(__x86_64__)
    asm("" : "+x"(v));
#elif defined(__GNUC__) && defined(__aarch64__)
    asm("" : "+w"(v));
#endif
  }
  return v;
}

/// exp(x) for x in [kExpLo, kExpHi] (or NaN), without the clamp.
constexpr double exp_core(double x) noexcept {
  const double t = rounded(x * kLog2e) + kShift;
  const double n = t - kShift;
  const double r = (x - rounded(n * kLn2Hi)) - rounded(n * kLn2Lo);
  const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  auto pair = [r](int k) { return kC[k] + rounded(kC[k + 1] * r); };
  const double q0 = pair(0) + rounded(pair(2) * r2);
  const double q1 = pair(4) + rounded(pair(6) * r2);
  const double q2 = pair(8) + rounded(pair(10) * r2);
  const double s0 = q0 + rounded(q1 * r4);
  const double s1 = q2 + rounded(pair(12) * r4);
  const double p = s0 + rounded(s1 * r8);
  // t's low bits hold n: shifted into the exponent field, plus the bias.
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(t);
  const double scale = std::bit_cast<double>((bits << 52) + (std::uint64_t{1023} << 52));
  return p * scale;
}

/// The values below kExpLo and above kExpHi.
inline constexpr double kExpAtLo = exp_core(kExpLo), kExpAtHi = exp_core(kExpHi);

}  // namespace exp_detail

/// exp(x) as described at the top of this file: exp_core(x) clamped to
/// [kExpLo, kExpHi]; NaN stays NaN.
constexpr double logistic_exp(double x) noexcept {
  using namespace exp_detail;
  if (x < kExpLo) return kExpAtLo;
  if (x > kExpHi) return kExpAtHi;
  return exp_core(x);
}

}  // namespace hydrocast::nn
