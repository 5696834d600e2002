// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-cli train: node search and training of every HydroCast model on a
// campaign (docs/training.md); writes the model file.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "eval/pipeline.hpp"
#include "predict/model_file.hpp"
#ifdef HC_HAVE_MPI
#include <memory>
#include <thread>

#include "eval/mpi_search.hpp"
#endif

namespace hydrocast::cli {
namespace {

int cmd_train(const std::vector<std::string>& args) {
  Options o("train", "Searches node counts, trains the cascade, ensemble, single BP network and baselines.");
  o.value("campaign", "FILE", "campaign file (.hcdb)", std::nullopt, true)
      .value("out", "FILE", "model file to write (.json)", std::nullopt, true)
      .value("preset", "NAME", "trainer: paper (backprop, paper preset) or lm (Levenberg-Marquardt)", "paper")
      .value("search", "NAME", "full (paper grids 4-13, 10 folds) or quick (grid 4,8,12, 3 folds)", "full")
      .value("pick", "RULE", "pick rule that builds the model: paper or fewest", "paper")
      .value("horizon", "MS", "prediction horizon [ms]", "100")
      .value("window", "MS", "dx feature window [ms]", "50")
      .value("stride", "MS", "rows every MS of a stroke (training datasets)", "200")
      .value("search-stride", "MS", "rows every MS of a stroke (node-search datasets)", "500")
      .value("search-rows", "N",
             "rows of the node-search datasets at most, evenly spaced (0: all; auto: 3000 full, 1500 quick)",
             "auto")
      .value("fit-rows", "N", "training rows of each final fit at most (0: all; auto: all full, 6000 quick)",
             "auto")
      .value("lm-epochs", "N", "Levenberg-Marquardt epoch cap (auto: 1000 full, 100 quick)", "auto")
      .value("flow-target", "NAME", "stage-1 target: lag (lag-shifted measured flow), measured, theoretical",
             "lag")
      .value("stage2-flow", "NAME",
             "stage 2's flow input in training: predicted (stage 1's output, the paper's wiring) or measured "
             "(teacher forcing)",
             "predicted")
      .value("history", "N",
             "dx feature from the least-squares slope over the last N samples (as the kinematic baseline); "
             "0: the paper's two-point change over the window",
             "0")
      .value(
          "stage2-target", "NAME",
          "what stage 2 learns: change (each state's change over the horizon) or absolute (the next state)",
          "change")
      .value("stage2-weights", "NAME",
             "stage 2's loss and CV score: noise (each output weighed by 1 / its noise^2, estimated from the "
             "training strokes) or equal (every output alike)",
             "noise")
      .value("single-inputs", "SET",
             "the single BP network's inputs: paper (pn, pr, dp, T, qs, dx, x0, t1) or cascade (the raw "
             "inputs the cascade sees: the same without the measured flow)",
             "paper")
      .value("residual", "NAME",
             "the single BP network's and stage 3's target: x0 (x1 - x0) or kinematic (x1 - (x0 + dx h / "
             "window), what the kinematic extrapolation misses; use with --history)",
             "x0")
      .value("regime", "VAR", "ensemble gating variable: pn, T, qs (terciles on the training set)", "pn")
      .value("seed", "S", "random seed (split, folds, initial weights)", "1")
      .value("threads", "N", "worker threads (0: all cores)", "0")
      .value("grid1", "LIST", "stage-1 node counts: A-B or A,B,... (auto: the search's grid)", "auto")
      .value("grid2", "LIST", "stage-2 node counts per layer, in pairs (auto: the search's grid)", "auto")
      .value("grid3", "LIST", "stage-3 node counts, also the single network's (auto: the search's grid)",
             "auto")
      .flag("no-single-search", "train the single BP network with the stage-3 pick instead of its own search")
      .flag("studies", "also run the optimiser ablation and the LM-vs-preset comparison")
      .flag("early-stopping",
            "paper preset: stop early on the inner split (patience 200) instead of the paper's rule (goal or "
            "2000 iterations)")
      .flag("skip-nonfinite", "drop rows that touch a missing (NaN) sample instead of failing")
      .flag("report", "evaluate the trained model on the test strokes and print the JSON")
      .flag("progress", "print progress lines with ETA to stderr")
      .flag("mpi", "distribute the node search over the processes of mpirun; rank 0 writes the model");
  if (!o.parse(args)) return 0;
  eval::TrainOptions t;
  t.rows.horizon = o.num("horizon") / 1000.0;
  t.rows.window = o.num("window") / 1000.0;
  t.rows.stride = o.num("stride") / 1000.0;
  t.search_stride = o.num("search-stride") / 1000.0;
  t.rows.flow_target = eval::flow_target_from_string(o.str("flow-target"));
  auto count = [&](const char* name) -> long {
    const std::string v = o.str(name);
    if (v == "auto") return -1;
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || n < 0)
      throw UsageError(std::string("--") + name + " must be auto or a count >= 0");
    return n;
  };
  if (const long n = count("search-rows"); n >= 0)
    t.search_max_rows = t.quick_search_max_rows = static_cast<std::size_t>(n);
  if (const long n = count("fit-rows"); n >= 0)
    t.fit_max_rows = t.quick_fit_max_rows = static_cast<std::size_t>(n);
  if (const long n = count("lm-epochs"); n >= 0) {
    if (n < 1) throw UsageError("--lm-epochs must be at least 1");
    t.trainer.lm.epochs = t.quick_lm_epochs = static_cast<int>(n);
  }
  t.rows.skip_nonfinite = o.on("skip-nonfinite");
  t.preset = o.str("preset");
  t.trainer.bp.early_stopping = o.on("early-stopping");
  t.stage2_flow = o.str("stage2-flow");
  t.stage2_target = o.str("stage2-target");
  if (t.stage2_target != "change" && t.stage2_target != "absolute")
    throw UsageError("--stage2-target must be change or absolute");
  t.stage2_weights = o.str("stage2-weights");
  if (t.stage2_weights != "noise" && t.stage2_weights != "equal")
    throw UsageError("--stage2-weights must be noise or equal");
  t.single_inputs = o.str("single-inputs");
  if (t.single_inputs != "paper" && t.single_inputs != "cascade")
    throw UsageError("--single-inputs must be paper or cascade");
  t.residual = o.str("residual");
  if (t.residual != "x0" && t.residual != "kinematic") throw UsageError("--residual must be x0 or kinematic");
  if (t.stage2_flow != "predicted" && t.stage2_flow != "measured")
    throw UsageError("--stage2-flow must be predicted or measured");
  if (t.preset != "paper" && t.preset != "lm") throw UsageError("--preset must be paper or lm");
  t.search = o.str("search");
  if (t.search != "full" && t.search != "quick") throw UsageError("--search must be full or quick");
  t.pick = o.str("pick");
  if (t.pick != "paper" && t.pick != "fewest") throw UsageError("--pick must be paper or fewest");
  t.regime_variable = o.str("regime");
  if (t.regime_variable != "pn" && t.regime_variable != "T" && t.regime_variable != "qs")
    throw UsageError("--regime must be pn, T or qs");
  t.seed = static_cast<std::uint64_t>(o.integer("seed"));
  t.threads = static_cast<int>(o.integer("threads"));
  t.search_single = !o.on("no-single-search");
  const auto grid = [&](const char* name) {
    const std::string v = o.str(name);
    std::vector<int> g;
    const auto bad = [&] {
      return UsageError(std::string("--") + name + " must be auto, A-B or A,B,... with counts 1..200");
    };
    const auto dash = v.find('-');
    const auto parse = [&](const std::string& x) {
      char* end = nullptr;
      const long n = std::strtol(x.c_str(), &end, 10);
      if (x.empty() || *end != '\0' || n < 1 || n > 200) throw bad();
      return static_cast<int>(n);
    };
    if (dash != std::string::npos) {
      const int a = parse(v.substr(0, dash)), b = parse(v.substr(dash + 1));
      if (b < a) throw bad();
      for (int n = a; n <= b; ++n) g.push_back(n);
    } else {
      std::size_t at = 0;
      while (at <= v.size()) {
        const auto comma = v.find(',', at);
        g.push_back(parse(v.substr(at, comma == std::string::npos ? std::string::npos : comma - at)));
        if (comma == std::string::npos) break;
        at = comma + 1;
      }
    }
    return g;
  };
  if (o.str("grid1") != "auto") t.stage_grids["stage1"] = grid("grid1");
  if (o.str("grid2") != "auto") t.stage_grids["stage2"] = grid("grid2");
  if (o.str("grid3") != "auto") t.stage_grids["stage3"] = t.stage_grids["single_bp"] = grid("grid3");
  t.studies = o.on("studies");
  int rank = 0;
#ifdef HC_HAVE_MPI
  std::unique_ptr<eval::mpi::Session> mpi;
  if (o.on("mpi")) {
    mpi = std::make_unique<eval::mpi::Session>();
    rank = mpi->rank();
    t.rank = mpi->rank();
    t.ranks = mpi->size();
    t.combine = eval::mpi::allreduce_sum;
    if (t.threads == 0)
      t.threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / mpi->size());
  }
#else
  if (o.on("mpi"))
    throw UsageError("--mpi: this build has no MPI (configure with HC_WITH_MPI=ON and OpenMPI)");
#endif
  Progress bar("train");
  const bool lines = o.on("progress") && rank == 0;
  const auto start = std::chrono::steady_clock::now();
  double last = -1e9;
  t.progress = [&](double f, const std::string& what) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double eta = f > 0.01 ? el * (1.0 - f) / f : 0.0;
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s, %.0f s elapsed, ETA %.0f s", what.c_str(), el, eta);
    bar.update(f, buf);
    if (lines && (el - last > 10.0 || f >= 1.0)) {
      last = el;
      std::fprintf(stderr, "train: %5.1f %% %s\n", 100.0 * f, buf);
    }
    return true;
  };
  const eval::CampaignData data = eval::load_campaign(o.str("campaign"));
  {
    const long n = o.integer("history");
    if (n < 0 || n == 1 || n > 10000) throw UsageError("--history must be 0 or 2 to 10000 samples");
    t.history_samples = static_cast<int>(n);
  }
  eval::TrainOutput r = eval::train_model(data, t);
  bar.done();
  if (rank != 0) return 0;
  predict::save_model(r.model, o.str("out"));
  const nlohmann::json sum = eval::to_json(r.summary);
  nlohmann::json brief = {{"model", o.str("out")},
                          {"picks", sum["picks"]},
                          {"best", r.model.best},
                          {"lag_samples", r.summary.row_settings().lag},
                          {"lag_identification", sum["lag_identification"]},
                          {"rows", sum["rows"]},
                          {"search_seconds", r.summary.search_seconds},
                          {"three_stage_search_seconds", r.summary.three_stage_search_seconds},
                          {"train_seconds", r.summary.train_seconds},
                          {"validation_rmse_um", r.summary.validation_rmse_um}};
  if (!r.summary.ablation.is_null()) brief["ablation"] = r.summary.ablation;
  if (!r.summary.lm_vs_paper.is_null()) brief["lm_vs_paper"] = r.summary.lm_vs_paper;
  if (o.on("report")) brief["evaluation"] = eval::evaluate_model(data, r.model);
  std::cout << brief.dump(2) << '\n';
  return 0;
}

const Register register_train("train",
                              "Trains the cascade, ensemble, single BP network and baselines on a campaign.",
                              cmd_train);

}  // namespace
}  // namespace hydrocast::cli
