// SPDX-License-Identifier: GPL-3.0-or-later
// The default campaign (the paper's whole matrix on the rig twin) through
// `hydrocast-cli simulate`: its size, its cost, and its ranges against the
// paper's (docs/rig.md). The campaign is kept in build/e2e/ for later e2e tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "data/campaign_store.hpp"

using namespace hydrocast;

namespace {
std::string env(const char* k, const char* def) {
  const char* v = std::getenv(k);
  return v ? v : def;
}
double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
}
}  // namespace

TEST(DefaultCampaign, SimulatesThePapersMatrixWithThePapersRanges) {
  const std::filesystem::path dir = env("HC_E2E_DIR", "e2e");
  std::filesystem::create_directories(dir);
  const auto campaign = dir / "default.hcdb";
  std::filesystem::remove(campaign);
  const std::string cmd = env("HC_BIN_DIR", ".") + "/hydrocast-cli simulate --json --campaign " +
                          campaign.string() + " > " + (dir / "simulate.json").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(dir / "simulate.json");
  const auto j = nlohmann::json::parse(in);
  std::printf(
      "default campaign: %d strokes, %lld samples, %.0f s simulated in %.1f s wall: %.0f simulated s per "
      "wall s\n",
      j["strokes"].get<int>(), j["samples"].get<long long>(), j["simulated_s"].get<double>(),
      j["wall_s"].get<double>(), j["simulated_s"].get<double>() / j["wall_s"].get<double>());
  EXPECT_EQ(j["strokes"].get<int>(), 2700);
  EXPECT_GE(j["complete"].get<int>(), 2500);
  EXPECT_GT(j["simulated_s"].get<double>(), 8 * 3600.0);  // about 8 h of strokes plus heating

  const CampaignStore store = CampaignStore::open(campaign);
  double xmin = 1e9, xmax = -1e9;
  std::vector<double> pn_by_tercile[3], pr_all, temp_all;
  std::vector<double> flow_by_set[5];
  long long samples = 0;
  store.for_each_stroke(
      [&](const Stroke& s) {
        if (s.status != StrokeStatus::complete) return;
        const double load = s.condition.load_pa / 1e6;
        const int tercile = load < 4.25 ? 0 : (load < 7.25 ? 1 : 2);  // 6 load steps each
        const int fset = static_cast<int>(std::lround(s.condition.flow_m3s * 6e4)) - 2;
        for (size_t i = 0; i < s.samples.size(); i += 10) {
          const auto& m = s.samples[i].measured;
          pn_by_tercile[tercile].push_back(m.pn / 1e6);
          pr_all.push_back(m.pr / 1e6);
          temp_all.push_back(m.temp);
          if (fset >= 0 && fset < 5 && i > s.samples.size() / 10 && i < s.samples.size() * 9 / 10)
            flow_by_set[fset].push_back(m.qs * 6e4);
        }
        for (const auto& smp : s.samples) {
          xmin = std::min(xmin, smp.measured.x * 1e3);
          xmax = std::max(xmax, smp.measured.x * 1e3);
        }
        samples += static_cast<long long>(s.samples.size());
      },
      true);
  const double m0 = median(pn_by_tercile[0]), m1 = median(pn_by_tercile[1]), m2 = median(pn_by_tercile[2]);
  std::printf("displacement %.3f .. %.3f mm (paper 6.104 .. 239.746)\n", xmin, xmax);
  std::printf("cap pressure medians by load tercile: %.2f / %.2f / %.2f MPa (paper 2.6 / 6.6 / 8)\n", m0, m1,
              m2);
  std::printf("rod pressure 5..95 %%: %.3f .. %.3f MPa (paper 0.15 .. 0.26)\n", quantile(pr_all, 0.05),
              quantile(pr_all, 0.95));
  std::printf("temperature %.2f .. %.2f degC (paper 24 .. 53)\n", quantile(temp_all, 0.0),
              quantile(temp_all, 1.0));
  for (int f = 0; f < 5; ++f)
    std::printf("flow set %d L/min: median %.3f L/min\n", f + 2, median(flow_by_set[f]));
  EXPECT_NEAR(xmin, 6.0, 0.5);
  EXPECT_NEAR(xmax, 240.0, 0.5);
  EXPECT_LT(m0, m1);
  EXPECT_LT(m1, m2);
  EXPECT_GT(m2, 7.0);
  EXPECT_LT(m2, 10.0);
  EXPECT_GT(quantile(pr_all, 0.05), 0.1);
  EXPECT_LT(quantile(pr_all, 0.95), 0.3);
  EXPECT_GT(quantile(temp_all, 0.0), 23.0);
  EXPECT_LT(quantile(temp_all, 1.0), 54.0);
  for (int f = 0; f < 5; ++f)
    EXPECT_NEAR(median(flow_by_set[f]), f + 2.0, 0.1 * (f + 2.0)) << "flow " << f + 2;
  EXPECT_EQ(samples, j["samples"].get<long long>());
}
