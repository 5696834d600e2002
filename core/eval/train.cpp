// SPDX-License-Identifier: GPL-3.0-or-later
#include "eval/train.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "eval/metrics.hpp"
#include "eval/pipeline.hpp"

namespace hydrocast::eval {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::vector<Row> rows_of(const std::vector<Row>& all, const std::vector<int>& strokes) {
  std::set<int> in(strokes.begin(), strokes.end());
  std::vector<Row> out;
  for (const Row& r : all)
    if (in.count(r.stroke)) out.push_back(r);
  return out;
}

std::vector<std::int64_t> ids_of(const CampaignData& d, const std::vector<int>& idx) {
  std::vector<std::int64_t> v;
  for (int i : idx) v.push_back(d.strokes[static_cast<std::size_t>(i)].id);
  return v;
}

double regime_value(const Row& r, const std::string& var) {
  if (var == "T") return r.f.temp;
  if (var == "qs") return r.f.qs;
  return r.f.pn;
}

/// The strokes held out of a final fit for its validation MSE (and early stopping), and the rest.
std::pair<std::vector<int>, std::vector<int>> inner_split(const std::vector<int>& strokes, double fraction,
                                                          std::uint64_t seed) {
  std::vector<int> s = strokes;
  shuffle(s, derive_seed(seed, 11));
  const std::size_t nstop = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::lround(fraction * static_cast<double>(s.size()))), 1, s.size() - 1);
  return {std::vector<int>(s.begin() + static_cast<std::ptrdiff_t>(nstop), s.end()),
          std::vector<int>(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(nstop))};
}

// Final fit on the rows of `strokes`: validation (and early stopping when asked) on an inner split of them.
FitResult fit_final(const StageData& d, const std::vector<Row>& rows, const std::vector<int>& strokes,
                    const std::vector<int>& hidden, int residual, const TrainerSpec& spec, std::uint64_t seed,
                    const nn::ProgressFn& progress = {}) {
  const auto [fit, stop] = inner_split(strokes, spec.inner_fraction, seed);
  const StageData a = select_strokes(d, rows, fit), b = select_strokes(d, rows, stop);
  return fit_stage(a, &b, hidden, residual, spec, derive_seed(seed, 12), progress);
}

/// The trainer with each full-batch pass of the paper preset on `threads`
/// threads (0: all cores): for a fit that runs alone. The weights do not
/// depend on the count (nn/batch_pass.hpp).
TrainerSpec threaded(TrainerSpec spec, int threads) {
  spec.bp.threads = threads;
  return spec;
}

/// Stage 3's inputs from the cascade itself (stage 1 -> stage 2), as cascade_batch feeds them.
void chain_stage3_inputs(StageSet& S, const predict::ScaledNet& s1, const predict::ScaledNet& s2) {
  chain_stage3(s1, s2, S.s1, S.s2, S.s3);
}

/// Stage 2's flow input from a fitted stage 1, as at prediction.
void chain_stage2_flow(StageSet& S, const predict::ScaledNet& s1) {
  S.s2.x.row(4) = predict_batch(s1, S.s1.x).row(0);
}

std::vector<std::vector<int>> singles(const std::vector<int>& g) {
  std::vector<std::vector<int>> c;
  for (int h : g) c.push_back({h});
  return c;
}
std::vector<std::vector<int>> pairs(const std::vector<int>& g) {
  std::vector<std::vector<int>> c;
  for (int a : g)
    for (int b : g) c.push_back({a, b});
  return c;
}

nlohmann::json train_result_json(const nn::TrainResult& r) {
  return {{"train_mse", r.train_mse},           {"val_mse", r.val_mse},      {"iterations", r.iterations},
          {"best_iteration", r.best_iteration}, {"seconds", r.wall_seconds}, {"stop", nn::to_string(r.stop)}};
}

}  // namespace

