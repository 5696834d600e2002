// SPDX-License-Identifier: GPL-3.0-or-later
// Random numbers for core/nn with results that do not depend on the standard
// library: std::mt19937_64 is specified exactly by the standard, but the
// std::*_distribution classes are not, so the raw 64-bit output is mapped to
// doubles here.
#pragma once

#include <cstdint>
#include <random>

namespace hydrocast::nn {

using Rng = std::mt19937_64;

/// Uniform double in [0, 1): the top 53 bits of one draw times 2^-53.
inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Uniform double in [lo, hi).
inline double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

}  // namespace hydrocast::nn
