// SPDX-License-Identifier: GPL-3.0-or-later
// The five channels of a DAQ data frame (docs/daq-protocol.md): their wire
// names, engineering units, fixed decimals, and the map between the integer
// counts a frame carries and HydroCast's SI units.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string_view>

#include "data/sample.hpp"

namespace hydrocast::daq {

/// Counts value that stands for "no value" (an empty field on the wire:
/// sensor fault or over range). It maps to NaN.
inline constexpr int32_t kMissing = std::numeric_limits<int32_t>::min();

/// How one channel travels: the frame value is an integer count of the last
/// decimal, `engineering = count / 10^decimals`, and
/// `SI = count * si_num / si_den`.
struct ChannelSpec {
  Channel channel;
  std::string_view name;  ///< wire name in the hello frame
  std::string_view unit;  ///< engineering unit on the wire
  int decimals;           ///< fixed decimals on the wire
  double si_num;          ///< SI value of one count = si_num / si_den
  double si_den;
  int32_t default_lo;  ///< default range of the rig's sensor, in counts
  int32_t default_hi;
};

/// In data-frame order: pn, pr [MPa, 4 decimals = 100 Pa], Qs [L/min,
/// 3 decimals = 1 mL/min], T [degC, 2 decimals], x [mm, 3 decimals = 1 um].
inline constexpr std::array<ChannelSpec, kChannelCount> kChannels = {{
    {Channel::pn, "pn", "MPa", 4, 100.0, 1.0, 0, 250000},
    {Channel::pr, "pr", "MPa", 4, 100.0, 1.0, 0, 250000},
    {Channel::qs, "Qs", "L/min", 3, 1.0, 60.0e6, 0, 10000},
    {Channel::temp, "T", "degC", 2, 1.0, 100.0, 0, 10000},
    {Channel::x, "x", "mm", 3, 1.0, 1.0e6, 0, 300000},
}};

inline constexpr const ChannelSpec& spec(Channel c) { return kChannels[static_cast<std::size_t>(c)]; }

/// Counts to SI (Pa, m^3/s, degC, m); kMissing gives NaN.
double counts_to_si(Channel c, int32_t counts) noexcept;
/// SI to counts, rounded to the nearest count; NaN, infinity or a value
/// beyond the int32 range gives kMissing.
int32_t si_to_counts(Channel c, double si) noexcept;

/// Counts to the engineering unit (MPa, L/min, degC, mm); kMissing gives NaN.
double counts_to_engineering(Channel c, int32_t counts) noexcept;
/// Engineering unit to counts, rounded; not representable gives kMissing.
int32_t engineering_to_counts(Channel c, double value) noexcept;

using ChannelCounts = std::array<int32_t, kChannelCount>;

Reading to_reading(const ChannelCounts& counts) noexcept;
ChannelCounts from_reading(const Reading& r) noexcept;

}  // namespace hydrocast::daq