StageSet stages_of(const std::vector<Row>& rows, const RowSettings& rs, const Eigen::VectorXd& stage2_noise,
                   bool single_flow, bool kinematic_residual) {
  StageSet s{stage1_data(rows, rs), stage2_data(rows, rs), stage3_data(rows, rs),
             single_data(rows, rs, single_flow, kinematic_residual)};
  s.s2.target_noise = stage2_noise;
  if (kinematic_residual) {
    s.s3.base.resize(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t k = 0; k < rows.size(); ++k)
      s.s3.base(static_cast<Eigen::Index>(k)) = kinematic_gain(rs) * rows[k].f.dx;
  }
  return s;
}

const std::array<const char*, FinalFits::kCount>& FinalFits::names() {
  static const std::array<const char*, kCount> n = {
      "stage1",     "stage2",     "stage3",     "single_bp",   "low.stage1",  "low.stage2", "low.stage3",
      "mid.stage1", "mid.stage2", "mid.stage3", "high.stage1", "high.stage2", "high.stage3"};
  return n;
}

// --- split and rows ---------------------------------------------------------
Prepared prepare_training(const CampaignData& data, const TrainOptions& opt) {
  Prepared p;
  p.quick = opt.search == "quick";
  if (!p.quick && opt.search != "full") throw EvalError("unknown search '" + opt.search + "' (full, quick)");
  if (opt.stage2_flow != "predicted" && opt.stage2_flow != "measured")
    throw EvalError("unknown stage-2 flow input '" + opt.stage2_flow + "' (predicted, measured)");
  if (opt.stage2_target != "change" && opt.stage2_target != "absolute")
    throw EvalError("unknown stage-2 target '" + opt.stage2_target + "' (change, absolute)");
  if (opt.stage2_weights != "noise" && opt.stage2_weights != "equal")
    throw EvalError("unknown stage-2 weights '" + opt.stage2_weights + "' (noise, equal)");
  if (opt.single_inputs != "paper" && opt.single_inputs != "cascade")
    throw EvalError("unknown single-network inputs '" + opt.single_inputs + "' (paper, cascade)");
  p.single_flow = opt.single_inputs == "paper";
  if (opt.residual != "x0" && opt.residual != "kinematic")
    throw EvalError("unknown residual '" + opt.residual + "' (x0, kinematic)");
  p.kinematic_residual = opt.residual == "kinematic";
  if (!has_flow_readings(data)) {
    // a rig without a flow meter: what needs the measured flow, said plainly
    std::vector<std::string> needs;
    if (opt.rows.flow_target != FlowTarget::Theoretical)
      needs.push_back(
          "stage 1 learns the flow from the displacement (QL = S0 dx / window, eq. 20; "
          "--flow-target theoretical)");
    if (opt.single_inputs == "paper")
      needs.push_back(
          "the single network gets the cascade's inputs, without the measured flow "
          "(--single-inputs cascade)");
    if (opt.regime_variable == "qs")
      needs.push_back("the ensemble is gated by pn or T, not by the flow (--regime pn)");
    if (!needs.empty()) {
      std::string m =
          "the campaign has no flow readings (a rig without a flow meter). The cascade can be trained on it "
          "when ";
      for (std::size_t k = 0; k < needs.size(); ++k) m += (k ? "; " : "") + needs[k];
      throw EvalError(m +
                      ". The eq. 17 and physics-oracle baselines need the measured flow and are left out");
    }
  }
  p.folds = p.quick ? opt.quick_folds : opt.folds;
  p.split = split_strokes(static_cast<int>(data.strokes.size()), opt.seed);
  p.trainval = p.split.train;
  p.trainval.insert(p.trainval.end(), p.split.validation.begin(), p.split.validation.end());
  std::sort(p.trainval.begin(), p.trainval.end());
  if (static_cast<int>(p.trainval.size()) < p.folds)
    throw EvalError(std::to_string(p.folds) + "-fold cross-validation needs at least " +
                    std::to_string(p.folds) + " train + validation strokes; the campaign has " +
                    std::to_string(data.strokes.size()) + " strokes (" + std::to_string(p.trainval.size()) +
                    " for train + validation)");

  p.rs = opt.rows;
  p.rs.measured_flow = has_flow_readings(data);
  if (opt.history_samples < 0 || opt.history_samples == 1)
    throw EvalError("the history must be 0 (two-point dx) or at least 2 samples, not " +
                    std::to_string(opt.history_samples));
  if (opt.history_samples >= 2) {
    p.rs.slope_span = static_cast<double>(opt.history_samples - 1) * data.sample_period;
    p.rs.history = std::max(p.rs.history, opt.history_samples);
  }
  if (p.rs.flow_target == FlowTarget::LagShifted) {
    p.lag = identify_flow_lag_detail(data, p.split.train, p.rs.max_lag, opt.min_lag_correlation);
    p.rs.lag = p.lag.lag;
  }
  const std::vector<Row> rows_tv = build_rows(data, p.trainval, p.rs);
  p.rows_train = rows_of(rows_tv, p.split.train);
  p.rows_val = rows_of(rows_tv, p.split.validation);
  if (p.rows_train.empty() || p.rows_val.empty())
    throw EvalError(
        "no rows in the training or validation strokes: strokes shorter than the history, window and "
        "horizon");
  {
    const StageSet all = stages_of(p.rows_train, p.rs, {}, opt.single_inputs == "paper");
    check_not_constant(all.s1, "stage 1");
    check_not_constant(all.s2, "stage 2");
    check_not_constant(all.s3, "stage 3");
    check_not_constant(all.single, "single BP");
  }

  p.rs_search = p.rs;
  p.rs_search.stride = p.quick ? std::max(opt.search_stride, opt.quick_search_stride) : opt.search_stride;
  p.search_cap = p.quick ? opt.quick_search_max_rows : opt.search_max_rows;
  p.rows_search = cap_rows(build_rows(data, p.trainval, p.rs_search), p.search_cap);
  // stage 2's target noise from the training strokes only
  if (opt.stage2_weights == "noise") p.stage2_noise = stage2_target_noise(data, p.split.train, p.rs);
  p.search_sets = stages_of(p.rows_search, p.rs, p.stage2_noise, p.single_flow, p.kinematic_residual);
  // final fits: a row budget of the training rows (baselines, regime
  // thresholds and the envelope use every training row)
  p.fit_cap = p.quick ? opt.quick_fit_max_rows : opt.fit_max_rows;
  p.rows_fit = cap_rows(p.rows_train, p.fit_cap);
  p.fit_sets = stages_of(p.rows_fit, p.rs, p.stage2_noise, p.single_flow, p.kinematic_residual);
  p.chained = opt.stage2_flow == "predicted";
  // stage 2 learns each state's change over the horizon (every output k over input k)
  p.stage2_residual = opt.stage2_target == "change" ? kResidualAll : -1;
  // with the theoretical flow target Qs1 = S0 (x1 - x(t1 - window)) / window holds x1 itself, so
  // stage 3 is trained on the cascade's own stage-2 outputs (inputs from samples up to t0 only)
  p.chain3 = p.rs.flow_target == FlowTarget::Theoretical;

  SearchSettings& ss = p.search;
  ss.folds = p.folds;
  ss.seed = opt.seed;
  ss.threads = opt.threads;
  ss.trainer = opt.trainer;
  ss.trainer.trainer = opt.preset;
  if (p.quick) ss.trainer.lm.epochs = std::min(ss.trainer.lm.epochs, opt.quick_lm_epochs);
  ss.rules = opt.rules;
  ss.rank = opt.rank;
  ss.ranks = opt.ranks;
  ss.combine = opt.combine;
  return p;
}

