// SPDX-License-Identifier: GPL-3.0-or-later
#include "eval/stop_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "common/enum_names.hpp"
#include "eval/dataset.hpp"
#include "eval/search.hpp"
#include "nn/levenberg_marquardt.hpp"
#include "nn/model_json.hpp"
#include "rig/random.hpp"

namespace hydrocast::eval {
namespace {

constexpr int kShortSamples = 20;  // 20 ms at the 1 kHz loop: the short speed and the rates

constexpr EnumNames<StopOracle, 3> kStopOracleNames{
    {{{StopOracle::none, "none"}, {StopOracle::now, "now"}, {StopOracle::future, "future"}}}};

}  // namespace

const char* to_string(StopOracle o) { return kStopOracleNames.name(o).data(); }

StopOracle parse_stop_oracle(const std::string& s) {
  return kStopOracleNames.parse<std::invalid_argument>(s, "stop oracle");
}

const std::array<const char*, ScheduleFeatures::kCount>& ScheduleFeatures::names(StopOracle o) {
  static const std::array<const char*, kCount> none = {"", "", "", "", "", ""};
  static const std::array<const char*, kCount> now = {
      "load disturbance now [MPa]",   "its rate over 5 ms [MPa/s]",   "(unused)",
      "flow disturbance now [L/min]", "its rate over 5 ms [L/min/s]", "(unused)"};
  static const std::array<const char*, kCount> future = {"load change over the next 20 ms [MPa]",
                                                         "over the next 40 ms [MPa]",
                                                         "over the next 60 ms [MPa]",
                                                         "flow change over the next 20 ms [L/min]",
                                                         "over the next 40 ms [L/min]",
                                                         "over the next 60 ms [L/min]"};
  return o == StopOracle::now ? now : o == StopOracle::future ? future : none;
}

ScheduleTracker::ScheduleTracker(const rig::Scenario& s, StopOracle o)
    : scenario_(s), oracle_(o), onset_(s.disturbances.size(), std::numeric_limits<double>::quiet_NaN()) {}

ScheduleFeatures ScheduleTracker::at(const History& h) {
  ScheduleFeatures f;
  if (oracle_ == StopOracle::none) return f;
  for (; seen_ < h.size(); ++seen_)
    for (std::size_t d = 0; d < onset_.size(); ++d)
      if (std::isnan(onset_[d]) && h.x[seen_] >= scenario_.disturbances[d].at_position)
        onset_[d] = h.t[seen_];
  if (h.size() == 0) return f;
  const double t = h.t.back();
  for (std::size_t d = 0; d < onset_.size(); ++d) {
    if (std::isnan(onset_[d])) continue;  // not begun: unknowable at the decision
    const rig::Disturbance& dist = scenario_.disturbances[d];
    const double lead = t - onset_[d];
    const bool flow = dist.kind == rig::Disturbance::Kind::flow_step;
    const double unit = flow ? 6e4 : 1e-6;  // m^3/s to L/min, Pa to MPa
    const std::size_t at = flow ? 3 : 0;
    const double v = dist.value(lead);
    if (oracle_ == StopOracle::now) {
      f.z[at] += v * unit;
      f.z[at + 1] += (v - dist.value(lead - 0.005)) / 0.005 * unit;
    } else {
      for (std::size_t q = 0; q < 3; ++q)
        f.z[at + q] += (dist.value(lead + 0.020 * static_cast<double>(q + 1)) - v) * unit;
    }
  }
  return f;
}

const std::array<const char*, StopFeatures::kCount>& StopFeatures::names() {
  static const std::array<const char*, kCount> n = {"base travel [mm]",
                                                    "kinematic travel [mm]",
                                                    "speed [mm/s]",
                                                    "speed over 20 ms [mm/s]",
                                                    "cap pressure [MPa]",
                                                    "rod pressure [MPa]",
                                                    "cap pressure rate [MPa/s]",
                                                    "rod pressure rate [MPa/s]",
                                                    "flow [L/min]",
                                                    "stopping delay [ms]",
                                                    "cap pressure minus its mean [MPa]",
                                                    "rod pressure minus its mean [MPa]",
                                                    "speed over 50 ms [mm/s]"};
  return n;
}

StopFeatures stop_features(const History& h, double base_position, const DelayMap& map, int n) {
  StopFeatures f;
  const CommandState c = command_state(h, n);
  const double delay = map(c);
  const double x0 = h.x.back();
  f.base_travel = base_position - x0;
  const CommandState recent = command_state(h, kShortSamples / 2);
  f.z = {f.base_travel * 1e3,
         c.speed * delay * 1e3,
         c.speed * 1e3,
         h.speed(kShortSamples) * 1e3,
         recent.pn * 1e-6,
         recent.pr * 1e-6,
         h.rate(h.pn, kShortSamples) * 1e-6,
         h.rate(h.pr, kShortSamples) * 1e-6,
         recent.qs * 6e4,
         delay * 1e3,
         (recent.pn - c.pn) * 1e-6,
         (recent.pr - c.pr) * 1e-6,
         h.speed(50) * 1e3};
  return f;
}

std::vector<StopPoint> collect_stop_points(
    const std::function<std::unique_ptr<PositioningPlant>()>& make_plant,
    const std::vector<Condition>& conditions, const PositionPredictor& base, const DelayMap& map, int n,
    const StopCollectSettings& s) {
  const int per = std::max(1, s.approaches_per_condition);
  const int jobs = static_cast<int>(conditions.size()) * per;
  std::vector<StopPoint> pts(static_cast<std::size_t>(jobs));
  std::vector<char> ok(static_cast<std::size_t>(jobs), 0);
  const int threads = std::max(1, std::min(s.threads, jobs));
  parallel_for(threads, threads, [&](int w) {
    std::unique_ptr<PositioningPlant> plant = make_plant();
    for (int j = w; j < jobs; j += threads) {
      const std::size_t ci = static_cast<std::size_t>(j / per);
      const std::uint64_t seed = derive_seed(s.seed, 0x53544F50ull, static_cast<std::uint64_t>(j));
      std::uint64_t st = seed;
      const double u = static_cast<double>(rig::splitmix64(st) >> 11) * 0x1.0p-53;
      const double target = s.target_lo + (s.target_hi - s.target_lo) * u;
      const rig::Scenario dist =
          s.disturbance ? s.disturbance(conditions[ci], target, seed) : rig::Scenario{};
      // the decision's state, kept by the closing strategy at every sample (the last one is the close)
      StopFeatures at;
      ScheduleFeatures sched;
      ScheduleTracker tracker(dist, s.oracle);
      double t_k = 0.0, v_k = 0.0, x_k = 0.0, t_start = 0.0;
      StrategySpec spec;
      spec.kind = Strategy::model;
      spec.predict = [&](const History& h) {
        const double p = base(h);
        if (!std::isfinite(p)) return p;
        at = stop_features(h, p, map, n);
        sched = tracker.at(h);
        t_k = h.t.back();
        t_start = h.t.front() - h.period;
        v_k = h.speed(s.loop.speed_samples);
        x_k = h.x.back();
        return p;
      };
      const PositioningRun r = run_positioning(*plant, conditions[ci], seed, target, spec, s.loop, &dist);
      if (!r.reached || !r.stopped || !std::isfinite(r.x_rest)) continue;
      const double tau = std::max(0.0, r.t_close - (t_k - t_start));
      StopPoint& p = pts[static_cast<std::size_t>(j)];
      p.features = at;
      p.schedule = sched;
      p.travel = r.x_rest - x_k - v_k * tau;
      p.condition = static_cast<int>(ci);
      p.scenario = r.scenario;
      if (!dist.disturbances.empty() && v_k > 0.0) {
        double onset = INFINITY;
        for (const auto& d : dist.disturbances) onset = std::min(onset, d.at_position);
        p.onset_lead = (x_k - onset) / v_k;
      }
      ok[static_cast<std::size_t>(j)] = 1;
    }
  });
  std::vector<StopPoint> out;
  for (std::size_t j = 0; j < pts.size(); ++j)
    if (ok[j]) out.push_back(std::move(pts[j]));
  return out;
}

namespace {

// the network's input i of a point: the sensor features, then the schedule's
double stop_input(const StopFeatures& f, const ScheduleFeatures& s, int i) {
  return i < StopFeatures::kCount ? f.z[static_cast<std::size_t>(i)]
                                  : s.z[static_cast<std::size_t>(i - StopFeatures::kCount)];
}

}  // namespace

double StopModel::correction(const StopFeatures& f, const ScheduleFeatures& s) const {
  if (!fitted) return 0.0;
  Eigen::VectorXd x(inputs());
  for (int i = 0; i < inputs(); ++i) x(i) = in.transform_value(i, stop_input(f, s, i));
  const Eigen::VectorXd y = net.forward_one(x);
  return out.inverse_value(0, y(0)) * 1e-3;  // mm to m
}

StopFit fit_stop_model(const std::vector<StopPoint>& points, const std::vector<int>& hidden_candidates,
                       std::uint64_t seed, StopOracle oracle) {
  StopFit fit;
  fit.model.oracle = oracle;
  const int inputs = StopModel::inputs_for(oracle);
  std::vector<const StopPoint*> tr, va;
  // a disturbance that starts after the decision is in no signal the model reads: such points would
  // only teach it the mean of what it cannot know, so they are left out of the fit
  for (const auto& p : points)
    if (!(p.onset_lead < 0.0)) (p.condition % 5 == 4 ? va : tr).push_back(&p);
  fit.train_points = tr.size();
  fit.validation_points = va.size();
  if (tr.size() < 4 * static_cast<std::size_t>(inputs) || va.empty()) return fit;  // too few to learn from
  auto matrices = [inputs](const std::vector<const StopPoint*>& set) {
    Eigen::MatrixXd x(inputs, static_cast<Eigen::Index>(set.size()));
    Eigen::MatrixXd y(1, static_cast<Eigen::Index>(set.size()));
    for (std::size_t j = 0; j < set.size(); ++j) {
      for (int i = 0; i < inputs; ++i)
        x(i, static_cast<Eigen::Index>(j)) = stop_input(set[j]->features, set[j]->schedule, i);
      y(0, static_cast<Eigen::Index>(j)) = set[j]->residual() * 1e3;  // mm
    }
    return std::pair{x, y};
  };
  auto [xt, yt] = matrices(tr);
  auto [xv, yv] = matrices(va);
  StopModel m;
  m.oracle = oracle;
  m.in = nn::MinMaxScaler(inputs);
  m.out = nn::MinMaxScaler(1);
  // a feature constant over the training points (a campaign at one temperature, say) is fixed
  for (int i = 0; i < inputs; ++i)
    if (xt.row(i).maxCoeff() == xt.row(i).minCoeff()) m.in.set_fixed(i);
  m.in.fit(xt);
  m.out.fit(yt);
  nn::Dataset dt{m.in.transform(xt), m.out.transform(yt)};
  nn::Dataset dv{m.in.transform(xv), m.out.transform(yv)};
  auto rms = [](const Eigen::MatrixXd& r) {
    return std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
  };
  fit.base_validation_rms = rms(yv) * 1e-3;
  double best = fit.base_validation_rms;
  nn::LmConfig lm;
  lm.epochs = 300;
  for (int h : hidden_candidates) {
    nn::Mlp net(inputs, {h}, 1);
    nn::train_lm(net, dt, &dv, lm, derive_seed(seed, static_cast<std::uint64_t>(h)));
    StopModel cand = m;
    cand.net = net;
    cand.fitted = true;
    Eigen::MatrixXd rv(1, static_cast<Eigen::Index>(va.size()));
    for (std::size_t j = 0; j < va.size(); ++j)
      rv(0, static_cast<Eigen::Index>(j)) =
          va[j]->residual() - cand.correction(va[j]->features, va[j]->schedule);
    const double v = rms(rv);
    fit.candidates.push_back(h);
    fit.candidate_validation_rms.push_back(v);
    if (v < best) {
      best = v;
      fit.model = cand;
      fit.hidden = h;
      Eigen::MatrixXd rt(1, static_cast<Eigen::Index>(tr.size()));
      for (std::size_t j = 0; j < tr.size(); ++j)
        rt(0, static_cast<Eigen::Index>(j)) =
            tr[j]->residual() - cand.correction(tr[j]->features, tr[j]->schedule);
      fit.train_rms = rms(rt);
    }
  }
  fit.validation_rms = best;
  if (!fit.model.fitted) {
    Eigen::MatrixXd rt(1, static_cast<Eigen::Index>(tr.size()));
    for (std::size_t j = 0; j < tr.size(); ++j) rt(0, static_cast<Eigen::Index>(j)) = tr[j]->residual();
    fit.train_rms = rms(rt);
  }
  return fit;
}

PositionPredictor with_stop_model(PositionPredictor base, std::shared_ptr<const StopModel> model,
                                  const DelayMap& map, int n) {
  return [base = std::move(base), model = std::move(model), map, n](const History& h) {
    const double p = base(h);
    if (!std::isfinite(p) || !model->fitted) return p;
    return p + model->correction(stop_features(h, p, map, n));
  };
}

std::function<PositionPredictor(const rig::Scenario&)> with_stop_model_schedule(
    PositionPredictor base, std::shared_ptr<const StopModel> model, const DelayMap& map, int n) {
  return [base = std::move(base), model = std::move(model), map,
          n](const rig::Scenario& s) -> PositionPredictor {
    return [base, model, map, n, tracker = ScheduleTracker(s, model->oracle)](const History& h) mutable {
      const double p = base(h);
      if (!std::isfinite(p) || !model->fitted) return p;
      // the tracker scans the samples it has not seen yet, so calls may skip samples
      return p + model->correction(stop_features(h, p, map, n), tracker.at(h));
    };
  };
}

nlohmann::json stop_fit_json(const StopFit& f) {
  nlohmann::json names = nlohmann::json::array();
  for (const char* n : StopFeatures::names()) names.push_back(n);
  if (f.model.oracle != StopOracle::none)
    for (const char* n : ScheduleFeatures::names(f.model.oracle)) names.push_back(n);
  nlohmann::json cands = nlohmann::json::array();
  for (std::size_t i = 0; i < f.candidates.size(); ++i)
    cands.push_back(
        {{"hidden", f.candidates[i]}, {"validation_rms_mm", f.candidate_validation_rms[i] * 1e3}});
  return {{"fitted", f.model.fitted},
          {"oracle", to_string(f.model.oracle)},
          {"hidden", f.hidden},
          {"features", names},
          {"train_points", f.train_points},
          {"validation_points", f.validation_points},
          {"train_rms_mm", f.train_rms * 1e3},
          {"validation_rms_mm", f.validation_rms * 1e3},
          {"base_validation_rms_mm", f.base_validation_rms * 1e3},
          {"candidates", cands}};
}

}  // namespace hydrocast::eval
