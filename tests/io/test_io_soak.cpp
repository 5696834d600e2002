// SPDX-License-Identifier: GPL-3.0-or-later
// Soak: 1 kHz for 10 minutes, and a 10 s burst at 10 kHz, from hydrocast-rig.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "link_harness.hpp"

using namespace hctest;

namespace {
void run(double seconds, int rate, const char* tag) {
  const std::string link = tmp_path(std::string("soak-") + tag), log = link + ".log", db = link + ".hcdb";
  Rig rig(link, log, {"--rate", QString::number(rate)});
  const Acquired a = acquire(link, db, seconds, {"--stroke-flow", "2"});
  rig.stop();
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto keys = stored_keys(db);
  uint64_t written = 0, missing = 0;
  for (const auto& l : read_log(log)) {
    if (l.kind != "frame") continue;
    ++written;
    missing += keys.count({l.epoch, l.seq}) == 0;
  }
  std::printf(
      "%s: %d Hz for %.0f s: %llu frames written, %llu stored, %llu missing, cpu %.1f %%, latency %.2f ms\n",
      tag, rate, seconds, (unsigned long long)written, (unsigned long long)keys.size(),
      (unsigned long long)missing, a.figures.value("cpu_pct", -1.0), a.figures.value("latency_ms", -1.0));
  EXPECT_GT(written, static_cast<uint64_t>(0.9 * seconds * rate));
  EXPECT_EQ(missing, 0u);
}
}  // namespace

TEST(Soak, OneKilohertzForTenMinutes) {
  const char* s = std::getenv("HC_SOAK_SECONDS");
  run(s ? std::atof(s) : 600.0, 1000, "1k");
}

TEST(Soak, TenKilohertzBurstOfTenSeconds) { run(10.0, 10000, "10k"); }