// --- node searches ----------------------------------------------------------
NodeSearches search_nodes(Prepared& p, const TrainOptions& opt,
                          const std::function<bool(double, const std::string&)>& progress) {
  struct Job {
    std::string name;
    const StageData* d;
    std::vector<std::vector<int>> cand;
    int residual;
  };
  const std::vector<int>& grid = p.quick ? opt.quick_grid : opt.grid;
  const auto grid_of = [&](const std::string& stage) -> const std::vector<int>& {
    const auto it = opt.stage_grids.find(stage);
    if (it == opt.stage_grids.end()) return grid;
    if (it->second.empty()) throw EvalError("the node grid of " + stage + " is empty");
    for (int h : it->second)
      if (h < 1 || h > 200)
        throw EvalError(stage + ": " + std::to_string(h) + " hidden nodes is out of 1..200");
    return it->second;
  };
  std::vector<Job> jobs = {{"stage1", &p.search_sets.s1, singles(grid_of("stage1")), -1},
                           {"stage2", &p.search_sets.s2, pairs(grid_of("stage2")), p.stage2_residual},
                           {"stage3", &p.search_sets.s3, singles(grid_of("stage3")), 6}};
  if (opt.search_single) {
    auto c = singles(grid_of("single_bp"));
    for (auto& pr : pairs(grid_of("single_bp"))) c.push_back(pr);
    jobs.push_back({"single_bp", &p.search_sets.single, c, 6});
  }
  double total_tasks = 0, done_tasks = 0;
  for (const auto& j : jobs)
    total_tasks += static_cast<double>(j.cand.size() * static_cast<std::size_t>(p.folds));
  NodeSearches out;
  const auto t_search = Clock::now();
  for (const auto& j : jobs) {
    const double base = done_tasks;
    SearchSettings sj = p.search;
    if (opt.cv_task)
      sj.task_done = [&](int c, int k, double score) {
        opt.cv_task(j.name, j.cand[static_cast<std::size_t>(c)], k, score);
      };
    StageSearch& found = out.found[j.name] = node_search(
        j.name, *j.d, p.rows_search, p.trainval, j.cand, j.residual, sj,
        [&](int d, int) { return !progress || progress((base + d) / total_tasks, "search " + j.name); });
    out.used[j.name] =
        found.points.at(static_cast<std::size_t>(opt.pick == "fewest" ? found.pick_fewest : found.pick_paper))
            .hidden;
    done_tasks += static_cast<double>(j.cand.size() * static_cast<std::size_t>(p.folds));
    if (j.name == "stage1" && (p.chained || p.chain3)) {
      // the paper's wiring: stage 2 is searched and trained on stage 1's flow, as it is fed at prediction
      out.stage1_final = fit_final(p.fit_sets.s1, p.rows_fit, p.split.train, out.used["stage1"], -1,
                                   threaded(p.search.trainer, opt.threads), derive_seed(opt.seed, 100, 0));
      if (p.chained) chain_stage2_flow(p.search_sets, out.stage1_final->net);
    }
    if (j.name == "stage2" && p.chain3) {
      if (p.chained) chain_stage2_flow(p.fit_sets, out.stage1_final->net);
      out.stage2_final =
          fit_final(p.fit_sets.s2, p.rows_fit, p.split.train, out.used["stage2"], p.stage2_residual,
                    threaded(p.search.trainer, opt.threads), derive_seed(opt.seed, 100, 1));
      chain_stage3_inputs(p.search_sets, out.stage1_final->net, out.stage2_final->net);
    }
    if (j.name == "stage3") out.three_stage_seconds = since(t_search);
  }
  out.seconds = since(t_search);
  return out;
}

