// SPDX-License-Identifier: GPL-3.0-or-later
// `hydrocast-cli train --search quick --preset lm` and `evaluate --json` on
// the default campaign (built by e2e_default_campaign): the evaluation object
// has every key of docs/training.md with finite numbers, and it was computed
// on the model's test strokes, disjoint from its training and validation
// strokes. `position` refuses bad options of the learned stop before it
// calibrates.
#include <gtest/gtest.h>

#include "cli_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace {

using hctest::e2e::env;

nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << p;
  return nlohmann::json::parse(in);
}

void expect_metrics(const nlohmann::json& m, const std::string& where) {
  for (const char* k : {"mae_um", "rmse_um", "r2", "max_um", "rmse_pct_stroke"}) {
    ASSERT_TRUE(m.contains(k)) << where << ": missing " << k;
    ASSERT_TRUE(m[k].is_number()) << where << "." << k << " = " << m[k].dump();
    EXPECT_TRUE(std::isfinite(m[k].get<double>())) << where << "." << k;
  }
  EXPECT_GE(m["mae_um"].get<double>(), 0.0) << where;
  EXPECT_GE(m["rmse_um"].get<double>(), m["mae_um"].get<double>()) << where;
  EXPECT_GE(m["max_um"].get<double>(), m["rmse_um"].get<double>()) << where;
}

}  // namespace

