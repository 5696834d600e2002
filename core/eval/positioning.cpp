// SPDX-License-Identifier: GPL-3.0-or-later
#include "eval/positioning.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numbers>
#include <ostream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "common/enum_names.hpp"
#include "eval/dataset.hpp"
#include "eval/summary.hpp"
#include "numeric/least_squares.hpp"
#include "numeric/line_fit.hpp"
#include "predict/reference.hpp"
#include "rig/campaign_runner.hpp"
#include "rig/random.hpp"
#include "rig/rig_model.hpp"
#include "rig/simulated_rig.hpp"

namespace hydrocast::eval {

// --- the digital twin --------------------------------------------------------

struct TwinPlant::Impl {
  rig::RigConfig cfg;
  double rest_time = 0.5;
  std::unique_ptr<rig::SimulatedRig> rig;
  Condition condition;
  std::vector<rig::Disturbance> pending;
  rig::DisturbanceSchedule schedule;
};

TwinPlant::TwinPlant(rig::RigConfig rig, double rest_time) : impl_(std::make_unique<Impl>()) {
  impl_->cfg = std::move(rig);
  impl_->rest_time = rest_time;
}
TwinPlant::~TwinPlant() = default;

void TwinPlant::prepare(const Condition& c, std::uint64_t seed) {
  auto& r = impl_->rig;
  r = std::make_unique<rig::SimulatedRig>(impl_->cfg, seed, c.temp_c, c.load_pa);
  impl_->condition = c;
  impl_->pending.clear();
  impl_->schedule.clear();
  const double dt = 0.01;
  rig::retract_and_set_flow(*r, c, dt);
  const double t_rest = r->time();
  while (r->time() - t_rest < impl_->rest_time) r->next_sample(dt);
}

void TwinPlant::command_valve7(int position) {
  rig::RigInputs u = impl_->rig->inputs();
  u.valve7 = position;
  impl_->rig->command(u);
}

void TwinPlant::advance_to(double t) {
  if (t > impl_->rig->time()) impl_->rig->simulator().advance(t);
}

void TwinPlant::arm_disturbance(const rig::Disturbance& d) { impl_->pending.push_back(d); }

PlantSample TwinPlant::sample(double dt) {
  const Sample s = impl_->rig->next_sample(dt);
  rig::start_due_disturbances(*impl_->rig, impl_->condition, impl_->pending, impl_->schedule, s);
  PlantSample p;
  p.t = s.t;
  p.measured = s.measured;
  p.x_true = impl_->rig->state()[rig::kX] * 1e-3;
  p.v_true = impl_->rig->state()[rig::kV];
  return p;
}

double TwinPlant::time() const { return impl_->rig ? impl_->rig->time() : 0.0; }

double TwinPlant::linearity_error(double x) const {
  if (!impl_->rig) throw std::logic_error("TwinPlant: prepare() first");
  return impl_->rig->sensors().linearity_error(x);
}

// --- the plant computed by hand ---------------------------------------------

SyntheticPlant::SyntheticPlant(Params p) : p_(std::move(p)) {
  if (!p_.speed) {
    const double s0 = std::numbers::pi * 0.025 * 0.025;
    p_.speed = [s0](const Condition& c) { return c.flow_m3s / s0; };
  }
}

void SyntheticPlant::prepare(const Condition& c, std::uint64_t) {
  v_ = p_.speed(c);
  dead_ = p_.dead_time_of ? p_.dead_time_of(c) : p_.dead_time;
  pn_ = c.load_pa;
  temp_ = c.temp_c;
  t_ = 0.0;
  x_ = p_.x_start;
  valve_ = 0;
  moving_ = false;
  t_cmd_ = 0.0;
  x_cmd_ = x_;
}

double SyntheticPlant::position_at(double t) const {
  if (!moving_) return x_cmd_;
  const double e = t - t_cmd_;
  if (valve_ > 0) return x_cmd_ + v_ * e;
  // centred: opening 1 for dead_time, then exp(-(e - dead_time) / tau)
  const double open = std::min(e, dead_);
  const double decay = std::max(e - dead_, 0.0);
  return x_cmd_ + v_ * open + v_ * p_.tau * (1.0 - std::exp(-decay / p_.tau));
}

double SyntheticPlant::speed_at(double t) const {
  if (!moving_) return 0.0;
  const double e = t - t_cmd_;
  if (valve_ > 0 || e < dead_) return v_;
  return v_ * std::exp(-(e - dead_) / p_.tau);
}

void SyntheticPlant::command_valve7(int position) {
  // only extend and centre are modelled; a command starts from the position reached
  const int v = position > 0 ? 1 : 0;
  if (v == valve_) return;
  x_cmd_ = position_at(t_);
  t_cmd_ = t_;
  valve_ = v;
  moving_ = moving_ || v > 0;
  x_ = x_cmd_;
}

void SyntheticPlant::advance_to(double t) {
  if (t > t_) t_ = t;
  x_ = position_at(t_);
}

PlantSample SyntheticPlant::sample(double dt) {
  advance_to(t_ + dt);
  PlantSample s;
  s.t = t_;
  s.x_true = x_;
  s.v_true = speed_at(t_);
  double xm = x_ + p_.offset;
  if (p_.resolution > 0.0) xm = std::round(xm / p_.resolution) * p_.resolution;
  s.measured.x = xm;
  s.measured.pn = pn_;
  s.measured.pr = 0.2e6;
  s.measured.qs = v_ * std::numbers::pi * 0.025 * 0.025;
  s.measured.temp = temp_;
  return s;
}

// --- history ------------------------------------------------------------------

void History::push(double time, const Reading& r) {
  auto put = [](std::vector<double>& v, double value) {
    if (std::isfinite(value) || v.empty())
      v.push_back(value);
    else
      v.push_back(v.back());
  };
  t.push_back(time);
  put(pn, r.pn);
  put(pr, r.pr);
  put(qs, r.qs);
  put(temp, r.temp);
  put(x, r.x);
}

namespace {

/// Least-squares line through the last n samples of one series of the history: slope per second and
/// value at the last sample.
std::pair<double, double> fit_last(const History& h, const std::vector<double>& v, int n) {
  const int m = std::min<int>(n, static_cast<int>(v.size()));
  if (m < 2) return {0.0, v.empty() ? 0.0 : v.back()};
  const std::size_t first = v.size() - static_cast<std::size_t>(m);
  // abscissa in samples relative to the last sample: -(m-1) .. 0
  const numeric::LineFit f = numeric::fit_line(
      static_cast<std::size_t>(m), [&](std::size_t i) { return static_cast<double>(i) - (m - 1); },
      [&](std::size_t i) { return v[first + i]; });
  if (!f.ok()) return {0.0, v.back()};
  return {f.slope / h.period, f.intercept};  // per second; the value at the last sample
}

}  // namespace

double History::rate(const std::vector<double>& v, int n) const { return fit_last(*this, v, n).first; }
double History::speed(int n) const { return rate(x, n); }

CommandState command_state(const History& h, int n) {
  CommandState c;
  const int m = std::min<int>(std::max(n, 1), static_cast<int>(h.size()));
  if (m < 1) return c;
  const std::size_t first = h.size() - static_cast<std::size_t>(m);
  for (std::size_t i = first; i < h.size(); ++i) {
    c.pn += h.pn[i];
    c.pr += h.pr[i];
    c.qs += h.qs[i];
    c.temp += h.temp[i];
  }
  c.pn /= m;
  c.pr /= m;
  c.qs /= m;
  c.temp /= m;
  c.speed = h.speed(n);
  return c;
}

// --- the stopping-delay map ---------------------------------------------------

std::array<double, DelayMap::kFeatures> DelayMap::features(const CommandState& s) {
  const double p = s.pn * 1e-6, q = std::max(s.qs * 6e4, 0.5), t = s.temp * 0.1;
  return {1.0, p, q, t, p * p, q * q, p * q, 1.0 / q};
}

const std::array<const char*, DelayMap::kFeatures>& DelayMap::feature_names() {
  static const std::array<const char*, kFeatures> n = {"1",   "P [MPa]", "Q [L/min]", "T/10 [degC]",
                                                       "P^2", "Q^2",     "P*Q",       "1/Q"};
  return n;
}

double DelayMap::operator()(const CommandState& s) const {
  if (w.empty()) return constant;
  const auto phi = features(s);
  double d = 0.0;
  for (int i = 0; i < kFeatures; ++i) d += w[static_cast<std::size_t>(i)] * phi[static_cast<std::size_t>(i)];
  if (!std::isfinite(d)) return constant;
  return std::clamp(d, lo, hi);
}

nlohmann::json delay_map_to_json(const DelayMap& m) {
  nlohmann::json j = {{"fitted", m.fitted()}, {"constant_ms", m.constant * 1e3}};
  if (!m.fitted()) return j;
  nlohmann::json f = nlohmann::json::array(), w = nlohmann::json::array();
  for (std::size_t i = 0; i < m.w.size(); ++i) {
    f.push_back(DelayMap::feature_names()[i]);
    w.push_back(m.w[i] * 1e3);
  }
  j["features"] = f;
  j["coefficients_ms"] = w;
  j["clamp_ms"] = {m.lo * 1e3, m.hi * 1e3};
  return j;
}

DelayMap delay_map_from_json(const nlohmann::json& in) {
  const nlohmann::json* j = &in;
  std::string at = "delay_map";
  if (in.is_object() && in.contains("calibration") && in["calibration"].is_object() &&
      in["calibration"].contains("delay_map")) {
    j = &in["calibration"]["delay_map"];
    at = "calibration.delay_map";
  } else if (in.is_object() && in.contains("delay_map")) {
    j = &in["delay_map"];
  } else if (!(in.is_object() && in.contains("coefficients_ms"))) {
    throw EvalError(
        "no stopping-delay map (calibration.delay_map) in this JSON: expected the output of "
        "hydrocast-cli position --json");
  }
  if (!j->is_object()) throw EvalError(at + ": not an object");
  if (!j->value("fitted", false))
    throw EvalError(at + ".fitted: the map was not fitted (too few conditions)");
  auto number = [&](const nlohmann::json& v, const std::string& name) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw EvalError(at + "." + name + ": not a finite number");
    return v.get<double>();
  };
  DelayMap m;
  if (j->contains("constant_ms")) m.constant = number((*j)["constant_ms"], "constant_ms") * 1e-3;
  const auto& f = j->value("features", nlohmann::json());
  if (!f.is_array() || f.size() != DelayMap::kFeatures)
    throw EvalError(at + ".features: not the map's 8 features");
  for (std::size_t i = 0; i < f.size(); ++i)
    if (!f[i].is_string() || f[i].get<std::string>() != DelayMap::feature_names()[i])
      throw EvalError(at + ".features[" + std::to_string(i) + "]: expected '" + DelayMap::feature_names()[i] +
                      "'");
  const auto& w = j->value("coefficients_ms", nlohmann::json());
  if (!w.is_array() || w.size() != DelayMap::kFeatures)
    throw EvalError(at + ".coefficients_ms: not 8 numbers");
  for (std::size_t i = 0; i < w.size(); ++i)
    m.w.push_back(number(w[i], "coefficients_ms[" + std::to_string(i) + "]") * 1e-3);
  const auto& c = j->value("clamp_ms", nlohmann::json());
  if (!c.is_array() || c.size() != 2) throw EvalError(at + ".clamp_ms: not two numbers");
  m.lo = number(c[0], "clamp_ms[0]") * 1e-3;
  m.hi = number(c[1], "clamp_ms[1]") * 1e-3;
  if (!(m.lo >= 0.0 && m.lo <= m.hi)) throw EvalError(at + ".clamp_ms: not 0 <= low <= high");
  return m;
}