// --- final fits -------------------------------------------------------------
FinalFits fit_finals(Prepared& p, const NodeSearches& s, const TrainOptions& opt) {
  FinalFits out;
  const TrainerSpec& spec = p.search.trainer;
  const std::vector<int>&h1 = s.used.at("stage1"), &h2 = s.used.at("stage2"), &h3 = s.used.at("stage3");
  const std::vector<int>& hs = opt.search_single ? s.used.at("single_bp") : h3;

  // ensemble thresholds: terciles of the rule's variable on the training rows
  std::vector<double> rv;
  for (const Row& r : p.rows_train) rv.push_back(regime_value(r, opt.regime_variable));
  std::sort(rv.begin(), rv.end());
  out.rule.variable = opt.regime_variable;
  out.rule.thresholds = {rv[rv.size() / 3], rv[2 * rv.size() / 3]};
  std::array<std::vector<Row>, 3> reg_rows;
  for (const Row& r : p.rows_fit) reg_rows[static_cast<std::size_t>(out.rule.regime(r.f))].push_back(r);
  std::array<StageSet, 3> reg_sets;
  std::array<std::vector<int>, 3> reg_strokes;
  for (std::size_t g = 0; g < 3; ++g) {
    if (reg_rows[g].size() < 10)
      throw EvalError("ensemble: too few training rows in regime " + std::to_string(g));
    reg_sets[g] = stages_of(reg_rows[g], p.rs, p.stage2_noise, p.single_flow, p.kinematic_residual);
    std::set<int> st;
    for (const Row& r : reg_rows[g]) st.insert(r.stroke);
    reg_strokes[g].assign(st.begin(), st.end());
    if (reg_strokes[g].size() < 2)
      throw EvalError("ensemble: regime " + std::to_string(g) + " has one stroke");
  }

  // 4 networks of the model + 9 of the ensemble. Stage 1 first (the model's
  // own is fitted after its search when chained), then stage 2 on stage 1's
  // flow (chained) or the stage-1 target (teacher forcing), with stage 3 and single BP.
  auto& fits = out.fits;
  auto fit_k = [&](int k, const TrainerSpec& trainer) {
    const std::uint64_t sd = derive_seed(opt.seed, 100, static_cast<std::uint64_t>(k));
    const std::size_t g = static_cast<std::size_t>((k - 4) / 3);
    const StageSet& S = k < 4 ? p.fit_sets : reg_sets[g];
    const std::vector<Row>& R = k < 4 ? p.rows_fit : reg_rows[g];
    const std::vector<int>& St = k < 4 ? p.split.train : reg_strokes[g];
    const int stage = k < 4 ? k : (k - 4) % 3;
    FitResult& f = fits[static_cast<std::size_t>(k)];
    switch (stage) {
      case 0:
        f = fit_final(S.s1, R, St, h1, -1, trainer, sd);
        break;
      case 1:
        f = fit_final(S.s2, R, St, h2, p.stage2_residual, trainer, sd);
        break;
      case 2:
        f = fit_final(S.s3, R, St, h3, 6, trainer, sd);
        break;
      default:
        f = fit_final(S.single, R, St, hs, 6, trainer, sd);
    }
  };
  // waves: stage 1 (and single BP), then stage 2 on stage 1's flow, then stage 3 on stage 2's
  // outputs when chain3 (else with stage 2); the model's stage 1 and 2 may be fitted already
  std::vector<bool> done(FinalFits::kCount, false);
  if (s.stage1_final) fits[0] = *s.stage1_final, done[0] = true;
  if (s.stage2_final) fits[1] = *s.stage2_final, done[1] = true;
  auto wave = [&](const std::vector<int>& ks) {
    std::vector<int> todo;
    for (int k : ks)
      if (!done[static_cast<std::size_t>(k)]) todo.push_back(k);
    if (spec.trainer == "paper") {
      // one fit after the other, each pass on every thread: no thread idles
      // while the last, largest fits run
      const TrainerSpec all = threaded(spec, opt.threads);
      for (int k : todo) fit_k(k, all);
    } else {
      parallel_for(static_cast<int>(todo.size()), opt.threads,
                   [&](int i) { fit_k(todo[static_cast<std::size_t>(i)], spec); });
    }
    for (int k : todo) done[static_cast<std::size_t>(k)] = true;
  };
  if (p.chained || p.chain3) {
    wave({0, 4, 7, 10, 3});
    if (p.chained) {
      chain_stage2_flow(p.fit_sets, fits[0].net);
      for (std::size_t g = 0; g < 3; ++g) chain_stage2_flow(reg_sets[g], fits[4 + 3 * g].net);
    }
  }
  if (p.chain3) {
    wave({1, 5, 8, 11});
    chain_stage3_inputs(p.fit_sets, fits[0].net, fits[1].net);
    for (std::size_t g = 0; g < 3; ++g)
      chain_stage3_inputs(reg_sets[g], fits[4 + 3 * g].net, fits[5 + 3 * g].net);
  }
  wave({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12});
  return out;
}

