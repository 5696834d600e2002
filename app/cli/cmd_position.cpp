// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-cli position: the predictive valve-closing experiment on the
// rig's digital twin (docs/positioning.md). --calibrate measures the rig's
// effective stopping delay on the conditions of the campaign's training
// strokes; with --model the three closing strategies (naive, kinematic,
// model) are run on the conditions of the test strokes.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "cli.hpp"
#include "eval/dataset.hpp"
#include "eval/positioning.hpp"
#include "eval/split.hpp"
#include "eval/stop_model.hpp"
#include "eval/summary.hpp"
#include "predict/model_file.hpp"
#include "rig/protocol.hpp"

namespace hydrocast::cli {
namespace {

std::vector<double> parse_targets(const std::string& s) {
  std::vector<double> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      out.push_back(std::stod(item) * 1e-3);
    } catch (const std::exception&) {
      throw UsageError("--targets: '" + item + "' is not a number of mm");
    }
  }
  if (out.empty()) throw UsageError("--targets: no target");
  return out;
}

/// Stroke indices of the split part `part` stored in a model's summary.
std::vector<int> split_of(const eval::CampaignData& d, const predict::Model& m, const std::string& part) {
  const eval::ModelSummary s = eval::summary_of(m);
  if (!s.split) return {};
  return eval::stroke_indices(d, part == "train"        ? s.split->train
                                 : part == "validation" ? s.split->validation
                                                        : s.split->test);
}

std::vector<Condition> conditions_at(const eval::CampaignData& d, const std::vector<int>& idx,
                                     int max_count) {
  std::vector<Condition> all;
  for (int i : idx) all.push_back(d.strokes[static_cast<std::size_t>(i)].condition);
  return eval::conditions_of(all, max_count);
}

nlohmann::json calibration_json(const eval::Calibration& c, int n_train) {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : c.points)
    pts.push_back({{"load_mpa", p.condition.load_pa * 1e-6},
                   {"flow_lmin", p.condition.flow_m3s * 6e4},
                   {"temp_c", p.condition.temp_c},
                   {"speed_mm_s", p.speed * 1e3},
                   {"pn_mpa", p.state.pn * 1e-6},
                   {"qs_lmin", p.state.qs * 6e4},
                   {"temp_meas_c", p.state.temp},
                   {"overshoot_mm", p.overshoot * 1e3},
                   {"overshoot_true_mm", p.overshoot_true * 1e3},
                   {"delay_ms", p.delay() * 1e3}});
  nlohmann::json map = eval::delay_map_to_json(c.map);
  if (c.map.fitted()) {
    map["rms_residual_mm"] = c.map_rms_residual * 1e3;
    map["cv_rms_residual_mm"] = c.map_cv_rms_residual * 1e3;
  }
  return {{"stopping_delay_ms", c.delay * 1e3},
          {"delay_map", map},
          {"stopping_delay_true_ms", c.delay_true * 1e3},
          {"rms_residual_mm", c.rms_residual * 1e3},
          {"delay_min_ms", c.min_delay * 1e3},
          {"delay_max_ms", c.max_delay * 1e3},
          {"delay_sd_ms", c.sd_delay * 1e3},
          {"conditions", c.points.size()},
          {"training_strokes", n_train},
          {"points", pts}};
}

void print_stats_table(const nlohmann::json& strategies, const char* title) {
  std::printf("%s\n  %-10s %10s %10s %10s\n", title, "strategy", "mean mm", "p95 mm", "max mm");
  for (const char* s : {"naive", "kinematic", "model"}) {
    if (!strategies.contains(s)) continue;
    const auto& j = strategies[s];
    std::printf("  %-10s %10.4f %10.4f %10.4f\n", s, j["mean_mm"].get<double>(), j["p95_mm"].get<double>(),
                j["max_mm"].get<double>());
  }
}