DelayMap fit_delay_map(const std::vector<CalibrationPoint>& points) {
  DelayMap m;
  double svo = 0, svv = 0;
  for (const auto& p : points) {
    svo += p.speed * p.overshoot;
    svv += p.speed * p.speed;
  }
  m.constant = svv > 0 ? svo / svv : 0.0;
  const std::size_t n = points.size();
  if (n < 3 * DelayMap::kFeatures) return m;
  Eigen::MatrixXd a(static_cast<Eigen::Index>(n), DelayMap::kFeatures);
  Eigen::VectorXd b(static_cast<Eigen::Index>(n));
  double dmin = INFINITY, dmax = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const auto phi = DelayMap::features(points[i].state);
    for (int j = 0; j < DelayMap::kFeatures; ++j)
      a(static_cast<Eigen::Index>(i), j) = points[i].speed * phi[static_cast<std::size_t>(j)];
    b(static_cast<Eigen::Index>(i)) = points[i].overshoot;
    dmin = std::min(dmin, points[i].delay());
    dmax = std::max(dmax, points[i].delay());
  }
  const numeric::LinearFit fit = numeric::least_squares(a, b);
  if (fit.rank < DelayMap::kFeatures || !fit.ok()) return m;
  const Eigen::VectorXd& w = fit.w;
  m.w.assign(w.data(), w.data() + w.size());
  // no extrapolation beyond the delays seen, widened by a quarter of their range
  const double pad = 0.25 * (dmax - dmin);
  m.lo = std::max(dmin - pad, 0.0);
  m.hi = dmax + pad;
  return m;
}

