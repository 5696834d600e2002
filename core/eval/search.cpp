// SPDX-License-Identifier: GPL-3.0-or-later
#include "eval/search.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "eval/split.hpp"

namespace hydrocast::eval {

std::uint64_t derive_seed(std::uint64_t base, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  std::uint64_t z = base;
  for (std::uint64_t v : {a, b, c}) {
    z += 0x9E3779B97F4A7C15ULL + v;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
  }
  return z;
}

void parallel_for(int n, int threads, const std::function<void(int)>& fn) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, std::max(n, 1));
  std::atomic<int> next{0};
  std::exception_ptr err;
  std::mutex m;
  auto work = [&] {
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= n) return;
      {
        std::lock_guard<std::mutex> lk(m);
        if (err) return;
      }
      try {
        fn(i);
      } catch (...) {
        std::lock_guard<std::mutex> lk(m);
        if (!err) err = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (err) std::rethrow_exception(err);
}

StageData select_strokes(const StageData& d, const std::vector<Row>& rows, const std::vector<int>& strokes) {
  int maxs = 0;
  for (const Row& r : rows) maxs = std::max(maxs, r.stroke);
  for (int s : strokes) maxs = std::max(maxs, s);
  std::vector<char> in(static_cast<std::size_t>(maxs) + 1, 0);
  for (int s : strokes) in[static_cast<std::size_t>(s)] = 1;
  std::vector<Eigen::Index> cols;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (in[static_cast<std::size_t>(rows[k].stroke)]) cols.push_back(static_cast<Eigen::Index>(k));
  StageData out;
  out.in_names = d.in_names;
  out.out_names = d.out_names;
  out.fixed = d.fixed;
  out.target_noise = d.target_noise;
  out.slope_input = d.slope_input;
  out.slope_gain = d.slope_gain;
  if (d.base.size() > 0) out.base.resize(static_cast<Eigen::Index>(cols.size()));
  out.x.resize(d.x.rows(), static_cast<Eigen::Index>(cols.size()));
  out.y.resize(d.y.rows(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t k = 0; k < cols.size(); ++k) {
    out.x.col(static_cast<Eigen::Index>(k)) = d.x.col(cols[k]);
    out.y.col(static_cast<Eigen::Index>(k)) = d.y.col(cols[k]);
    if (d.base.size() > 0) out.base(static_cast<Eigen::Index>(k)) = d.base(cols[k]);
  }
  return out;
}

namespace {
Eigen::MatrixXd targets_of(const StageData& d, int residual_input) {
  Eigen::MatrixXd y = d.y;
  if (residual_input >= 0) y.row(0) -= d.x.row(residual_input);
  if (residual_input >= 0 && d.slope_input >= 0) y.row(0) -= d.slope_gain * d.x.row(d.slope_input);
  if (d.base.size() > 0) y.row(0) -= d.base;
  if (residual_input == kResidualAll) y -= d.x.topRows(y.rows());
  return y;
}
}  // namespace

Eigen::VectorXd inverse_noise_weights(const Eigen::VectorXd& s) {
  Eigen::VectorXd w(s.size());
  for (Eigen::Index o = 0; o < s.size(); ++o) {
    if (!(s(o) > 0.0) || !std::isfinite(s(o))) return {};  // an output without measurable noise
    w(o) = 1.0 / (s(o) * s(o));
  }
  return w * (static_cast<double>(s.size()) / w.sum());
}

Eigen::VectorXd output_weights(const StageData& d, const nn::MinMaxScaler& out) {
  const Eigen::Index k = d.y.rows();
  if (d.target_noise.size() != k) return {};
  Eigen::VectorXd s(k);  // the noise in the network's (scaled) units
  for (Eigen::Index o = 0; o < k; ++o)
    s(o) = std::abs(out.transform_value(o, d.target_noise(o)) - out.transform_value(o, 0.0));
  return inverse_noise_weights(s);
}

double paper_goal_mse(bool displacement_target, double target_range) {
  if (!displacement_target || !(target_range > 0.0)) return nn::kPaperGoalMse;
  const double e = nn::kPaperTolerance / target_range;
  return e * e;
}

FitResult fit_stage(const StageData& train, const StageData* stop, const std::vector<int>& hidden,
                    int residual_input, const TrainerSpec& spec, std::uint64_t seed,
                    const nn::ProgressFn& progress) {
  FitResult f;
  auto& s = f.net;
  s.residual_input = residual_input >= 0 ? residual_input : -1;
  s.residual_all = residual_input == kResidualAll;
  if (residual_input >= 0 && train.slope_input >= 0) {
    s.slope_input = train.slope_input;
    s.slope_gain = train.slope_gain;
  }
  if (s.residual_all && train.y.rows() > train.x.rows())
    throw EvalError("a change-over-input network needs an input for every output");
  s.in = nn::MinMaxScaler(train.x.rows(), train.in_names);
  for (int c : train.fixed) s.in.set_fixed(c);
  s.in.fit(train.x);
  const Eigen::MatrixXd y = targets_of(train, residual_input);
  std::vector<std::string> on = train.out_names;
  if (residual_input >= 0) on[0] = "d" + on[0];
  if (s.residual_all)
    for (auto& n : on) n = "d" + n;
  s.out = nn::MinMaxScaler(y.rows(), on);
  s.out.fit(y);
  const Eigen::VectorXd w = output_weights(train, s.out);
  nn::Dataset tr{s.in.transform(train.x), s.out.transform(y), w};
  nn::Dataset va;
  const bool has_stop = stop && stop->x.cols() > 0;
  if (has_stop)
    va = nn::Dataset{s.in.transform(stop->x), s.out.transform(targets_of(*stop, residual_input)), w};
  s.net = nn::Mlp(static_cast<int>(train.x.rows()), hidden, static_cast<int>(train.y.rows()));
  if (spec.trainer == "lm") {
    f.result = nn::train_lm(s.net, tr, has_stop ? &va : nullptr, spec.lm, seed, progress);
  } else if (spec.trainer == "paper") {
    nn::BackpropConfig c = spec.bp;
    c.early_stopping = c.early_stopping && has_stop;
    c.validation_history = false;  // only the result's validation MSE is read
    // the displacement networks learn x1 - x0 (residual_input >= 0)
    c.goal_mse = paper_goal_mse(residual_input >= 0, y.row(0).maxCoeff() - y.row(0).minCoeff());
    f.goal_mse = c.goal_mse;
    f.result = nn::train_backprop(s.net, tr, has_stop ? &va : nullptr, c, seed, progress);
  } else {
    throw EvalError("unknown trainer '" + spec.trainer + "' (paper, lm)");
  }
  return f;
}

Eigen::MatrixXd predict_batch(const predict::ScaledNet& net, const Eigen::MatrixXd& raw_x) {
  Eigen::MatrixXd y = net.out.inverse_transform(net.net.forward(net.in.transform(raw_x)));
  if (net.residual_input >= 0) y.row(0) += raw_x.row(net.residual_input);
  if (net.slope_input >= 0) y.row(0) += net.slope_gain * raw_x.row(net.slope_input);
  if (net.residual_all) y += raw_x.topRows(y.rows());
  return y;
}

int CvPoint::total_nodes() const {
  int n = 0;
  for (int h : hidden) n += h;
  return n;
}

int pick_paper(const std::vector<CvPoint>& pts, bool multi_output, const PickRules& rules) {
  int best = 0;
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (pts[i].score < pts[static_cast<std::size_t>(best)].score) best = static_cast<int>(i);
  if (!multi_output) return best;
  const std::size_t k = pts.front().rmse.size();
  std::vector<double> lo(k, INFINITY);
  for (const auto& p : pts)
    for (std::size_t o = 0; o < k; ++o) lo[o] = std::min(lo[o], p.rmse[o]);
  int pick = -1;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    bool ok = true;
    for (std::size_t o = 0; o < k; ++o) ok = ok && pts[i].rmse[o] <= (1.0 + rules.output_threshold) * lo[o];
    if (!ok) continue;
    if (pick < 0 || pts[i].total_nodes() < pts[static_cast<std::size_t>(pick)].total_nodes() ||
        (pts[i].total_nodes() == pts[static_cast<std::size_t>(pick)].total_nodes() &&
         pts[i].score < pts[static_cast<std::size_t>(pick)].score))
      pick = static_cast<int>(i);
  }
  return pick < 0 ? best : pick;
}

