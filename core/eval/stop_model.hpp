// SPDX-License-Identifier: GPL-3.0-or-later
// The learned stop model of predictive valve closing (docs/positioning.md
// "Stop model"). The model strategy expects the piston to travel its base
// prediction's distance after the close command (the network's travel over
// its horizon scaled to the stopping delay of the measured state). Under a
// disturbance that expectation misses what the stop itself does: the load
// or the flow keeps changing while valve 7 closes, and the delay map was
// calibrated on steady approaches. The stop model is a small network that
// learns the difference: at a closing decision (sample k) it reads the base
// travel, the kinematic travel, the speeds over a long and a short window,
// the pressures and their rates of change and the flow, and predicts the
// rest position minus (x_k + base travel). It is trained on approaches of
// the campaign's training conditions, with their scenarios' disturbances,
// closed by the base strategy at targets drawn at random; the test
// conditions and their disturbances are never seen.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "eval/positioning.hpp"
#include "nn/min_max_scaler.hpp"
#include "nn/mlp.hpp"

namespace hydrocast::eval {

/// What the stop model reads at sample k of the history, in engineering
/// units (names() gives each with its unit).
struct StopFeatures {
  static constexpr int kCount = 13;
  std::array<double, kCount> z{};
  double base_travel = 0.0;  ///< m: the base predictor's position minus x_k
  static const std::array<const char*, kCount>& names();
};

/// What the stop model reads beyond the sensors (`position --stop-oracle`).
/// Analysis only: both read the twin's disturbance schedule, which no rig
/// signal carries, to measure how much of the stop error the five sensors
/// leave unseen. A disturbance that has not begun at the decision is never
/// read.
enum class StopOracle : int {
  none,    ///< the sensors only: the strategy a rig can run
  now,     ///< plus each begun disturbance's value and rate at the decision (a noise- and lag-free sensor
           ///< on relief valve 25's setting and on the flow set point)
  future,  ///< plus its change over the next 20, 40 and 60 ms (knowing how it goes on)
};
const char* to_string(StopOracle o);
/// Throws std::invalid_argument naming the accepted names.
StopOracle parse_stop_oracle(const std::string& s);

/// The oracle's features at a decision: for the load disturbances [MPa, or
/// MPa/s] and the flow disturbances [L/min, or L/min/s], three each: with
/// `now` the value, the rate over the last 5 ms and 0; with `future` the
/// change over the next 20, 40 and 60 ms. All 0 with `none` and before the
/// onset.
struct ScheduleFeatures {
  static constexpr int kCount = 6;
  std::array<double, kCount> z{};
  static const std::array<const char*, kCount>& names(StopOracle o);
};

/// Follows one run's history and finds each disturbance's onset time (the
/// first sample whose measured displacement reaches its onset position, as
/// the twin arms it); cheap per call, as the samples are scanned once.
class ScheduleTracker {
 public:
  ScheduleTracker(const rig::Scenario& s, StopOracle o);
  /// The features at the history's last sample (h grows between calls).
  ScheduleFeatures at(const History& h);

 private:
  rig::Scenario scenario_;
  StopOracle oracle_;
  std::vector<double> onset_;  ///< s, NaN until found
  std::size_t seen_ = 0;
};

/// The features at the history's last sample. base_position: the base
/// predictor's output there; map and n: the delay map and its state window
/// (the kinematic speed's samples).
StopFeatures stop_features(const History& h, double base_position, const DelayMap& map, int n);

/// One closing decision of a training approach.
struct StopPoint {
  StopFeatures features;
  /// m: measured rest position minus x_k minus v * tau, the travel as if the
  /// command had gone out at the sample (tau: the loop's interpolation
  /// between samples, v its speed).
  double travel = 0.0;
  int condition = 0;     ///< index into the conditions the points were collected on
  std::string scenario;  ///< empty: steady
  /// s from the disturbance's onset to the decision (negative: the onset
  /// comes after it, unknowable at the decision; NaN: steady)
  double onset_lead = std::numeric_limits<double>::quiet_NaN();
  ScheduleFeatures schedule;  ///< 0 unless collected with an oracle
  double residual() const { return travel - features.base_travel; }
};

struct StopCollectSettings {
  int approaches_per_condition = 8;
  double target_lo = 0.040, target_hi = 0.210;  ///< m, targets drawn uniformly
  LoopSettings loop;
  std::uint64_t seed = 1;
  int threads = 2;
  StopOracle oracle = StopOracle::none;  ///< what the points' schedule features hold
  /// The approach's disturbance (as ExperimentSettings::disturbance); none when not set.
  std::function<rig::Scenario(const Condition&, double target, std::uint64_t seed)> disturbance;
};

/// Runs the approaches, each closed by `base` (whose runtime is not counted),
/// and records the decision and the rest position of each.
std::vector<StopPoint> collect_stop_points(
    const std::function<std::unique_ptr<PositioningPlant>()>& make_plant,
    const std::vector<Condition>& conditions, const PositionPredictor& base, const DelayMap& map, int n,
    const StopCollectSettings& s);

/// The fitted network: correction [m] = out(net(in(z))).
struct StopModel {
  nn::Mlp net;
  nn::MinMaxScaler in, out;
  bool fitted = false;  ///< false: the correction is 0 (the network did not beat none on validation)
  StopOracle oracle = StopOracle::none;  ///< with another: the schedule features are inputs too
  static int inputs_for(StopOracle o) {
    return StopFeatures::kCount + (o == StopOracle::none ? 0 : ScheduleFeatures::kCount);
  }
  int inputs() const { return inputs_for(oracle); }
  double correction(const StopFeatures& f, const ScheduleFeatures& s = {}) const;
};

struct StopFit {
  StopModel model;
  int hidden = 0;  ///< hidden units of the chosen network (0: none chosen)
  std::size_t train_points = 0, validation_points = 0;
  double train_rms = 0.0, validation_rms = 0.0;  ///< m, of the travel after the correction
  double base_validation_rms = 0.0;              ///< m, of the travel without it
  std::vector<int> candidates;                   ///< hidden units tried
  std::vector<double> candidate_validation_rms;  ///< m, one per candidate
};

/// Fits one hidden layer of each candidate size by Levenberg–Marquardt with
/// early stopping on the validation conditions (every fifth condition), and
/// keeps the one with the smallest validation RMS, if it beats no correction.
/// With an oracle the points' schedule features are inputs too.
StopFit fit_stop_model(const std::vector<StopPoint>& points, const std::vector<int>& hidden_candidates,
                       std::uint64_t seed, StopOracle oracle = StopOracle::none);

/// base's position plus the stop model's correction at the last sample.
PositionPredictor with_stop_model(PositionPredictor base, std::shared_ptr<const StopModel> model,
                                  const DelayMap& map, int n);

/// The same for a model fitted with an oracle: a predictor per run, built
/// from the run's disturbance schedule (StrategySpec::predict_with_schedule).
std::function<PositionPredictor(const rig::Scenario&)> with_stop_model_schedule(
    PositionPredictor base, std::shared_ptr<const StopModel> model, const DelayMap& map, int n);

/// The fit as `position --json` gives it under stop_model.
nlohmann::json stop_fit_json(const StopFit& f);

}  // namespace hydrocast::eval
