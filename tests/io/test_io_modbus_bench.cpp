// SPDX-License-Identifier: GPL-3.0-or-later
// Modbus RTU figures (label bench): hydrocast-cli acquire --wire modbus
// polling hydrocast-rig --wire modbus as fast as the link allows at 115200
// baud (the rig holds every answer for its wire time), at rising sample
// rates: polls/s, samples/s, samples lost to polling too slowly (from the
// rig's log), CPU of the acquiring process. Prints the highest rate without
// loss (that rate and every rate below it). Seconds per rate:
// HC_BENCH_SECONDS (default 10).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "modbus_peers.hpp"

using namespace hctest;

TEST(ModbusBench, PollRateAndHighestRateWithoutLoss) {
  const char* s = std::getenv("HC_BENCH_SECONDS");
  const double seconds = s ? std::atof(s) : 10.0;
  for (const char* baud : {"115200", "921600"}) {
    double best = 0;
    bool clean = true;
    for (double rate : {20.0, 30.0, 40.0, 50.0, 60.0, 80.0, 100.0, 150.0, 200.0}) {
      const ModbusRun r =
          modbus_run("bench-" + std::string(baud) + "-" + std::to_string(static_cast<int>(rate)), rate,
                     seconds, {"--baud", baud}, {"--baud", baud});
      ASSERT_EQ(r.exit_code, 0) << r.err;
      std::printf(
          "modbus %s baud, rig %.0f Hz, %.0f s: %.1f polls/s, %.1f samples/s stored, %llu of %llu samples "
          "unserved, %llu stale (rig late), %llu served not stored, cpu %.1f %%\n",
          baud, rate, seconds, r.polls_per_s, r.samples_per_s, (unsigned long long)r.unserved,
          (unsigned long long)r.taken, (unsigned long long)r.stale, (unsigned long long)r.missing, r.cpu_pct);
      EXPECT_EQ(r.missing, 0u);
      // the highest rate up to which every rate ran without loss
      clean = clean && r.unserved == 0 && r.stale == 0 && r.taken > 0;
      if (clean) best = rate;
      if (r.unserved * 20 > r.taken) break;  // more than 5 % lost: the rates above lose more
    }
    std::printf("modbus %s baud: highest sample rate without loss %.0f Hz\n", baud, best);
    EXPECT_GT(best, 0.0);
  }
}