// --- baselines, envelope, best on validation ---------------------------------
BaselineFits fit_baselines(const CampaignData& data, const Prepared& p) {
  std::vector<int> cand;
  for (int n = 2; n <= p.rs.history; ++n) cand.push_back(n);
  // eq. 17 reads the measured flow: without it the fit is left empty (and the baseline out)
  return {fit_kinematic_n(data, p.rows_train, cand, p.rs.horizon),
          p.rs.measured_flow ? fit_eq17(data, p.rows_train, p.rs) : Eq17Fit{}};
}

predict::Envelope envelope_of(const std::vector<Row>& rows) {
  predict::Envelope e;
  e.names = {"pn", "pr", "qs", "T", "x", "dx"};
  e.lo.assign(6, INFINITY);
  e.hi.assign(6, -INFINITY);
  for (const Row& r : rows) {
    const double v[6] = {r.f.pn, r.f.pr, r.f.qs, r.f.temp, r.f.x, r.f.dx};
    for (std::size_t c = 0; c < 6; ++c) {
      if (!std::isfinite(v[c])) continue;
      e.lo[c] = std::min(e.lo[c], v[c]);
      e.hi[c] = std::max(e.hi[c], v[c]);
    }
  }
  // an input never read (the flow of a rig without a flow meter) is not in the envelope
  for (std::size_t c = e.names.size(); c-- > 0;)
    if (!(e.lo[c] <= e.hi[c])) {
      e.names.erase(e.names.begin() + static_cast<std::ptrdiff_t>(c));
      e.lo.erase(e.lo.begin() + static_cast<std::ptrdiff_t>(c));
      e.hi.erase(e.hi.begin() + static_cast<std::ptrdiff_t>(c));
    }
  return e;
}