// --- strategies -------------------------------------------------------------

namespace {
constexpr EnumNames<Strategy, 3> kStrategyNames{
    {{{Strategy::naive, "naive"}, {Strategy::kinematic, "kinematic"}, {Strategy::model, "model"}}}};
}  // namespace

const char* to_string(Strategy s) { return kStrategyNames.name(s).data(); }

StrategySpec naive_strategy() {
  StrategySpec s;
  s.kind = Strategy::naive;
  s.predict = [](const History& h) { return h.x.back(); };
  return s;
}

StrategySpec kinematic_strategy(double delay, int n) {
  StrategySpec s;
  s.kind = Strategy::kinematic;
  s.predict = [delay, n](const History& h) { return h.x.back() + h.speed(n) * delay; };
  return s;
}

StrategySpec kinematic_strategy(const DelayMap& map, int n) {
  StrategySpec s;
  s.kind = Strategy::kinematic;
  s.predict = [map, n](const History& h) {
    const CommandState c = command_state(h, n);
    return h.x.back() + c.speed * map(c);
  };
  return s;
}

PositionPredictor scale_to_delay(PositionPredictor at_horizon, double horizon, const DelayMap& map, int n) {
  if (!(horizon > 0.0)) throw EvalError("scale_to_delay: the horizon must be positive");
  return [at_horizon = std::move(at_horizon), horizon, map, n](const History& h) {
    const double xh = at_horizon(h);
    if (!std::isfinite(xh)) return xh;
    const double x0 = h.x.back();
    return x0 + (xh - x0) * map(command_state(h, n)) / horizon;
  };
}

std::string learned_predictor_of(const predict::Model& m, const std::string& requested) {
  std::string w = requested;
  if (w == "best") w = m.best;
  if (w == "ensemble" && m.has_ensemble) return w;
  if (w == "single_bp" && m.has_single_bp) return w;
  if (w == "cascade") return w;
  if (requested != "best") throw EvalError("the model has no learned predictor '" + requested + "'");
  // the best is a baseline: the learned predictor with the smallest validation RMSE
  const ModelSummary sum = summary_of(m);
  std::string pick = m.has_ensemble ? "ensemble" : "cascade";
  double best = INFINITY;
  for (const char* n : {"cascade", "ensemble", "single_bp"}) {
    if ((std::string(n) == "ensemble" && !m.has_ensemble) ||
        (std::string(n) == "single_bp" && !m.has_single_bp))
      continue;
    const auto it = sum.validation_rmse_um.find(n);
    if (it != sum.validation_rmse_um.end() && it->second < best) best = it->second, pick = n;
  }
  return pick;
}