TEST(TrainEvaluate, QuickLmModelEvaluatesEveryModelOnTheTestStrokes) {
  const std::filesystem::path dir = env("HC_E2E_DIR", "e2e");
  const std::filesystem::path campaign = dir / "default.hcdb";
  ASSERT_TRUE(std::filesystem::exists(campaign)) << campaign << " (made by e2e_default_campaign)";
  const std::string cli = env("HC_BIN_DIR", ".") + "/hydrocast-cli";
  const auto model = dir / "quick-lm.json";
  const auto train_out = dir / "train-quick-lm.json";
  const auto eval_out = dir / "evaluate-quick-lm.json";
  std::filesystem::remove(model);
  const std::string train = cli + " train --campaign " + campaign.string() +
                            " --search quick --preset lm --out " + model.string() + " > " +
                            train_out.string();
  ASSERT_EQ(std::system(train.c_str()), 0) << train;
  const std::string evaluate = cli + " evaluate --json --campaign " + campaign.string() + " --model " +
                               model.string() + " > " + eval_out.string();
  ASSERT_EQ(std::system(evaluate.c_str()), 0) << evaluate;

  const nlohmann::json t = read_json(train_out);
  const nlohmann::json j = read_json(eval_out);
  std::printf("train: %s\nevaluate: %s\n", t.dump().c_str(), j.dump().c_str());

  ASSERT_TRUE(j.contains("models"));
  for (const char* name : {"cascade", "ensemble", "single_bp", "kinematic", "eq17", "oracle"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(j["models"].contains(name)) << name;
    const auto& m = j["models"][name];
    expect_metrics(m, name);
    ASSERT_TRUE(m.contains("measured"));
    expect_metrics(m["measured"], std::string(name) + ".measured");
    for (const char* g : {"low", "mid", "high"}) {
      ASSERT_TRUE(m["regimes"].contains(g)) << g;
      expect_metrics(m["regimes"][g], std::string(name) + ".regimes." + g);
    }
  }
  ASSERT_TRUE(j.contains("latency_ns"));
  EXPECT_EQ(j["latency_ns"]["mode"], "fast");
  for (const char* k : {"median", "p99", "chained_median", "chained_p99", "exact_median", "exact_p99",
                        "exact_chained_median", "exact_chained_p99", "fann_median"}) {
    ASSERT_TRUE(j["latency_ns"][k].is_number()) << "latency_ns." << k;
    EXPECT_GT(j["latency_ns"][k].get<double>(), 0.0) << "latency_ns." << k;
    EXPECT_LT(j["latency_ns"][k].get<double>(), 1e6) << "latency_ns." << k;
  }
  // runtime tables (paper Tables 3 and 5): each row's lead time is the horizon
  // minus its maximum; the safe figure is the smallest lead, the paper's the largest
  ASSERT_TRUE(j.contains("runtime"));
  long predictions[2] = {0, 0};
  int which = 0;
  for (const char* table : {"cascade", "ensemble"}) {
    SCOPED_TRACE(table);
    ASSERT_TRUE(j["runtime"].contains(table));
    const auto& rt = j["runtime"][table];
    const double horizon = rt["horizon_ms"].get<double>();
    EXPECT_DOUBLE_EQ(horizon, 100.0);
    ASSERT_FALSE(rt["rows"].empty());
    double lo = 1e300, hi = -1e300;
    for (const auto& r : rt["rows"]) {
      EXPECT_GT(r["median_ns"].get<double>(), 0.0);
      EXPECT_GE(r["max_ns"].get<double>(), r["median_ns"].get<double>());
      EXPECT_NEAR(r["lead_ms"].get<double>(), horizon - r["max_ns"].get<double>() * 1e-6, 1e-9);
      lo = std::min(lo, r["lead_ms"].get<double>());
      hi = std::max(hi, r["lead_ms"].get<double>());
      predictions[which] += r["predictions"].get<long>();
    }
    EXPECT_DOUBLE_EQ(rt["lead_safe_ms"].get<double>(), lo);
    EXPECT_DOUBLE_EQ(rt["lead_paper_ms"].get<double>(), hi);
    ++which;
  }
  // both tables time every sample of the same test strokes, more than the rows at the stride
  EXPECT_EQ(predictions[0], predictions[1]);
  EXPECT_GT(predictions[0], j["test_rows"].get<long>());
  ASSERT_TRUE(j["best"].is_string());
  const std::set<std::string> candidates = {"cascade", "ensemble", "single_bp", "kinematic", "eq17"};
  EXPECT_TRUE(candidates.count(j["best"].get<std::string>())) << j["best"];
  for (const char* s : {"stage1", "stage2", "stage3"}) {
    ASSERT_TRUE(j["picks"].contains(s)) << s;
    for (const char* rule : {"paper_rule", "fewest_rule", "used"}) {
      ASSERT_TRUE(j["picks"][s][rule].is_array()) << s << "." << rule;
      for (const auto& h : j["picks"][s][rule]) {
        EXPECT_GE(h.get<int>(), 4);  // the quick grid is {4, 8, 12}
        EXPECT_LE(h.get<int>(), 12);
      }
    }
  }
  EXPECT_EQ(j["picks"]["stage2"]["used"].size(), 2u);
  ASSERT_EQ(j["robustness"].size(), 3u);
  for (const char* lvl : {"0.1", "0.01", "0.001"}) {
    ASSERT_TRUE(j["robustness"][lvl].is_number()) << lvl;
    EXPECT_TRUE(std::isfinite(j["robustness"][lvl].get<double>()));
    EXPECT_GT(j["robustness"][lvl].get<double>(), 0.0);
  }
  EXPECT_GT(j["robustness"]["0.1"].get<double>(), j["robustness"]["0.001"].get<double>());

  // the evaluation used the model's test strokes, none of them trained on
  const nlohmann::json m = read_json(model);
  const auto summary =
      nlohmann::json::parse(m["summary"].is_string() ? m["summary"].get<std::string>() : m["summary"].dump());
  ASSERT_TRUE(summary.contains("split"));
  std::set<long long> fit, test;
  for (const auto& id : summary["split"]["train"]) fit.insert(id.get<long long>());
  for (const auto& id : summary["split"]["validation"]) fit.insert(id.get<long long>());
  for (const auto& id : summary["split"]["test"]) test.insert(id.get<long long>());
  ASSERT_FALSE(test.empty());
  for (long long id : test) EXPECT_EQ(fit.count(id), 0u) << "stroke " << id << " is in test and train";
  EXPECT_EQ(j["test_strokes"].get<std::size_t>(), test.size());
  EXPECT_NEAR(static_cast<double>(test.size()), 0.2 * static_cast<double>(test.size() + fit.size()), 1.0);
  EXPECT_GE(j["test_rows"].get<std::size_t>(), test.size());
  EXPECT_TRUE(j["truth_available"].get<bool>());
}

// A bad value of the learned stop's options is refused at once, not after the several seconds of the
// stopping-delay calibration: the calibration's first line never appears.
TEST(TrainEvaluate, PositionRefusesBadStopOptionsBeforeCalibrating) {
  const std::filesystem::path dir = env("HC_E2E_DIR", "e2e");
  const std::filesystem::path campaign = dir / "default.hcdb";
  ASSERT_TRUE(std::filesystem::exists(campaign)) << campaign << " (made by e2e_default_campaign)";
  const std::string cli = env("HC_BIN_DIR", ".") + "/hydrocast-cli position --campaign " + campaign.string();
  struct Case {
    const char* options;
    const char* message;
  };
  for (const Case& c :
       {Case{"--stop-model bogus", "--stop-model: 'bogus' is neither learned nor none"},
        Case{"--stop-base bogus", "--stop-base: 'bogus' is neither model nor kinematic"},
        Case{"--stop-oracle bogus", "--stop-oracle:"},
        Case{"--stop-approaches 0", "--stop-approaches: at least 1"},
        Case{"--stop-model learned --delay constant", "needs the delay map"},
        // the default campaign is steady: no disturbance schedule to read
        Case{"--stop-oracle now", "--stop-oracle needs --stop-model learned on a disturbed campaign"}}) {
    SCOPED_TRACE(c.options);
    const hctest::e2e::CmdResult r = hctest::e2e::run(cli + " " + c.options, dir);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("stopping_delay_ms"), std::string::npos) << r.out;
  }
}