Choice choose_best(const CampaignData& data, const predict::Model& m, const Prepared& p) {
  std::vector<double> meas;
  for (const Row& r : p.rows_val) meas.push_back(r.x1);
  std::map<std::string, std::vector<double>> pv;
  pv["cascade"] = cascade_batch(m.cascade, p.rows_val, p.rs);
  pv["ensemble"] = ensemble_batch(m.ensemble, p.rows_val, p.rs);
  pv["single_bp"] = single_batch(m.single_bp, p.rows_val, p.rs);
  for (const Row& r : p.rows_val) {
    pv["kinematic"].push_back(kinematic_predict(data.strokes[static_cast<std::size_t>(r.stroke)], r.i,
                                                m.baselines.kinematic_n, data.sample_period, p.rs.horizon));
    if (p.rs.measured_flow) pv["eq17"].push_back(eq17_predict(data, r, m.baselines, p.rs));
  }
  Choice c;
  double best_rmse = INFINITY;
  for (const auto& [name, pred] : pv) {
    const Metrics mt = compute_metrics(pred, meas);
    c.validation_rmse_um[name] = mt.rmse * 1e6;
    if (mt.rmse < best_rmse) best_rmse = mt.rmse, c.best = name;
  }
  return c;
}

// --- studies: optimiser ablation and LM vs paper preset (stage 3) ------------
Studies run_studies(const Prepared& p, const NodeSearches& s, const TrainOptions& opt) {
  const std::vector<int>& h3 = s.used.at("stage3");
  const TrainerSpec& spec = p.search.trainer;
  Studies out;
  TrainerSpec a = spec;
  a.trainer = "paper";
  a.bp.early_stopping = false;
  std::map<std::string, nn::TrainResult> res;
  for (auto sch : {nn::WeightSchedule::Constant, nn::WeightSchedule::Sigmoid}) {
    TrainerSpec b = a;
    b.bp.schedule = sch;
    res[std::string(nn::to_string(sch))] =
        fit_final(p.fit_sets.s3, p.rows_fit, p.split.train, h3, 6, b, derive_seed(opt.seed, 300)).result;
  }
  const double goal = std::max(res.begin()->second.train_mse, std::next(res.begin())->second.train_mse);
  for (const auto& [n, r] : res) {
    int it = -1;
    for (std::size_t k = 0; k < r.train_history.size(); ++k)
      if (r.train_history[k] <= goal) {
        it = static_cast<int>(k);
        break;
      }
    if (it < 0 && r.train_mse <= goal) it = r.iterations;
    out.ablation[n] = train_result_json(r);
    out.ablation[n]["iterations_to_goal"] = it;
    out.ablation[n]["seconds_to_goal"] = it < 0 ? -1.0 : r.wall_seconds * it / std::max(1, r.iterations);
  }
  out.ablation["goal_train_mse"] = goal;
  out.ablation["stage"] = "stage3";

  TrainerSpec pp = spec;
  pp.trainer = "paper";
  const FitResult pr =
      fit_final(p.fit_sets.s3, p.rows_fit, p.split.train, h3, 6, pp, derive_seed(opt.seed, 301));
  TrainerSpec l = spec;
  l.trainer = "lm";
  // LM with its own progress record (time, validation MSE)
  std::vector<std::pair<double, double>> hist;
  const FitResult lr = fit_final(p.fit_sets.s3, p.rows_fit, p.split.train, h3, 6, l,
                                 derive_seed(opt.seed, 301), [&](const nn::TrainProgress& tp) {
                                   hist.emplace_back(tp.elapsed_seconds, tp.val_mse);
                                   return true;
                                 });
  double t_reach = -1;
  for (const auto& [t, v] : hist)
    if (v <= pr.result.val_mse) {
      t_reach = t;
      break;
    }
  out.lm_vs_paper = {{"paper", train_result_json(pr.result)},
                     {"lm", train_result_json(lr.result)},
                     {"paper_final_val_mse", pr.result.val_mse},
                     {"lm_seconds_to_paper_val", t_reach},
                     {"ratio", t_reach < 0 ? -1.0 : t_reach / pr.result.wall_seconds}};
  return out;
}