StrategySpec model_strategy(const predict::Model& m, const std::string& which, double fixed_latency,
                            const DelayMap* map, int map_samples) {
  StrategySpec s;
  s.kind = Strategy::model;
  auto mp = std::make_shared<const predict::Model>(m);
  const std::string w = learned_predictor_of(m, which);
  auto predict_at_horizon = [mp, w](const History& h) -> double {
    const int back = static_cast<int>(predict::dx_samples_back(h.period, mp->window, mp->slope_span));
    if (static_cast<int>(h.size()) <= back)
      return -std::numeric_limits<double>::infinity();  // not enough history for dx
    const std::size_t k = h.size() - 1;
    predict::Features f;
    f.pn = h.pn[k];
    f.pr = h.pr[k];
    f.qs = h.qs[k];
    f.temp = h.temp[k];
    f.x = h.x[k];
    f.dx = predict::dx_feature(h.x.data(), k, h.period, mp->window, mp->slope_span);
    if (w == "ensemble") return predict::predict_ensemble(mp->ensemble, f, mp->horizon, mp->window);
    if (w == "single_bp") return predict::predict_single(mp->single_bp, f, mp->horizon);
    return predict::predict_cascade(mp->cascade, f, mp->horizon, mp->window);
  };
  if (map && map_samples > 0) {
    s.predict = scale_to_delay(predict_at_horizon, mp->horizon, *map, map_samples);
  } else {
    s.predict = predict_at_horizon;
  }
  s.measure_runtime = fixed_latency < 0.0;
  s.fixed_latency = std::max(fixed_latency, 0.0);
  return s;
}

// --- one run ----------------------------------------------------------------

namespace {

struct RestResult {
  double x_rest = NAN, x_rest_true = NAN;
  bool stopped = false;
};

/// After the close: samples on the loop grid until the piston has stopped,
/// then averages the measured and the true position over rest_average.
RestResult settle_and_average(PositioningPlant& plant, double t_grid0, long long k, const LoopSettings& ls) {
  RestResult r;
  const double t_close = plant.time();
  double slow_since = -1.0;
  auto next = [&]() {
    ++k;
    const double t_next = t_grid0 + static_cast<double>(k) * ls.period;
    return plant.sample(std::max(t_next - plant.time(), 1e-9));
  };
  while (plant.time() - t_close < ls.stop_timeout) {
    const PlantSample s = next();
    if (std::abs(s.v_true) < ls.stop_speed) {
      if (slow_since < 0) slow_since = s.t;
      if (s.t - slow_since >= ls.stop_hold) {
        r.stopped = true;
        break;
      }
    } else {
      slow_since = -1.0;
    }
  }
  const double t_avg = plant.time();
  double sm = 0, st = 0;
  int nm = 0, nt = 0;
  while (plant.time() - t_avg < ls.rest_average - 1e-9) {
    const PlantSample s = next();
    if (std::isfinite(s.measured.x)) sm += s.measured.x, ++nm;
    st += s.x_true, ++nt;
  }
  r.x_rest = nm > 0 ? sm / nm : NAN;
  r.x_rest_true = nt > 0 ? st / nt : NAN;
  return r;
}

}  // namespace

PositioningRun run_positioning(PositioningPlant& plant, const Condition& c, std::uint64_t seed, double target,
                               const StrategySpec& s, const LoopSettings& ls,
                               const rig::Scenario* disturbance) {
  PositioningRun run;
  run.condition = c;
  run.target = target;
  run.strategy = s.kind;
  plant.prepare(c, seed);
  if (disturbance && !disturbance->disturbances.empty()) {
    run.scenario = std::string(rig::to_string(disturbance->kind));
    run.onset_position = INFINITY;
    for (const auto& d : disturbance->disturbances)
      run.onset_position = std::min(run.onset_position, d.at_position);
    for (const auto& d : disturbance->disturbances) plant.arm_disturbance(d);
  }
  run.linearity_at_target = plant.linearity_error(target);
  plant.command_valve7(1);
  const double t0 = plant.time();
  const PositionPredictor scheduled =
      s.predict_with_schedule ? s.predict_with_schedule(disturbance ? *disturbance : rig::Scenario{})
                              : PositionPredictor{};
  const PositionPredictor& predict = scheduled ? scheduled : s.predict;
  History h;
  h.period = ls.period;
  long long k = 0;
  while (plant.time() - t0 < ls.stroke_timeout) {
    ++k;
    const double t_next = t0 + static_cast<double>(k) * ls.period;
    const PlantSample smp = plant.sample(t_next - plant.time());
    h.push(smp.t, smp.measured);
    if (h.size() < 2) continue;
    double latency = s.fixed_latency;
    double p;
    if (s.measure_runtime) {
      const auto a = std::chrono::steady_clock::now();
      p = predict(h);
      latency = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
    } else {
      p = predict(h);
    }
    run.latency_max = std::max(run.latency_max, latency);
    const double crit = p - target;
    double tau = -1.0;
    if (crit >= 0.0) {
      tau = 0.0;
    } else if (ls.interpolate && std::isfinite(crit)) {
      const double v = h.speed(ls.speed_samples);
      if (v > 0.0 && crit + v * ls.period >= 0.0) tau = -crit / v;
    }
    if (tau < 0.0) continue;
    // the predictor's runtime adds to the delay in full (the paper's lead time = horizon - runtime)
    const double t_cmd = smp.t + tau + latency;
    plant.advance_to(t_cmd);
    plant.command_valve7(0);
    run.reached = true;
    run.t_close = t_cmd - t0;
    run.speed_at_close = smp.v_true;
    run.x_true_at_close = smp.x_true;
    // the grid index of the next sample after the command
    k = static_cast<long long>(std::floor((t_cmd - t0) / ls.period + 1e-9));
    break;
  }
  if (!run.reached) {
    plant.command_valve7(0);
    k = static_cast<long long>(std::floor((plant.time() - t0) / ls.period + 1e-9));
  }
  const RestResult r = settle_and_average(plant, t0, k, ls);
  run.stopped = r.stopped;
  run.x_rest = r.x_rest;
  run.x_rest_true = r.x_rest_true;
  run.error = r.x_rest - target;
  run.error_true = r.x_rest_true - target;
  return run;
}