int cmd_position(const std::vector<std::string>& args) {
  Options o("position",
            "Stops cylinder 12 at target positions on the digital twin by closing valve 7 early (naive, "
            "kinematic, model) and reports the stop errors; --calibrate measures the stopping delay.");
  o.value("campaign", "FILE",
          "campaign file (.hcdb): its rig, its training strokes (calibration) and test strokes", std::nullopt,
          true)
      .value("model", "FILE", "HydroCast model file (.json) for the model strategy")
      .value("predictor", "NAME", "learned predictor of the model: best, cascade, ensemble, single_bp",
             "best")
      .value("delay-ms", "MS", "stopping delay for the kinematic strategy (default: calibrate now)")
      .value("targets", "MM,...", "target positions [mm]", "50,100,150,200")
      .value("conditions", "N", "at most N conditions of the test strokes, spread evenly (0: all)", "24")
      .value("calibrate-conditions", "N", "at most N conditions of the training strokes for the calibration",
             "90")
      .value("delay", "MODE",
             "stopping delay of the kinematic and model strategies: map (a function of the measured "
             "pressure, flow and temperature, fitted in the calibration) or constant (one delay; the model "
             "closes at its own horizon)",
             "map")
      .value("calibrate-at", "MM", "position at which the calibration commands centre [mm]", "125")
      .value("seed", "S", "random seed of the split (without a model) and the sensors' noise", "1")
      .value("threads", "N", "worker threads", "2")
      .value("stop-model", "MODE",
             "the model strategy's stop: learned (a network trained on approaches of the training "
             "conditions, with their disturbances, corrects the travel it expects after the close) or none",
             "none")
      .value("stop-base", "NAME",
             "what the learned stop corrects: model (the model's scaled prediction) or kinematic (x0 + v x "
             "delay: the stop network alone, without the prediction network)",
             "model")
      .value("stop-approaches", "N", "training approaches per calibration condition for --stop-model learned",
             "8")
      .value("stop-oracle", "MODE",
             "analysis only: the learned stop also reads the twin's disturbance schedule, which no rig "
             "signal carries: none, now (each begun disturbance's value and rate at the decision) or future "
             "(its change over the next 20, 40, 60 ms)",
             "none")
      .value("runs-csv", "FILE",
             "also write every run (condition, target, strategy, scenario, close, rest, error) as CSV")
      .flag("calibrate", "measure the stopping delay only")
      .flag("steady", "on a disturbed campaign: approach without the disturbances")
      .flag("no-interpolate", "close only at samples (no crossing between samples)")
      .flag("json", "print one JSON object");
  if (!o.parse(args)) return 0;
  // the options' values, checked before the campaign is read and the stopping delay calibrated (seconds)
  const std::string delay_mode = o.str("delay");
  if (delay_mode != "map" && delay_mode != "constant")
    throw UsageError("--delay: '" + delay_mode + "' is neither map nor constant");
  const std::string stop_choice = o.str("stop-model");
  if (stop_choice != "none" && stop_choice != "learned")
    throw UsageError("--stop-model: '" + stop_choice + "' is neither learned nor none");
  const std::string stop_base = o.str("stop-base");
  if (stop_base != "model" && stop_base != "kinematic")
    throw UsageError("--stop-base: '" + stop_base + "' is neither model nor kinematic");
  eval::StopOracle oracle = eval::StopOracle::none;
  try {
    oracle = eval::parse_stop_oracle(o.str("stop-oracle"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--stop-oracle: ") + e.what());
  }
  if (o.integer("stop-approaches") < 1) throw UsageError("--stop-approaches: at least 1");
  if (stop_choice == "learned" && delay_mode != "map")
    throw UsageError("--stop-model learned needs the delay map (--delay map)");
  const eval::CampaignData data = eval::load_campaign(o.str("campaign"));
  const auto seed = static_cast<std::uint64_t>(o.integer("seed"));
  std::optional<predict::Model> model;
  if (o.has("model")) model = predict::load_model(o.str("model"));

  // training and test strokes: the model's split, else the training split of `train --seed`
  std::vector<int> train, test;
  if (model) {
    train = split_of(data, *model, "train");
    test = split_of(data, *model, "test");
  }
  if (train.empty() || test.empty()) {
    const eval::StrokeSplit sp = eval::split_strokes(static_cast<int>(data.strokes.size()), seed);
    if (train.empty()) train = sp.train;
    if (test.empty()) test = sp.test;
  }
  eval::LoopSettings ls;
  ls.interpolate = !o.on("no-interpolate");
  if (model) {
    const double span = (model->baselines.kinematic_n - 1) * model->sample_period;
    ls.speed_samples = std::max(2, static_cast<int>(std::lround(span / ls.period)) + 1);
  }
  auto make_plant = [&] { return std::make_unique<eval::TwinPlant>(data.rig); };

  // a disturbed campaign: each approach meets its stroke's scenario in the last 200 ms before the target
  std::optional<rig::Protocol> proto;
  if (!data.protocol_json.empty()) proto = rig::parse_protocol_json(data.protocol_json);
  const bool disturbed = proto && proto->scenarios && !o.on("steady");
  if (oracle != eval::StopOracle::none && (stop_choice != "learned" || !disturbed))
    throw UsageError("--stop-oracle needs --stop-model learned on a disturbed campaign (a schedule to read)");
  nlohmann::json out;
  double delay = 0.0;
  eval::DelayMap map;
  if (o.has("delay-ms") && !o.on("calibrate")) {
    delay = o.num("delay-ms") * 1e-3;
    out["stopping_delay_ms"] = delay * 1e3;
    out["stopping_delay_source"] = "--delay-ms";
  } else {
    const std::vector<Condition> cc =
        conditions_at(data, train, static_cast<int>(o.integer("calibrate-conditions")));
    auto plant = make_plant();
    const eval::Calibration cal =
        eval::calibrate_stopping_delay(*plant, cc, seed, o.num("calibrate-at") * 1e-3, ls);
    delay = cal.delay;
    map = cal.map;
    out = calibration_json(cal, static_cast<int>(train.size()));
    out["stopping_delay_source"] = "calibrated on training strokes";
    if (!o.on("json")) {
      std::printf(
          "stopping_delay_ms %.2f (true position: %.2f ms), fit overshoot = speed x delay on %zu conditions "
          "of %zu training strokes; per condition %.2f..%.2f ms (sd %.2f), rms residual %.4f mm\n",
          cal.delay * 1e3, cal.delay_true * 1e3, cal.points.size(), train.size(), cal.min_delay * 1e3,
          cal.max_delay * 1e3, cal.sd_delay * 1e3, cal.rms_residual * 1e3);
      if (cal.map.fitted())
        std::printf(
            "stopping-delay map (delay against measured pressure, flow, temperature): rms residual %.4f mm, "
            "%.4f mm in 5-fold cross-validation\n",
            cal.map_rms_residual * 1e3, cal.map_cv_rms_residual * 1e3);
      else
        std::printf("stopping-delay map: not fitted (fewer than %d conditions)\n",
                    3 * eval::DelayMap::kFeatures);
    }
  }
  if (o.on("calibrate")) {
    if (o.on("json")) std::cout << out.dump(2) << '\n';
    return 0;
  }

  bool use_map = delay_mode == "map";
  std::string mode_note;
  if (use_map && !map.fitted()) {
    mode_note = o.has("delay-ms") ? "--delay-ms gives one constant delay: the delay map is not used"
                                  : "the calibration's " + std::to_string(out.value("conditions", 0)) +
                                        " conditions are too few for the delay map (" +
                                        std::to_string(3 * eval::DelayMap::kFeatures) +
                                        " at least, --calibrate-conditions): one constant delay is used";
    std::fprintf(stderr, "hydrocast-cli position: warning: %s\n", mode_note.c_str());
    use_map = false;
  }
  const std::string mode_used = use_map ? "map" : "constant";
  auto scenarios_of = [&](const std::vector<int>& idx) {
    std::vector<std::pair<Condition, std::string>> sc;
    for (int i : idx) {
      const auto& s = data.strokes[static_cast<std::size_t>(i)];
      sc.emplace_back(s.condition, s.scenario == "steady" ? std::string() : s.scenario);
    }
    return sc;
  };
  std::string stop_mode = "none";
  nlohmann::json stop_json;
  std::vector<eval::StrategySpec> strategies = {eval::naive_strategy(),
                                                use_map ? eval::kinematic_strategy(map, ls.speed_samples)
                                                        : eval::kinematic_strategy(delay, ls.speed_samples)};
  std::string warning;
  if (model) {
    const std::string which = eval::learned_predictor_of(*model, o.str("predictor"));
    strategies.push_back(use_map ? eval::model_strategy(*model, which, -1.0, &map, ls.speed_samples)
                                 : eval::model_strategy(*model, which));
    stop_mode = stop_choice;
    if (stop_mode == "learned") {
      if (!use_map) throw UsageError("--stop-model learned needs the delay map: " + mode_note);
      eval::StrategySpec& ms = strategies.back();
      const eval::PositionPredictor base = stop_base == "model" ? ms.predict : strategies[1].predict;
      eval::StopCollectSettings cs;
      cs.loop = ls;
      cs.seed = seed;
      cs.threads = static_cast<int>(o.integer("threads"));
      cs.approaches_per_condition = static_cast<int>(o.integer("stop-approaches"));
      cs.oracle = oracle;
      if (disturbed)
        cs.disturbance =
            eval::approach_disturbances(*proto->scenarios, scenarios_of(train), data.rig.piston_area());
      const std::vector<Condition> sc =
          conditions_at(data, train, static_cast<int>(o.integer("calibrate-conditions")));
      const auto pts = eval::collect_stop_points(make_plant, sc, base, map, ls.speed_samples, cs);
      const eval::StopFit fit = eval::fit_stop_model(pts, {3, 6, 10}, seed, cs.oracle);
      stop_json = eval::stop_fit_json(fit);
      stop_json["base"] = stop_base;
      stop_json["conditions"] = sc.size();
      stop_json["approaches_per_condition"] = cs.approaches_per_condition;
      stop_json["disturbed"] = disturbed;
      const auto stop = std::make_shared<const eval::StopModel>(fit.model);
      if (cs.oracle == eval::StopOracle::none)
        ms.predict = eval::with_stop_model(base, stop, map, ls.speed_samples);
      else
        ms.predict_with_schedule = eval::with_stop_model_schedule(base, stop, map, ls.speed_samples);
    }
    out["model"] = {{"file", o.str("model")}, {"predictor", which}, {"horizon_ms", model->horizon * 1e3}};
    const double diff = model->horizon - delay;
    out["model"]["horizon_minus_delay_ms"] = diff * 1e3;
    // a model trained on a campaign can only have a horizon that is a whole number of its sample periods
    const bool closest = std::abs(diff) <= 0.5 * model->sample_period + 1e-9;
    out["model"]["horizon_matches_delay"] = closest;
    char b[320];
    std::snprintf(b, sizeof b,
                  "the model's horizon (%.1f ms) %s the calibrated stopping delay (%.2f ms)%s; the model "
                  "strategy closes %.1f ms %s",
                  model->horizon * 1e3, closest ? "is the closest whole sample period to" : "DIFFERS FROM",
                  delay * 1e3,
                  closest ? ""
                          : (" by more than half a sample period: retrain with train --horizon " +
                             std::to_string(static_cast<int>(std::lround(delay / model->sample_period) *
                                                             std::lround(model->sample_period * 1e3))))
                                .c_str(),
                  std::abs(diff) * 1e3, diff > 0 ? "early" : "late");
    warning = b;
    if (use_map)
      warning +=
          " at the constant delay; with the delay map (--delay map) its predicted travel over the horizon is "
          "scaled to the "
          "delay of the measured state";
    out["model"]["horizon_note"] = warning;
    if (!closest) std::fprintf(stderr, "hydrocast-cli position: warning: %s\n", warning.c_str());
  }
  eval::ExperimentSettings es;
  es.targets = parse_targets(o.str("targets"));
  es.loop = ls;
  es.seed = seed;
  es.threads = static_cast<int>(o.integer("threads"));
  const std::vector<Condition> conds = conditions_at(data, test, static_cast<int>(o.integer("conditions")));
  if (disturbed)
    es.disturbance =
        eval::approach_disturbances(*proto->scenarios, scenarios_of(test), data.rig.piston_area());
  Progress bar("position");
  es.progress = [&](int done, int total) {
    bar.update(static_cast<double>(done) / std::max(total, 1),
               std::to_string(done) + "/" + std::to_string(total));
    return true;
  };
  const auto runs = eval::run_experiment(make_plant, conds, strategies, es);
  bar.done();
  if (o.has("runs-csv")) {
    std::ofstream csv(o.str("runs-csv"), std::ios::binary | std::ios::trunc);
    eval::write_runs_csv(csv, runs);
    csv.close();
    if (!csv) throw std::runtime_error("--runs-csv: cannot write '" + o.str("runs-csv") + "'");
  }
  std::vector<double> loads;
  for (const auto& s : data.strokes) loads.push_back(s.condition.load_pa);
  const eval::LoadTerciles terciles = eval::LoadTerciles::of(loads);
  nlohmann::json sum = eval::summarize(runs, terciles);
  if (disturbed) {
    sum["disturbed"] = eval::summarize_disturbed(runs, terciles, strategies.size());
    sum["disturbance_note"] =
        "each approach of a disturbed condition meets its test stroke's scenario (size drawn from the "
        "protocol's mix) with the onset in the last 200 ms before the target";
  }
  double lat = 0.0;
  for (const auto& r : runs)
    if (r.strategy == eval::Strategy::model) lat = std::max(lat, r.latency_max);
  sum["model_runtime_max_ms"] = lat * 1e3;
  sum["stopping_delay_ms"] = delay * 1e3;
  sum["delay_mode"] = mode_used;
  if (!mode_note.empty()) sum["delay_mode_note"] = mode_note;
  if (out.contains("model")) sum["model"] = out["model"];
  if (!stop_json.is_null()) sum["stop_model"] = stop_json;
  out.erase("model");
  sum["calibration"] = out;
  sum["loop"] = {{"period_ms", ls.period * 1e3},
                 {"interpolate", ls.interpolate},
                 {"speed_samples", ls.speed_samples},
                 {"rest_average_s", ls.rest_average}};
  sum["experiment"] = {{"conditions", conds.size()},
                       {"test_strokes", test.size()},
                       {"targets_mm", parse_targets(o.str("targets"))}};
  for (auto& t : sum["experiment"]["targets_mm"]) t = t.get<double>() * 1e3;
  if (o.on("json")) {
    std::cout << sum.dump(2) << '\n';
    return 0;
  }
  std::printf("%zu conditions of %zu test strokes x %zu targets; stopping delay %s\n", conds.size(),
              test.size(), es.targets.size(),
              use_map ? "map of the measured pressure, flow and temperature"
                      : (std::to_string(delay * 1e3) + " ms").c_str());
  if (!warning.empty()) std::printf("%s\n", warning.c_str());
  print_stats_table(sum["strategies"], "|stop error| against the measured position:");
  print_stats_table(sum["true"]["strategies"], "|stop error| against the true position:");
  if (sum.contains("disturbed") && sum["disturbed"].contains("strategies"))
    print_stats_table(
        sum["disturbed"]["strategies"],
        ("approaches with a disturbance in the last 200 ms (" +
         std::to_string(sum["disturbed"]["runs_per_strategy"].get<std::size_t>()) + " per strategy):")
            .c_str());
  if (sum.contains("disturbed"))
    for (const char* g : {"onset_before_close", "onset_during_stop"})
      if (sum["disturbed"].contains(g) && sum["disturbed"][g]["runs_per_strategy"].get<std::size_t>() > 0)
        print_stats_table(sum["disturbed"][g]["strategies"],
                          (std::string(std::string(g) == "onset_before_close"
                                           ? "  of them, the disturbance began before the kinematic close ("
                                           : "  of them, the disturbance began during the stop (") +
                           std::to_string(sum["disturbed"][g]["runs_per_strategy"].get<std::size_t>()) + "):")
                              .c_str());
  if (sum.contains("stop_model"))
    std::printf(
        "learned stop (%s base, oracle %s, %zu + %zu decisions): %s, validation rms %.4f mm against %.4f "
        "mm without it\n",
        sum["stop_model"]["base"].get<std::string>().c_str(),
        sum["stop_model"].value("oracle", std::string("none")).c_str(),
        sum["stop_model"]["train_points"].get<std::size_t>(),
        sum["stop_model"]["validation_points"].get<std::size_t>(),
        sum["stop_model"]["fitted"].get<bool>()
            ? ("one hidden layer of " + std::to_string(sum["stop_model"]["hidden"].get<int>())).c_str()
            : "not used (it did not beat no correction)",
        sum["stop_model"]["validation_rms_mm"].get<double>(),
        sum["stop_model"]["base_validation_rms_mm"].get<double>());
  for (const char* g : {"low", "mid", "high"})
    if (sum["regimes"].contains(g))
      print_stats_table(sum["regimes"][g], (std::string("load regime ") + g + " (measured):").c_str());
  std::printf("sensor linearity error at the targets:");
  for (const auto& l : sum["sensor_linearity"])
    std::printf(" %.0f mm: %+.4f mm;", l["target_mm"].get<double>(), l["linearity_error_mm"].get<double>());
  std::printf(
      "\nper condition (mean |stop error| mm): load MPa, flow L/min, temp C: naive kinematic model\n");
  for (const auto& c : sum["conditions"])
    std::printf("  %5.1f %4.1f %4.0f: %8.4f %8.4f %8.4f\n", c["load_mpa"].get<double>(),
                c["flow_lmin"].get<double>(), c["temp_c"].get<double>(), c.value("naive_mean_mm", NAN),
                c.value("kinematic_mean_mm", NAN), c.value("model_mean_mm", NAN));
  if (sum.contains("checks")) std::printf("checks: %s\n", sum["checks"].dump().c_str());
  return 0;
}

const Register register_position("position",
                                 "predictive valve closing on the digital twin: stop errors per strategy",
                                 cmd_position);

}  // namespace
}  // namespace hydrocast::cli
