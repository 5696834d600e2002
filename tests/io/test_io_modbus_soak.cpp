// SPDX-License-Identifier: GPL-3.0-or-later
// Modbus RTU soak (label soak): hydrocast-rig --wire modbus at 40 Hz, read by
// hydrocast-cli acquire --wire modbus for HC_SOAK_SECONDS (default 600):
// every sample the rig served is stored, and every sample it took but did not
// serve is counted by the host as missing (counts from the rig's log). The
// share lost to polling is printed: polling the latest sample loses some
// whenever a process pauses longer than a sample lasts (docs/modbus.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "modbus_peers.hpp"

using namespace hctest;

TEST(ModbusSoak, FortyHertzEveryServedSampleStoredAndEveryLossCounted) {
  const char* s = std::getenv("HC_SOAK_SECONDS");
  const double seconds = s ? std::atof(s) : 600.0;
  const ModbusRun r = modbus_run("modbus-soak", 40, seconds, {}, {"--stroke-flow", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const uint64_t lost = r.unserved + r.stale;
  std::printf(
      "modbus soak 40 Hz, %.0f s: %llu samples taken, %llu unserved, %llu stale (%.3f %% lost), %llu served "
      "not "
      "stored, host counted %llu missing, %.1f polls/s, cpu %.1f %%\n",
      seconds, (unsigned long long)r.taken, (unsigned long long)r.unserved, (unsigned long long)r.stale,
      100.0 * static_cast<double>(lost) / static_cast<double>(std::max<uint64_t>(r.taken, 1)),
      (unsigned long long)r.missing, (unsigned long long)r.host_missing, r.polls_per_s, r.cpu_pct);
  EXPECT_GT(r.taken, static_cast<uint64_t>(0.9 * 40 * seconds));
  EXPECT_EQ(r.missing, 0u);
  EXPECT_EQ(r.host_missing, lost);
  EXPECT_LT(lost, r.taken / 100) << "more than 1 % lost at 40 Hz";
}