// --- calibration ------------------------------------------------------------

Calibration calibrate_stopping_delay(PositioningPlant& plant, const std::vector<Condition>& conditions,
                                     std::uint64_t seed, double command_at, const LoopSettings& ls) {
  if (conditions.empty()) throw EvalError("calibration: no conditions");
  Calibration cal;
  for (std::size_t i = 0; i < conditions.size(); ++i) {
    const Condition& c = conditions[i];
    plant.prepare(c, seed * 0x9E3779B97F4A7C15ull + i);
    plant.command_valve7(1);
    const double t0 = plant.time();
    History h;
    h.period = ls.period;
    long long k = 0;
    bool cmd = false;
    double x_cmd = 0, v_cmd = 0, xt_cmd = 0;
    CommandState st_cmd;
    while (plant.time() - t0 < ls.stroke_timeout) {
      ++k;
      const PlantSample smp = plant.sample(t0 + static_cast<double>(k) * ls.period - plant.time());
      h.push(smp.t, smp.measured);
      if (h.size() > static_cast<std::size_t>(ls.speed_samples) && h.x.back() >= command_at) {
        const auto [v, x] = fit_last(h, h.x, ls.speed_samples);
        st_cmd = command_state(h, ls.speed_samples);
        v_cmd = v;
        x_cmd = x;
        xt_cmd = smp.x_true;
        plant.command_valve7(0);
        cmd = true;
        break;
      }
    }
    if (!cmd) throw EvalError("calibration: the target position was not reached in one stroke");
    const RestResult r = settle_and_average(plant, t0, k, ls);
    CalibrationPoint pt;
    pt.condition = c;
    pt.state = st_cmd;
    pt.speed = v_cmd;
    pt.overshoot = r.x_rest - x_cmd;
    pt.overshoot_true = r.x_rest_true - xt_cmd;
    cal.points.push_back(pt);
  }
  double svo = 0, svv = 0, svt = 0;
  for (const auto& p : cal.points) {
    svo += p.speed * p.overshoot;
    svt += p.speed * p.overshoot_true;
    svv += p.speed * p.speed;
  }
  if (svv <= 0.0) throw EvalError("calibration: no motion at the command");
  cal.delay = svo / svv;
  cal.delay_true = svt / svv;
  double ss = 0, sd = 0, sd2 = 0;
  cal.min_delay = INFINITY;
  cal.max_delay = -INFINITY;
  for (const auto& p : cal.points) {
    const double res = p.overshoot - p.speed * cal.delay;
    ss += res * res;
    const double d = p.delay();
    sd += d;
    sd2 += d * d;
    cal.min_delay = std::min(cal.min_delay, d);
    cal.max_delay = std::max(cal.max_delay, d);
  }
  const double n = static_cast<double>(cal.points.size());
  cal.rms_residual = std::sqrt(ss / n);
  cal.sd_delay = std::sqrt(std::max(sd2 / n - (sd / n) * (sd / n), 0.0));
  cal.map = fit_delay_map(cal.points);
  if (cal.map.fitted()) {
    auto residual = [](const DelayMap& m, const CalibrationPoint& p) {
      return p.overshoot - p.speed * m(p.state);
    };
    double s2 = 0;
    for (const auto& p : cal.points) s2 += residual(cal.map, p) * residual(cal.map, p);
    cal.map_rms_residual = std::sqrt(s2 / n);
    // 5-fold cross-validation: point i in fold i % 5
    constexpr std::size_t kFolds = 5;
    double cv2 = 0;
    std::size_t cvn = 0;
    for (std::size_t f = 0; f < kFolds; ++f) {
      std::vector<CalibrationPoint> fit, held;
      for (std::size_t i = 0; i < cal.points.size(); ++i)
        (i % kFolds == f ? held : fit).push_back(cal.points[i]);
      const DelayMap m = fit_delay_map(fit);
      if (!m.fitted()) {
        cvn = 0;
        break;
      }
      for (const auto& p : held) cv2 += residual(m, p) * residual(m, p), ++cvn;
    }
    cal.map_cv_rms_residual = cvn > 0 ? std::sqrt(cv2 / static_cast<double>(cvn)) : NAN;
  }
  return cal;
}

