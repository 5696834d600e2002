// SPDX-License-Identifier: GPL-3.0-or-later
#include "daq/channels.hpp"

#include <cmath>

namespace hydrocast::daq {

namespace {

constexpr double kPow10[] = {1.0, 10.0, 100.0, 1000.0, 10000.0};

int32_t round_to_counts(double v) noexcept {
  if (!std::isfinite(v)) return kMissing;
  const double r = std::nearbyint(v);
  // kMissing itself is reserved, so the lowest count is min() + 1.
  if (r <= static_cast<double>(std::numeric_limits<int32_t>::min()) ||
      r > static_cast<double>(std::numeric_limits<int32_t>::max())) {
    return kMissing;
  }
  return static_cast<int32_t>(r);
}

}  // namespace

double counts_to_si(Channel c, int32_t counts) noexcept {
  if (counts == kMissing) return kNaN;
  const ChannelSpec& s = spec(c);
  return static_cast<double>(counts) * s.si_num / s.si_den;
}

int32_t si_to_counts(Channel c, double si) noexcept {
  const ChannelSpec& s = spec(c);
  return round_to_counts(si * s.si_den / s.si_num);
}

double counts_to_engineering(Channel c, int32_t counts) noexcept {
  if (counts == kMissing) return kNaN;
  return static_cast<double>(counts) / kPow10[spec(c).decimals];
}

int32_t engineering_to_counts(Channel c, double value) noexcept {
  return round_to_counts(value * kPow10[spec(c).decimals]);
}

Reading to_reading(const ChannelCounts& counts) noexcept {
  Reading r;
  for (const ChannelSpec& s : kChannels)
    r[s.channel] = counts_to_si(s.channel, counts[static_cast<std::size_t>(s.channel)]);
  return r;
}

ChannelCounts from_reading(const Reading& r) noexcept {
  ChannelCounts counts{};
  for (const ChannelSpec& s : kChannels)
    counts[static_cast<std::size_t>(s.channel)] = si_to_counts(s.channel, r[s.channel]);
  return counts;
}

}  // namespace hydrocast::daq
