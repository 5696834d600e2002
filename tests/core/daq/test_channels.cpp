// SPDX-License-Identifier: GPL-3.0-or-later
#include "daq/channels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace hydrocast::daq {
namespace {

TEST(Channels, WireOrderNamesUnitsAndDecimals) {
  ASSERT_EQ(kChannels.size(), 5u);
  const char* names[] = {"pn", "pr", "Qs", "T", "x"};
  const char* units[] = {"MPa", "MPa", "L/min", "degC", "mm"};
  const int decimals[] = {4, 4, 3, 2, 3};
  for (std::size_t i = 0; i < kChannels.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(kChannels[i].channel), i);
    EXPECT_EQ(kChannels[i].name, names[i]);
    EXPECT_EQ(kChannels[i].unit, units[i]);
    EXPECT_EQ(kChannels[i].decimals, decimals[i]);
  }
  // 16 bits over 25 MPa is 0.00038 MPa: four decimals resolve it.
  EXPECT_LT(std::pow(10.0, -kChannels[0].decimals), 25.0 / 65536.0);
}

TEST(Channels, CountsToSiUnits) {
  const Reading r = to_reading({66000, 1800, 6000, 4012, 239746});
  EXPECT_DOUBLE_EQ(r.pn, 6.6e6);        // 6.6 MPa in Pa
  EXPECT_DOUBLE_EQ(r.pr, 0.18e6);       // 0.18 MPa
  EXPECT_DOUBLE_EQ(r.qs, 6.0 / 60000);  // 6 L/min = 1e-4 m^3/s
  EXPECT_DOUBLE_EQ(r.qs, 1e-4);
  EXPECT_DOUBLE_EQ(r.temp, 40.12);  // degC stays degC
  EXPECT_DOUBLE_EQ(r.x, 0.239746);  // 239.746 mm in m
}

TEST(Channels, MissingIsNaNBothWays) {
  const Reading r = to_reading({kMissing, 0, 0, 0, 0});
  EXPECT_TRUE(std::isnan(r.pn));
  Reading in{1e5, kNaN, INFINITY, 20.0, 1e9};
  const ChannelCounts c = from_reading(in);
  EXPECT_EQ(c[0], 1000);
  EXPECT_EQ(c[1], kMissing);
  EXPECT_EQ(c[2], kMissing);
  EXPECT_EQ(c[3], 2000);
  EXPECT_EQ(c[4], kMissing);  // 1e9 m is 1e15 um: beyond int32
}

TEST(Channels, SiRoundTripIsExactForEveryCount) {
  std::mt19937 rng(5);
  for (int n = 0; n < 100000; ++n) {
    ChannelCounts c;
    for (auto& v : c) {
      v = static_cast<int32_t>(rng());
      if (v == kMissing) v = 0;
    }
    ASSERT_EQ(from_reading(to_reading(c)), c);
  }
}

TEST(Channels, SiToCountsRoundsToNearest) {
  EXPECT_EQ(si_to_counts(Channel::pn, 149.0), 1);  // 149 Pa -> 1 hPa
  EXPECT_EQ(si_to_counts(Channel::pn, 151.0), 2);
  EXPECT_EQ(si_to_counts(Channel::pn, -151.0), -2);
  EXPECT_EQ(si_to_counts(Channel::x, 0.0015004), 1500);
  EXPECT_EQ(si_to_counts(Channel::qs, 5.3 / 60000), 5300);
  EXPECT_EQ(engineering_to_counts(Channel::temp, 53.004), 5300);
  EXPECT_DOUBLE_EQ(counts_to_engineering(Channel::pr, 2600), 0.26);
}

}  // namespace
}  // namespace hydrocast::daq