// --- statistics -------------------------------------------------------------

AbsStats abs_stats(const std::vector<double>& v) {
  AbsStats s;
  std::vector<double> a;
  for (double x : v)
    if (std::isfinite(x)) a.push_back(std::abs(x));
  s.n = a.size();
  if (a.empty()) return s;
  std::sort(a.begin(), a.end());
  double sum = 0;
  for (double x : a) sum += x;
  s.mean = sum / static_cast<double>(a.size());
  s.max = a.back();
  const double r = 0.95 * static_cast<double>(a.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(r));
  const std::size_t hi = std::min(lo + 1, a.size() - 1);
  s.p95 = a[lo] + (a[hi] - a[lo]) * (r - static_cast<double>(lo));
  return s;
}

LoadTerciles LoadTerciles::of(const std::vector<double>& loads) {
  std::vector<double> u = loads;
  std::sort(u.begin(), u.end());
  u.erase(std::unique(u.begin(), u.end()), u.end());
  if (u.empty()) throw EvalError("load terciles: no loads");
  LoadTerciles t;
  const std::size_t n = u.size();
  // first index of the mid and the high third
  const std::size_t i1 = (n + 2) / 3, i2 = (2 * n + 2) / 3;
  t.t0 = i1 < n ? u[i1] : INFINITY;
  t.t1 = i2 < n ? u[i2] : INFINITY;
  if (n < 3) t.t0 = t.t1 = INFINITY;
  return t;
}

void write_runs_csv(std::ostream& out, const std::vector<PositioningRun>& runs) {
  out << "load_mpa,flow_lmin,temp_c,target_mm,strategy,scenario,onset_mm,reached,t_close_s,"
         "speed_at_close_mm_s,x_true_at_close_mm,x_rest_mm,x_rest_true_mm,error_mm,error_true_mm,stopped\n";
  char b[512];
  for (const auto& r : runs) {
    char onset[32] = "";
    if (std::isfinite(r.onset_position)) std::snprintf(onset, sizeof onset, "%.6f", r.onset_position * 1e3);
    std::snprintf(b, sizeof b, "%.6g,%.6g,%.6g,%.6g,%s,%s,%s,%d,%.6f,%.6g,%.6f,%.6f,%.6f,%.6f,%.6f,%d\n",
                  r.condition.load_pa * 1e-6, r.condition.flow_m3s * 6e4, r.condition.temp_c, r.target * 1e3,
                  to_string(r.strategy), r.scenario.c_str(), onset, r.reached ? 1 : 0, r.t_close,
                  r.speed_at_close * 1e3, r.x_true_at_close * 1e3, r.x_rest * 1e3, r.x_rest_true * 1e3,
                  r.error * 1e3, r.error_true * 1e3, r.stopped ? 1 : 0);
    out << b;
  }
}

std::vector<Condition> conditions_of(const std::vector<Condition>& all, int max_count) {
  std::vector<Condition> u;
  for (const auto& c : all) {
    const bool seen = std::any_of(u.begin(), u.end(), [&](const Condition& d) {
      return d.load_pa == c.load_pa && d.flow_m3s == c.flow_m3s && d.temp_c == c.temp_c &&
             d.valve8_only == c.valve8_only;
    });
    if (!seen) u.push_back(c);
  }
  std::stable_sort(u.begin(), u.end(),
                   [](const Condition& a, const Condition& b) { return a.index < b.index; });
  if (max_count <= 0 || static_cast<int>(u.size()) <= max_count) return u;
  std::vector<Condition> out;
  const double step = static_cast<double>(u.size() - 1) / std::max(max_count - 1, 1);
  for (int i = 0; i < max_count; ++i) out.push_back(u[static_cast<std::size_t>(std::lround(i * step))]);
  return out;
}

// --- the experiment ---------------------------------------------------------

std::vector<PositioningRun> run_experiment(
    const std::function<std::unique_ptr<PositioningPlant>()>& make_plant,
    const std::vector<Condition>& conditions, const std::vector<StrategySpec>& strategies,
    const ExperimentSettings& es) {
  const std::size_t nt = es.targets.size(), ns = strategies.size();
  const std::size_t jobs = conditions.size() * nt;
  std::vector<PositioningRun> out(jobs * ns);
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::atomic<bool> cancel{false};
  std::mutex mu;
  auto worker = [&] {
    std::unique_ptr<PositioningPlant> plant = make_plant();
    while (!cancel.load()) {
      const std::size_t j = next.fetch_add(1);
      if (j >= jobs) break;
      const std::size_t ci = j / nt, ti = j % nt;
      const std::uint64_t seed =
          es.seed * 0xD1B54A32D192ED03ull + static_cast<std::uint64_t>(ci) * 1000003ull + ti * 7919ull;
      const rig::Scenario dist =
          es.disturbance ? es.disturbance(conditions[ci], es.targets[ti], seed) : rig::Scenario{};
      for (std::size_t si = 0; si < ns; ++si)
        out[j * ns + si] =
            run_positioning(*plant, conditions[ci], seed, es.targets[ti], strategies[si], es.loop, &dist);
      const int d = ++done;
      if (es.progress) {
        std::lock_guard<std::mutex> lk(mu);
        if (!es.progress(d * static_cast<int>(ns), static_cast<int>(jobs * ns))) cancel.store(true);
      }
    }
  };
  const int threads = std::max(1, std::min<int>(es.threads, static_cast<int>(jobs)));
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int i = 0; i < threads; ++i) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  if (cancel.load()) throw EvalError("positioning experiment cancelled");
  return out;
}

