// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-cli evaluate: metrics of every model of a model file on the
// campaign's test strokes (docs/training.md "Metrics").
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "predict/latency.hpp"

#include "cli.hpp"
#include "eval/pipeline.hpp"
#include "predict/model_file.hpp"

namespace hydrocast::cli {
namespace {

std::string num(const nlohmann::json& v, const char* fmt) {
  if (!v.is_number()) return "-";
  char b[48];
  std::snprintf(b, sizeof b, fmt, v.get<double>());
  return b;
}

void table(const nlohmann::json& models, const char* title, const char* sub, const char* regime) {
  std::printf("%s\n  %-10s %10s %10s %10s %10s %8s\n", title, "model", "MAE um", "RMSE um", "max um", "R2",
              "RMSE %st");
  for (const auto& [name, j] : models.items()) {
    const nlohmann::json* m = &j;
    if (regime) m = &(*m)["regimes"][regime];
    if (sub) m = &(*m)[sub];
    std::printf("  %-10s %10s %10s %10s %10s %8s\n", name.c_str(), num((*m)["mae_um"], "%.2f").c_str(),
                num((*m)["rmse_um"], "%.2f").c_str(), num((*m)["max_um"], "%.1f").c_str(),
                num((*m)["r2"], "%.8f").c_str(), num((*m)["rmse_pct_stroke"], "%.5f").c_str());
  }
}

int cmd_evaluate(const std::vector<std::string>& args) {
  Options o("evaluate", "Evaluates every model of a model file on the campaign's test strokes.");
  o.value("campaign", "FILE", "campaign file (.hcdb)", std::nullopt, true)
      .value("model", "FILE", "model file (.json)", std::nullopt, true)
      .value("repetitions", "N", "robustness repetitions per level", "100")
      .flag("json", "print one JSON object");
  if (!o.parse(args)) return 0;
  const predict::Model m = predict::load_model(o.str("model"));
  const eval::CampaignData data = eval::load_campaign(o.str("campaign"));
  eval::RobustnessOptions ro;
  ro.repetitions = static_cast<int>(o.integer("repetitions"));
  if (ro.repetitions < 1) throw UsageError("--repetitions must be at least 1");
  nlohmann::json j = eval::evaluate_model(data, m, ro);
  {
    // latency of one prediction of the real-time predictor in the app's mode,
    // beside FANN's fann_run on the same networks (measured afresh each run)
    std::vector<predict::Features> feats;
    const std::size_t w = predict::dx_samples_back(data.sample_period, m.window, m.slope_span);
    for (const auto& s : data.strokes) {
      for (size_t i = w; i < s.size() && feats.size() < 20000; i += 25)
        feats.push_back({s.pn[i], s.pr[i], s.qs[i], s.temp[i], s.x[i],
                         predict::dx_feature(s.x.data(), i, data.sample_period, m.window, m.slope_span)});
    }
    if (!feats.empty()) {
      // the app's (fast) mode, and the exact mode beside it, in the same run
      const predict::LatencyFigures lat = predict::measure_latency(m, feats);
      const predict::LatencyFigures ex = predict::measure_latency(m, feats, predict::ExpMode::Exact);
      j["latency_ns"] = {{"mode", predict::kAppExpMode == predict::ExpMode::Fast ? "fast" : "exact"},
                         {"median", lat.median},
                         {"p99", lat.p99},
                         {"chained_median", lat.chained_median},
                         {"chained_p99", lat.chained_p99},
                         {"exact_median", ex.median},
                         {"exact_p99", ex.p99},
                         {"exact_chained_median", ex.chained_median},
                         {"exact_chained_p99", ex.chained_p99},
                         {"fann_median", lat.fann_median},
                         {"fann_chained_median", lat.fann_chained_median}};
    }
  }
  j["runtime"] = eval::runtime_tables_json(data, m);
  if (o.on("json")) {
    std::cout << j.dump() << '\n';
    return 0;
  }
  const auto& s = j["sensor"];
  std::printf(
      "test strokes %d, rows %d; displacement sensor: resolution %.1f um, linearity %.1f um, noise %.1f um\n",
      j["test_strokes"].get<int>(), j["test_rows"].get<int>(), s["resolution_um"].get<double>(),
      s["linearity_um"].get<double>(), s["noise_um"].get<double>());
  table(j["models"], "against the true displacement:", nullptr, nullptr);
  table(j["models"], "against the measured displacement:", "measured", nullptr);
  for (const char* g : {"low", "mid", "high"}) {
    const std::string t = std::string("regime ") + g + " (true displacement):";
    table(j["models"], t.c_str(), nullptr, g);
  }
  // by phase and by scenario: RMSE against the measured displacement (true in brackets)
  for (const char* group : {"phases", "scenarios"}) {
    if (!j.contains(group) || j[group].empty()) continue;
    std::printf("RMSE um by %s, against the measured displacement (true in brackets):\n  %-16s %7s",
                std::string(group) == "phases" ? "phase at t0" : "scenario", "", "rows");
    const auto& first = j[group].begin().value();
    for (const auto& [model, m] : first.items()) std::printf(" %18s", model.c_str());
    std::printf("\n");
    for (const auto& [key, models] : j[group].items()) {
      std::printf("  %-16s %7s", key.c_str(), num(models.begin().value()["n"], "%.0f").c_str());
      for (const auto& [model, m] : models.items()) {
        const std::string t = m.contains("true") ? " (" + num(m["true"]["rmse_um"], "%.1f") + ")" : "";
        std::printf(" %18s", (num(m["rmse_um"], "%.2f") + t).c_str());
      }
      std::printf("\n");
    }
  }
  if (j.contains("latency_ns")) {
    const auto& l = j["latency_ns"];
    std::printf(
        "latency of one prediction (%s mode): median %.0f ns, p99 %.0f ns, chained median %.0f ns (p99 %.0f);"
        " exact mode: median %.0f ns, chained median %.0f ns (p99 %.0f); FANN %.0f ns\n",
        l["mode"].get<std::string>().c_str(), l["median"].get<double>(), l["p99"].get<double>(),
        l["chained_median"].get<double>(), l["chained_p99"].get<double>(), l["exact_median"].get<double>(),
        l["exact_chained_median"].get<double>(), l["exact_chained_p99"].get<double>(),
        l["fann_median"].get<double>());
  }
  for (const char* which : {"cascade", "ensemble"}) {
    if (!j["runtime"].contains(which)) continue;
    const auto& rt = j["runtime"][which];
    std::printf("runtime of one prediction, %s (%s exp), per group of test strokes (paper Table %s):\n",
                which, j["runtime"]["mode"].get<std::string>().c_str(),
                std::string(which) == "cascade" ? "3" : "5");
    std::printf("  %-10s %11s %10s %12s %24s\n", "group", "predictions", "max ns", "median ns",
                "lead = horizon-max ms");
    for (const auto& r : rt["rows"])
      std::printf("  %-10s %11ld %10.0f %12.0f %24.6f\n", r["group"].get<std::string>().c_str(),
                  r["predictions"].get<long>(), r["max_ns"].get<double>(), r["median_ns"].get<double>(),
                  r["lead_ms"].get<double>());
    std::printf(
        "  lead time left of the %.0f ms horizon: %.6f ms (safe, from the largest maximum); %.6f ms by "
        "the paper's calculation (from the smallest)\n",
        rt["horizon_ms"].get<double>(), rt["lead_safe_ms"].get<double>(), rt["lead_paper_ms"].get<double>());
  }
  std::printf("best on validation: %s\nrobustness (mean |dx1| um): %s, log-log slope %.3f\n",
              j["best"].get<std::string>().c_str(), j["robustness"].dump().c_str(),
              j["robustness_slope"].get<double>());
  return 0;
}

const Register register_evaluate("evaluate",
                                 "Metrics of every model of a model file on the campaign's test strokes.",
                                 cmd_evaluate);

}  // namespace
}  // namespace hydrocast::cli