int pick_fewest(const std::vector<CvPoint>& pts, const PickRules& rules) {
  double best = INFINITY;
  for (const auto& p : pts) best = std::min(best, p.score);
  const double lim = (1.0 + rules.fewest_tolerance) * std::sqrt(best);
  int pick = -1;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (std::sqrt(pts[i].score) > lim) continue;
    if (pick < 0 || pts[i].total_nodes() < pts[static_cast<std::size_t>(pick)].total_nodes() ||
        (pts[i].total_nodes() == pts[static_cast<std::size_t>(pick)].total_nodes() &&
         pts[i].score < pts[static_cast<std::size_t>(pick)].score))
      pick = static_cast<int>(i);
  }
  return pick;
}

std::vector<double> cv_task(const StageData& data, const std::vector<Row>& rows,
                            const std::vector<int>& strokes, const std::vector<std::vector<int>>& folds,
                            const std::vector<int>& hidden, int fold, int residual_input,
                            const SearchSettings& s, std::uint64_t task_seed) {
  const std::vector<int>& held = folds[static_cast<std::size_t>(fold)];
  std::vector<int> train = complement(strokes, held);
  shuffle(train, derive_seed(task_seed, 1));
  const std::size_t nstop = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::lround(s.trainer.inner_fraction * train.size())), 1, train.size() - 1);
  std::vector<int> stop(train.begin(), train.begin() + static_cast<std::ptrdiff_t>(nstop));
  std::vector<int> fit(train.begin() + static_cast<std::ptrdiff_t>(nstop), train.end());
  std::sort(stop.begin(), stop.end());
  std::sort(fit.begin(), fit.end());
  const StageData dfit = select_strokes(data, rows, fit);
  const StageData dstop = select_strokes(data, rows, stop);
  const StageData dheld = select_strokes(data, rows, held);
  const FitResult f = fit_stage(dfit, &dstop, hidden, residual_input, s.trainer, derive_seed(task_seed, 2));
  Eigen::MatrixXd p = predict_batch(f.net, dheld.x);
  if (dheld.base.size() > 0) p.row(0) += dheld.base;
  std::vector<double> out;
  for (Eigen::Index o = 0; o < dheld.y.rows(); ++o) out.push_back((p.row(o) - dheld.y.row(o)).squaredNorm());
  out.push_back(static_cast<double>(dheld.y.cols()));
  return out;
}