namespace {

nlohmann::json stats_json(const std::vector<double>& v) {
  const AbsStats s = abs_stats(v);
  return {{"mean_mm", s.mean * 1e3}, {"p95_mm", s.p95 * 1e3}, {"max_mm", s.max * 1e3}, {"n", s.n}};
}

const char* regime_name(int r) { return r == 0 ? "low" : (r == 1 ? "mid" : "high"); }

using CondKey = std::tuple<double, double, double, bool>;
CondKey key_of(const Condition& c) { return {c.temp_c, c.flow_m3s, c.load_pa, c.valve8_only}; }

}  // namespace

nlohmann::json summarize(const std::vector<PositioningRun>& runs, const LoadTerciles& terciles) {
  const Strategy all[] = {Strategy::naive, Strategy::kinematic, Strategy::model};
  // errors[measured/true][strategy][regime 0..2, 3 = all]
  std::map<Strategy, std::array<std::vector<double>, 4>> em, et;
  std::map<CondKey, std::map<Strategy, std::vector<double>>> by_cond, by_cond_true;
  std::map<CondKey, Condition> cond_of;
  std::map<double, std::vector<double>> lin;
  int not_stopped = 0, not_reached = 0;
  for (const auto& r : runs) {
    const int g = terciles.regime(r.condition.load_pa);
    for (int slot : {g, 3}) {
      em[r.strategy][static_cast<std::size_t>(slot)].push_back(r.error);
      et[r.strategy][static_cast<std::size_t>(slot)].push_back(r.error_true);
    }
    by_cond[key_of(r.condition)][r.strategy].push_back(r.error);
    by_cond_true[key_of(r.condition)][r.strategy].push_back(r.error_true);
    cond_of[key_of(r.condition)] = r.condition;
    lin[r.target].push_back(r.linearity_at_target);
    not_stopped += r.stopped ? 0 : 1;
    not_reached += r.reached ? 0 : 1;
  }
  nlohmann::json j;
  auto block = [&](std::map<Strategy, std::array<std::vector<double>, 4>>& e) {
    nlohmann::json s, g;
    for (Strategy st : all) {
      if (!e.count(st)) continue;
      s[to_string(st)] = stats_json(e[st][3]);
      for (int r = 0; r < 3; ++r)
        g[regime_name(r)][to_string(st)] = stats_json(e[st][static_cast<std::size_t>(r)]);
    }
    return std::pair{s, g};
  };
  auto [sm, gm] = block(em);
  auto [st, gt] = block(et);
  j["strategies"] = sm;
  j["regimes"] = gm;
  j["true"] = {{"strategies", st}, {"regimes", gt}};
  j["regime_rule"] = {{"variable", "load (relief valve 25 set point)"},
                      {"low_below_mpa", terciles.t0 * 1e-6},
                      {"high_from_mpa", terciles.t1 * 1e-6}};
  // per condition
  nlohmann::json conds = nlohmann::json::array();
  bool never_worse = true;
  int model_better_than_kin = 0, compared = 0;
  for (auto& [k, m] : by_cond) {
    const Condition& c = cond_of[k];
    nlohmann::json cj = {{"load_mpa", c.load_pa * 1e-6},
                         {"flow_lmin", c.flow_m3s * 6e4},
                         {"temp_c", c.temp_c},
                         {"valve8_only", c.valve8_only},
                         {"regime", regime_name(terciles.regime(c.load_pa))}};
    for (Strategy s : all) {
      if (!m.count(s)) continue;
      cj[std::string(to_string(s)) + "_mean_mm"] = abs_stats(m[s]).mean * 1e3;
      const std::vector<double>& errs = m[s];  // (a structured binding is not captured by clang 14)
      double signed_sum = 0;
      for (double e : errs) signed_sum += e;
      cj[std::string(to_string(s)) + "_signed_mean_mm"] = signed_sum / static_cast<double>(errs.size()) * 1e3;
      cj[std::string(to_string(s)) + "_true_mean_mm"] = abs_stats(by_cond_true[k][s]).mean * 1e3;
    }
    if (m.count(Strategy::model) && m.count(Strategy::kinematic)) {
      const double dm = abs_stats(m[Strategy::model]).mean, dk = abs_stats(m[Strategy::kinematic]).mean;
      cj["model_minus_kinematic_mm"] = (dm - dk) * 1e3;
      ++compared;
      model_better_than_kin += dm < dk ? 1 : 0;
    }
    if (m.count(Strategy::model) && m.count(Strategy::naive)) {
      const bool ok = abs_stats(m[Strategy::model]).mean <= abs_stats(m[Strategy::naive]).mean;
      cj["model_not_worse_than_naive"] = ok;
      never_worse = never_worse && ok;
    }
    conds.push_back(cj);
  }
  j["conditions"] = conds;
  nlohmann::json lj = nlohmann::json::array();
  for (auto& [t, v] : lin) {
    double a = 0;
    for (double x : v) a += x;
    lj.push_back({{"target_mm", t * 1e3}, {"linearity_error_mm", a / static_cast<double>(v.size()) * 1e3}});
  }
  j["sensor_linearity"] = lj;
  j["runs"] = runs.size();
  j["runs_not_stopped"] = not_stopped;
  j["runs_target_not_reached"] = not_reached;
  if (em.count(Strategy::model) && em.count(Strategy::naive)) {
    const double mm = abs_stats(em[Strategy::model][3]).mean, mn = abs_stats(em[Strategy::naive][3]).mean;
    j["checks"] = {{"model_mean_mm", mm * 1e3},
                   {"naive_mean_mm", mn * 1e3},
                   {"model_over_naive", mn > 0 ? mm / mn : NAN},
                   {"model_mean_le_0_05_mm", mm <= 0.05e-3},
                   {"model_le_naive_over_20", mm <= mn / 20.0},
                   {"model_never_worse_than_naive_per_condition", never_worse},
                   {"conditions_model_better_than_kinematic", model_better_than_kin},
                   {"conditions_compared", compared}};
  }
  return j;
}