// --- the whole training -----------------------------------------------------
TrainOutput train_model(const CampaignData& data, const TrainOptions& opt) {
  const auto t_all = Clock::now();
  auto report = [&](double f, const std::string& what) {
    if (opt.progress && !opt.progress(f, what)) throw EvalError("training cancelled");
  };
  Prepared p = prepare_training(data, opt);
  ModelSummary sum;
  sum.seed = opt.seed;
  sum.preset = opt.preset;
  sum.search = opt.search;
  sum.folds = p.folds;
  sum.split =
      SplitIds{ids_of(data, p.split.train), ids_of(data, p.split.validation), ids_of(data, p.split.test)};
  sum.rows = RowsSummary{p.rs,
                         opt.search_stride,
                         p.rs_search.stride,
                         p.rows_train.size(),
                         p.rows_fit.size(),
                         p.rows_val.size(),
                         p.rows_search.size(),
                         p.fit_cap,
                         p.search_cap,
                         data.sample_period};
  sum.lag = p.lag;
  sum.min_lag_correlation = opt.min_lag_correlation;
  sum.lm_epochs = p.search.trainer.lm.epochs;
  sum.bp_max_iterations = p.search.trainer.bp.max_iterations;
  sum.choices = TrainChoices{p.rs.flow_target,
                             p.rs.slope_span,
                             opt.stage2_flow,
                             opt.stage2_target,
                             p.chain3 ? "cascade" : "measured",
                             p.search.trainer.bp.early_stopping,
                             opt.single_inputs,
                             opt.residual};
  sum.stopping = {opt.preset == "paper" ? "goal or max iterations" : "lm", p.search.trainer.bp.early_stopping,
                  p.search.trainer.bp.patience};
  sum.rules = opt.rules;
  sum.stage2_weights = opt.stage2_weights;
  for (Eigen::Index k = 0; k < p.stage2_noise.size(); ++k)
    sum.stage2_noise[p.fit_sets.s2.out_names[static_cast<std::size_t>(k)]] = p.stage2_noise(k);

  const NodeSearches s = search_nodes(p, opt, [&](double f, const std::string& what) {
    return !opt.progress || opt.progress(0.85 * f, what);
  });
  sum.search_results = s.found;
  sum.search_seconds = s.seconds;
  sum.three_stage_search_seconds = s.three_stage_seconds;
  for (const auto& [n, f] : s.found)
    sum.picks[n] = {f.points[static_cast<std::size_t>(f.pick_paper)].hidden,
                    f.points[static_cast<std::size_t>(f.pick_fewest)].hidden, s.used.at(n)};

  report(0.86, "final fits");
  predict::Model m;
  m.horizon = p.rs.horizon;
  m.window = p.rs.window;
  m.stride = p.rs.stride;
  m.sample_period = data.sample_period;
  m.slope_span = p.rs.slope_span;
  m.rig = {data.rig.id, data.rig.cylinder.bore, data.rig.cylinder.rod, data.rig.cylinder.stroke};
  m.trainer = opt.preset;
  const FinalFits ff = fit_finals(p, s, opt);
  const auto& fits = ff.fits;
  const double stage3_dx_gain = p.kinematic_residual ? kinematic_gain(p.rs) : 0.0;  // as stages_of's base
  m.cascade = {fits[0].net, fits[1].net, fits[2].net, stage3_dx_gain};
  m.single_bp = fits[3].net;
  m.has_single_bp = true;
  m.ensemble.rule = ff.rule;
  for (std::size_t g = 0; g < 3; ++g)
    m.ensemble.members[g] = {fits[4 + 3 * g].net, fits[5 + 3 * g].net, fits[6 + 3 * g].net, stage3_dx_gain};
  m.has_ensemble = true;
  for (std::size_t k = 0; k < FinalFits::kCount; ++k)
    sum.final_fits[FinalFits::names()[k]] = fit_summary(fits[k]);

  report(0.95, "baselines");
  const BaselineFits b = fit_baselines(data, p);
  m.baselines.kinematic_n = b.kinematic_n;
  m.baselines.eq17_k1 = b.eq17.k1;
  m.baselines.eq17_k2 = b.eq17.k2;
  m.baselines.eq17_eb = b.eq17.eb;
  sum.eq17 = Eq17Summary{b.eq17.k1, b.eq17.k2, b.eq17.eb, b.eq17.eb_identified};
  m.envelope = envelope_of(p.rows_train);

  const Choice c = choose_best(data, m, p);
  m.best = sum.best = c.best;
  sum.validation_rmse_um = c.validation_rmse_um;

  if (opt.studies) {
    report(0.97, "studies");
    Studies st = run_studies(p, s, opt);
    sum.ablation = std::move(st.ablation);
    sum.lm_vs_paper = std::move(st.lm_vs_paper);
  }
  sum.train_seconds = since(t_all);
  m.summary_json = to_json(sum).dump();
  report(1.0, "done");
  return {m, sum};
}

}  // namespace hydrocast::eval