StageSearch node_search(const std::string& stage, const StageData& data, const std::vector<Row>& rows,
                        const std::vector<int>& strokes, const std::vector<std::vector<int>>& candidates,
                        int residual_input, const SearchSettings& s,
                        const std::function<bool(int, int)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  check_not_constant(data, stage);
  const auto folds = kfold(strokes, s.folds, derive_seed(s.seed, 7));
  const int nc = static_cast<int>(candidates.size()), nt = nc * s.folds;
  if (s.ranks < 1 || s.rank < 0 || s.rank >= s.ranks || (s.ranks > 1 && !s.combine))
    throw EvalError(stage + ": bad distribution (rank " + std::to_string(s.rank) + " of " +
                    std::to_string(s.ranks) + ")");
  std::vector<int> mine;
  for (int t = 0; t < nt; ++t)
    if (t % s.ranks == s.rank) mine.push_back(t);
  // the largest networks first, so that the threads finish together (each
  // task has its own seed: the order does not change its result)
  const auto cost = [&](int t) {
    const std::vector<int>& h = candidates[static_cast<std::size_t>(t / s.folds)];
    long units = data.x.rows(), c = 0;
    for (int n : h) c += units * n, units = n;
    return c + units * data.y.rows();
  };
  std::stable_sort(mine.begin(), mine.end(), [&](int a, int b) { return cost(a) > cost(b); });
  const int nmine = static_cast<int>(mine.size());
  std::vector<std::vector<double>> res(static_cast<std::size_t>(nt));
  std::atomic<int> done{0};
  std::atomic<bool> cancelled{false};
  std::mutex pm;
  const Eigen::MatrixXd y = targets_of(data, residual_input);
  // each output's weight in the score: 1 with unknown noise, else 1 / noise^2
  // in range units (mean 1), as fit_stage weighs the loss
  const auto K = static_cast<std::size_t>(y.rows());
  std::vector<double> range(K), weight(K, 1.0);
  for (std::size_t o = 0; o < K; ++o)
    range[o] =
        y.row(static_cast<Eigen::Index>(o)).maxCoeff() - y.row(static_cast<Eigen::Index>(o)).minCoeff();
  if (data.target_noise.size() == static_cast<Eigen::Index>(K)) {
    Eigen::VectorXd s(data.target_noise.size());  // the noise in range units
    for (std::size_t o = 0; o < K; ++o)
      s(static_cast<Eigen::Index>(o)) = data.target_noise(static_cast<Eigen::Index>(o)) / range[o];
    const Eigen::VectorXd w = inverse_noise_weights(s);
    for (std::size_t o = 0; o < K && w.size() > 0; ++o) weight[o] = w(static_cast<Eigen::Index>(o));
  }
  const auto score_of = [&](const std::vector<double>& rmse) {
    double score = 0;
    for (std::size_t o = 0; o < K; ++o)
      score += weight[o] * (rmse[o] / range[o]) * (rmse[o] / range[o]) / static_cast<double>(K);
    return score;
  };
  const auto fold_score = [&](const std::vector<double>& r) {
    // r: each output's SSE on the held-out fold, then its row count
    std::vector<double> rmse(K);
    for (std::size_t o = 0; o < K; ++o) rmse[o] = std::sqrt(r[o] / std::max(r[K], 1.0));
    return score_of(rmse);
  };
  parallel_for(nmine, s.threads, [&](int i) {
    if (cancelled) return;
    const int t = mine[static_cast<std::size_t>(i)];
    const int c = t / s.folds, k = t % s.folds;
    res[static_cast<std::size_t>(t)] =
        cv_task(data, rows, strokes, folds, candidates[static_cast<std::size_t>(c)], k, residual_input, s,
                derive_seed(s.seed, std::hash<std::string>{}(stage), static_cast<std::uint64_t>(c),
                            static_cast<std::uint64_t>(k)));
    const int d = ++done;
    if (progress || s.task_done) {
      std::lock_guard<std::mutex> lk(pm);
      if (s.task_done) s.task_done(c, k, fold_score(res[static_cast<std::size_t>(t)]));
      if (progress && !progress(d, nmine)) cancelled = true;
    }
  });
  if (cancelled) throw EvalError(stage + ": node search cancelled");
  if (s.ranks > 1) {
    const std::size_t w = static_cast<std::size_t>(y.rows()) + 1;  // outputs' SSE + row count
    std::vector<double> flat(static_cast<std::size_t>(nt) * w, 0.0);
    for (int t : mine)
      std::copy(res[static_cast<std::size_t>(t)].begin(), res[static_cast<std::size_t>(t)].end(),
                flat.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(t) * w));
    s.combine(flat);
    for (int t = 0; t < nt; ++t)
      res[static_cast<std::size_t>(t)].assign(
          flat.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(t) * w),
          flat.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(t + 1) * w));
  }
  StageSearch out;
  out.stage = stage;
  for (int c = 0; c < nc; ++c) {
    CvPoint p;
    p.hidden = candidates[static_cast<std::size_t>(c)];
    std::vector<double> sse(K, 0.0);
    double n = 0;
    for (int k = 0; k < s.folds; ++k) {
      const auto& r = res[static_cast<std::size_t>(c * s.folds + k)];
      std::vector<double> fr;
      for (std::size_t o = 0; o < K; ++o) {
        fr.push_back(std::sqrt(r[o] / std::max(r[K], 1.0)));
        sse[o] += r[o];
      }
      n += r[K];
      p.fold_rmse.push_back(fr);
    }
    for (std::size_t o = 0; o < K; ++o) p.rmse.push_back(std::sqrt(sse[o] / std::max(n, 1.0)));
    p.score = score_of(p.rmse);
    out.points.push_back(p);
  }
  out.pick_paper = pick_paper(out.points, y.rows() > 1, s.rules);
  out.pick_fewest = pick_fewest(out.points, s.rules);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

nlohmann::json search_json(const StageSearch& s) {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : s.points)
    pts.push_back(
        {{"hidden", p.hidden}, {"cv_rmse", p.rmse}, {"cv_score", p.score}, {"fold_rmse", p.fold_rmse}});
  return {{"stage", s.stage},
          {"points", pts},
          {"pick_paper_rule", s.points.at(static_cast<std::size_t>(s.pick_paper)).hidden},
          {"pick_fewest_rule", s.points.at(static_cast<std::size_t>(s.pick_fewest)).hidden},
          {"seconds", s.seconds}};
}

}  // namespace hydrocast::eval