nlohmann::json summarize_disturbed(const std::vector<PositioningRun>& runs, const LoadTerciles& terciles,
                                   std::size_t strategies) {
  // the approaches with a disturbance in their last 200 ms, summarised as the whole
  std::vector<PositioningRun> dr;
  for (const auto& r : runs)
    if (!r.scenario.empty()) dr.push_back(r);
  const nlohmann::json d = dr.empty() ? nlohmann::json::object() : summarize(dr, terciles);
  nlohmann::json block = {{"runs_per_strategy", dr.size() / std::max<std::size_t>(1, strategies)}};
  for (const char* k : {"strategies", "true", "checks", "regimes"})
    if (d.contains(k)) block[k] = d[k];
  std::map<std::string, int> per;
  for (const auto& r : dr)
    if (r.strategy == Strategy::naive) ++per[r.scenario];
  block["scenarios"] = per;
  // when the disturbance started, per approach (condition and target), from its kinematic run's command
  std::map<std::pair<CondKey, double>, bool> during;
  for (const auto& r : dr)
    if (r.strategy == Strategy::kinematic)
      during[{key_of(r.condition), r.target}] = r.reached && r.onset_position > r.x_true_at_close;
  for (const bool after : {false, true}) {
    std::map<Strategy, std::vector<double>> errs;
    for (const auto& r : dr) {
      const auto it = during.find({key_of(r.condition), r.target});
      if (it != during.end() && it->second == after) errs[r.strategy].push_back(r.error);
    }
    nlohmann::json g = {{"strategies", nlohmann::json::object()},
                        {"runs_per_strategy", errs.empty() ? 0 : errs.begin()->second.size()}};
    for (const auto& [st, e] : errs) g["strategies"][to_string(st)] = stats_json(e);
    if (errs.count(Strategy::model) && errs.count(Strategy::kinematic))
      g["model_over_kinematic"] =
          abs_stats(errs[Strategy::model]).mean / abs_stats(errs[Strategy::kinematic]).mean;
    block[after ? "onset_during_stop" : "onset_before_close"] = g;
  }
  if (d.contains("strategies") && d["strategies"].contains("model") && d["strategies"].contains("kinematic"))
    block["model_over_kinematic"] = d["strategies"]["model"]["mean_mm"].get<double>() /
                                    d["strategies"]["kinematic"]["mean_mm"].get<double>();
  // never worse than naive, per condition
  if (d.contains("conditions")) {
    int worse = 0, n = 0;
    for (const auto& c : d["conditions"]) {
      if (!c.contains("model_mean_mm")) continue;
      ++n;
      if (c["model_mean_mm"].get<double>() > c["naive_mean_mm"].get<double>()) ++worse;
    }
    block["conditions"] = n;
    block["model_worse_than_naive_conditions"] = worse;
  }
  return block;
}

std::function<rig::Scenario(const Condition&, double, std::uint64_t)> approach_disturbances(
    const rig::ScenarioMix& mix, const std::vector<std::pair<Condition, std::string>>& scenario_of,
    double piston_area, double within) {
  return [mix, scenario_of, piston_area, within](const Condition& c, double target, std::uint64_t seed) {
    rig::Scenario s;
    for (const auto& [cond, name] : scenario_of) {
      if (!(cond == c) || name.empty()) continue;
      s.kind = rig::scenario_from_string(name);
      s.disturbances = rig::draw_disturbance(mix, c, s.kind, seed);
      std::uint64_t sd = seed ^ 0x4150505241434845ull;
      const double u = static_cast<double>(rig::splitmix64(sd) >> 11) * 0x1.0p-53 * within;
      for (auto& d : s.disturbances) d.at_position = target - c.flow_m3s / piston_area * u;
      break;
    }
    return s;
  };
}

}  // namespace hydrocast::eval
