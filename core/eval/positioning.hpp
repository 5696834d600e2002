// SPDX-License-Identifier: GPL-3.0-or-later
// Predictive valve closing (docs/positioning.md): how accurately cylinder 12
// stops at a target position when directional valve 7 is commanded to centre
// by one of three strategies, run by a 1 kHz control loop on the measured
// signals:
//  - naive:     close when the measured position reaches the target;
//  - kinematic: close when x0 + v * delay reaches it (v the least-squares
//               slope of the measured position over the last samples, delay
//               the rig's calibrated stopping delay);
//  - model:     close when HydroCast's model, fed the measured signals,
//               predicts that the position one horizon ahead reaches it; the
//               predictor's measured runtime delays the command.
// A crossing may be placed between two samples: at sample k the loop knows
// the criterion c_k = predicted - target < 0 and the piston speed v; when
// c_k + v * dt >= 0 it commands centre at t_k + (-c_k) / v (causal: only
// samples up to k are used); a predictor's runtime is added to that
// time in full. The stop error is the displacement sensor's
// reading averaged over rest_average seconds after the piston stops, minus
// the target; the same with the true position is kept beside it.
//
// The plant is an interface so that the experiment runs on the digital twin
// (TwinPlant) and on plants simple enough to be computed by hand
// (SyntheticPlant: constant speed, dead time plus first-order valve).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "data/sample.hpp"
#include "predict/model.hpp"
#include "rig/disturbance.hpp"
#include "rig/protocol.hpp"
#include "rig/rig_config.hpp"

namespace hydrocast::eval {

/// One sample of the plant: what the DAQ reads and the truth beside it.
struct PlantSample {
  double t = 0.0;
  Reading measured;     ///< SI units, NaN for a dropout
  double x_true = 0.0;  ///< m
  double v_true = 0.0;  ///< m/s
};

/// A cylinder that can be brought to its start, extended, and stopped by
/// commanding valve 7 to centre.
class PositioningPlant {
 public:
  virtual ~PositioningPlant() = default;
  /// Brings the cylinder to rest at its start for condition c (retracted,
  /// valve 7 centred, the flow of c set). seed: the sensors' noise.
  virtual void prepare(const Condition& c, std::uint64_t seed) = 0;
  /// Commands valve 7 now: -1 retract, 0 centre, +1 extend.
  virtual void command_valve7(int position) = 0;
  /// Advances to time t without reading the sensors (t >= time()).
  virtual void advance_to(double t) = 0;
  /// Advances to time() + dt and reads the sensors.
  virtual PlantSample sample(double dt) = 0;
  virtual double time() const = 0;
  /// The displacement sensor's systematic linearity error at true position x [m].
  virtual double linearity_error(double x) const = 0;
  /// Arms a disturbance for the prepared stroke: it starts when the measured
  /// position reaches its onset position (plants that cannot be disturbed ignore it).
  virtual void arm_disturbance(const rig::Disturbance&) {}
};

/// The digital twin (rig::SimulatedRig), brought to its start as the
/// protocol runner does (rig::run_stroke): relief valve 25 set to the load,
/// load cylinder extending against rod 12 with valve 7 retracting until the
/// cylinder rests retracted, both valves centred, the flow set on throttle 9
/// (rig::throttle_area_for) or valve 8, protocol rest time.
class TwinPlant : public PositioningPlant {
 public:
  TwinPlant(rig::RigConfig rig, double rest_time = 0.5);
  ~TwinPlant() override;
  void prepare(const Condition& c, std::uint64_t seed) override;
  void command_valve7(int position) override;
  void advance_to(double t) override;
  PlantSample sample(double dt) override;
  double time() const override;
  double linearity_error(double x) const override;
  void arm_disturbance(const rig::Disturbance& d) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A plant computed by hand: while valve 7 extends the piston moves at
/// speed(condition) from x_start; after a command to centre the valve's
/// opening stays 1 for dead_time, then decays as exp(-t / tau). Position is
/// integrated exactly, so the overshoot after a command at constant speed v
/// is v * (dead_time + tau). Measured position = true + offset, quantised
/// to `resolution` (0: not quantised); cap pressure = the condition's load,
/// temperature = its temperature, flow = speed x the area of a 50 mm bore,
/// rod-side pressure 0.2 MPa.
class SyntheticPlant : public PositioningPlant {
 public:
  struct Params {
    double x_start = 0.0;      ///< m
    double dead_time = 0.010;  ///< s
    double tau = 0.020;        ///< s
    double offset = 0.0;       ///< m, measured - true
    double resolution = 0.0;   ///< m
    /// Speed for a condition [m/s]; default flow / piston area of 50 mm bore.
    std::function<double(const Condition&)> speed;
    /// Dead time for a condition [s] (default: dead_time).
    std::function<double(const Condition&)> dead_time_of;
  };
  explicit SyntheticPlant(Params p);
  void prepare(const Condition& c, std::uint64_t seed) override;
  void command_valve7(int position) override;
  void advance_to(double t) override;
  PlantSample sample(double dt) override;
  double time() const override { return t_; }
  double linearity_error(double) const override { return 0.0; }
  double effective_delay() const { return p_.dead_time + p_.tau; }
  double effective_delay(const Condition& c) const {
    return (p_.dead_time_of ? p_.dead_time_of(c) : p_.dead_time) + p_.tau;
  }

 private:
  double position_at(double t) const;
  double speed_at(double t) const;
  Params p_;
  double v_ = 0.0, t_ = 0.0, x_ = 0.0;
  int valve_ = 0;
  bool moving_ = false;
  double dead_ = 0.0, pn_ = 0.0, temp_ = 0.0;  // of the prepared condition
  double t_cmd_ = 0.0, x_cmd_ = 0.0;           // last command's time and position
};

/// Measured history of the running stroke at the loop's rate (SI units),
/// dropouts held at the last finite reading.
struct History {
  double period = 0.001;
  std::vector<double> t, pn, pr, qs, temp, x;
  std::size_t size() const { return t.size(); }
  void push(double time, const Reading& r);
  /// Least-squares slope of x over the last n samples (n >= 2, clipped to size) [m/s].
  double speed(int n) const;
  /// Least-squares slope per second of one of the series above (pn, x, ...) over its last n samples
  /// (clipped to size; 0 for fewer than two).
  double rate(const std::vector<double>& v, int n) const;
};

enum class Strategy { naive, kinematic, model };
const char* to_string(Strategy s);

/// Mean measured state over the last n samples of the history (SI units) and
/// the least-squares speed over them: what the stopping-delay map reads.
struct CommandState {
  double pn = 0, pr = 0, qs = 0, temp = 0;  ///< Pa, Pa, m^3/s, degC
  double speed = 0;                         ///< m/s
};
CommandState command_state(const History& h, int n);

/// The rig's stopping delay as a function of the measured state at the
/// command (docs/positioning.md "Stopping-delay map"): the distance the
/// piston travels after valve 7 is commanded to centre is speed x delay, and
/// delay = sum_i w_i phi_i with phi = features(state) (cap pressure P [MPa],
/// flow Q [L/min], temperature T [degC]: 1, P, Q, T/10, P^2, Q^2, P Q, 1/Q),
/// clamped to [lo, hi]. Without coefficients it is the constant `constant`.
struct DelayMap {
  double constant = 0.0;                                          ///< s, when w is empty
  std::vector<double> w;                                          ///< s per feature
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();  ///< clamp [s]
  static constexpr int kFeatures = 8;
  static std::array<double, kFeatures> features(const CommandState& s);
  static const std::array<const char*, kFeatures>& feature_names();
  bool fitted() const { return !w.empty(); }
  double operator()(const CommandState& s) const;
};

/// Predicted position the strategy compares with the target, from the
/// history up to its last sample [m].
using PositionPredictor = std::function<double(const History&)>;

struct StrategySpec {
  Strategy kind = Strategy::naive;
  PositionPredictor predict;
  /// Time from the sample to the command: measured runtime of predict
  /// (measure_runtime) or fixed_latency [s]. Runtime never counts for the
  /// naive and kinematic strategies unless set here.
  bool measure_runtime = false;
  double fixed_latency = 0.0;
  /// Analysis only (`position --stop-oracle`): when set, each run's predictor
  /// is built from the run's disturbance schedule, which no rig signal
  /// carries, and replaces predict for that run.
  std::function<PositionPredictor(const rig::Scenario&)> predict_with_schedule;
};

/// Naive: the measured position.
StrategySpec naive_strategy();
/// Kinematic: x0 + v * delay, v over the last n samples.
StrategySpec kinematic_strategy(double delay, int n);
/// Kinematic with the delay of the measured state: x0 + v * map(state over n samples).
StrategySpec kinematic_strategy(const DelayMap& map, int n);
/// Model: the learned predictor of m ("cascade", "ensemble", "single_bp")
/// at the model's horizon h, features from the history (dx over m.window):
/// p = x_hat(t0 + h). With a delay map (map_samples > 0 the window of its
/// state) the model's predicted travel is scaled to the state's delay d:
/// p = x0 + (x_hat - x0) d / h. The predictor's runtime is measured unless
/// fixed_latency >= 0.
StrategySpec model_strategy(const predict::Model& m, const std::string& which, double fixed_latency = -1.0,
                            const DelayMap* map = nullptr, int map_samples = 0);
/// A predictor of the position one horizon ahead turned into one of the
/// position one stopping delay ahead: x0 + (at_horizon - x0) map(state) /
/// horizon, the state over the last n samples.
PositionPredictor scale_to_delay(PositionPredictor at_horizon, double horizon, const DelayMap& map, int n);
/// Which learned predictor "best" means for a model: its best if learned,
/// else the learned one with the smallest validation RMSE in its summary.
std::string learned_predictor_of(const predict::Model& m, const std::string& requested);

struct LoopSettings {
  double period = 0.001;         ///< control loop and sampling [s]
  bool interpolate = true;       ///< close between samples (see header comment)
  int speed_samples = 41;        ///< samples of the speed fit used for interpolation
  double stroke_timeout = 60.0;  ///< s from the extend command to the close
  double stop_speed = 0.1e-3;    ///< m/s: the piston has stopped when |true speed| stays below
  double stop_hold = 0.02;       ///< s it must stay below
  double stop_timeout = 3.0;     ///< s after the close (stopped or not, averaging starts)
  double rest_average = 0.5;     ///< s of averaging after the stop
};

/// One positioning run.
struct PositioningRun {
  Condition condition;
  double target = 0.0;  ///< m
  Strategy strategy = Strategy::naive;
  bool reached = false;              ///< the close was commanded before the timeout
  double t_close = 0.0;              ///< command time since the extend command [s]
  double speed_at_close = 0.0;       ///< true piston speed at the command [m/s]
  double x_true_at_close = 0.0;      ///< m
  double latency_max = 0.0;          ///< largest sample-to-command latency of the run [s]
  double x_rest = 0.0;               ///< measured, averaged at rest [m]
  double x_rest_true = 0.0;          ///< true, averaged over the same samples [m]
  double error = 0.0;                ///< x_rest - target [m]
  double error_true = 0.0;           ///< x_rest_true - target [m]
  double linearity_at_target = 0.0;  ///< sensor linearity error at the target [m]
  bool stopped = false;              ///< the stop criterion was met before stop_timeout
  std::string scenario;              ///< the approach's disturbance scenario (empty: none)
  /// Measured position at which the approach's first disturbance starts [m] (NaN: none).
  double onset_position = std::numeric_limits<double>::quiet_NaN();
};

/// Runs one stroke: prepare, extend, close by the strategy, stop, average.
PositioningRun run_positioning(PositioningPlant& plant, const Condition& c, std::uint64_t seed, double target,
                               const StrategySpec& s, const LoopSettings& ls,
                               const rig::Scenario* disturbance = nullptr);

// --- stopping-delay calibration ---------------------------------------------

struct CalibrationPoint {
  Condition condition;
  CommandState state;      ///< measured at the command (mean over the speed window)
  double speed = 0.0;      ///< m/s at the command (least-squares slope of the measured position)
  double overshoot = 0.0;  ///< measured position at rest - measured position at the command [m]
  double overshoot_true = 0.0;
  double delay() const { return speed > 0 ? overshoot / speed : 0.0; }
};

struct Calibration {
  double delay = 0.0;  ///< s: least-squares fit overshoot = speed * delay through the origin
  double delay_true = 0.0;
  double rms_residual = 0.0;                                ///< m, overshoot - speed * delay
  double min_delay = 0.0, max_delay = 0.0, sd_delay = 0.0;  ///< of the per-condition delays [s]
  std::vector<CalibrationPoint> points;
  /// The stopping-delay map fitted on the points (empty w when there are
  /// fewer than 3 points per feature), its rms residual of the overshoot and
  /// the same in 5-fold cross-validation (each fold's points predicted by a
  /// map fitted on the others) [m].
  DelayMap map;
  double map_rms_residual = NAN, map_cv_rms_residual = NAN;
};

/// The map as JSON: {"fitted", "constant_ms", and when fitted "features",
/// "coefficients_ms", "clamp_ms"}, the form `position --json` gives under
/// calibration.delay_map.
nlohmann::json delay_map_to_json(const DelayMap& m);
/// Reads a map from that object, or from a whole `position --json` /
/// `position --calibrate --json` output (calibration.delay_map or
/// delay_map). Throws EvalError naming the field on anything else
/// (an unfitted map, wrong features, non-finite numbers).
DelayMap delay_map_from_json(const nlohmann::json& j);

/// Least-squares fit of overshoot = speed x map(state) over the points
/// (empty w if there are fewer than 3 points per feature or the fit is singular).
DelayMap fit_delay_map(const std::vector<CalibrationPoint>& points);

/// Commands centre when the measured position first reaches command_at
/// (steady motion), for every condition, and fits overshoot = speed * delay.
Calibration calibrate_stopping_delay(PositioningPlant& plant, const std::vector<Condition>& conditions,
                                     std::uint64_t seed, double command_at, const LoopSettings& ls);

// --- the experiment and its summary ----------------------------------------

struct AbsStats {
  double mean = 0.0, p95 = 0.0, max = 0.0;  ///< of |values| [m]
  std::size_t n = 0;
};
/// Mean, 95th percentile (linear interpolation between order statistics,
/// rank p (n - 1)) and maximum of |v|.
AbsStats abs_stats(const std::vector<double>& v);

/// Load terciles: 0 low, 1 mid, 2 high for load < t[0], < t[1], else.
struct LoadTerciles {
  double t0 = 0.0, t1 = 0.0;
  int regime(double load_pa) const { return load_pa < t0 ? 0 : (load_pa < t1 ? 1 : 2); }
  /// Thresholds cutting the sorted distinct loads in three equal counts.
  static LoadTerciles of(const std::vector<double>& loads);
};

struct ExperimentSettings {
  std::vector<double> targets = {0.050, 0.100, 0.150, 0.200};  ///< m
  LoopSettings loop;
  std::uint64_t seed = 1;
  int threads = 1;
  /// progress(done runs, total runs); return false to cancel.
  std::function<bool(int, int)> progress;
  /// The disturbance of an approach (condition, target, seed), shared by every
  /// strategy of that approach; none (steady) when empty or not set.
  std::function<rig::Scenario(const Condition&, double target, std::uint64_t seed)> disturbance;
};

/// Approach disturbances of a disturbed campaign (docs/positioning.md
/// "Under disturbances"): each condition keeps the scenario kind its test
/// stroke ran under; the size and timing are drawn from the protocol's mix by
/// seed, and the onset is moved into the last 200 ms before the target
/// (onset position = target - flow / S0 x u, u uniform in [0, 0.2] s).
std::function<rig::Scenario(const Condition&, double, std::uint64_t)> approach_disturbances(
    const rig::ScenarioMix& mix, const std::vector<std::pair<Condition, std::string>>& scenario_of,
    double piston_area, double within = 0.2);

/// Runs every condition x target x strategy; one plant per worker thread
/// (make_plant), seeds per condition and target shared by the strategies.
std::vector<PositioningRun> run_experiment(
    const std::function<std::unique_ptr<PositioningPlant>()>& make_plant,
    const std::vector<Condition>& conditions, const std::vector<StrategySpec>& strategies,
    const ExperimentSettings& es);

/// The JSON summary of `hydrocast-cli position --json`: "strategies",
/// "regimes" (low / mid / high by load tercile), "true" (the same against
/// the true position), "conditions" (per condition: mean |stop error| per
/// strategy, model minus kinematic, model not worse than naive) and the
/// checks of docs/positioning.md.
nlohmann::json summarize(const std::vector<PositioningRun>& runs, const LoadTerciles& terciles);

/// The "disturbed" block of `position --json` (docs/positioning.md, "Under
/// disturbances"): the runs that met a disturbance (PositioningRun::scenario
/// set) summarised as the whole ("strategies", "true", "checks", "regimes"),
/// their count per strategy and per scenario, "model_over_kinematic" (ratio
/// of mean |stop error|) and the conditions where the model is worse than naive;
/// the same split by when the disturbance started: "onset_before_close" (the
/// kinematic run's command came after the onset, so the signals at the
/// command carry it) and "onset_during_stop" (it started after that command:
/// no strategy can see it), each with "strategies", "runs_per_strategy" and
/// "model_over_kinematic".
nlohmann::json summarize_disturbed(const std::vector<PositioningRun>& runs, const LoadTerciles& terciles,
                                   std::size_t strategies);

/// One row per run, in run order, with a header naming each column and its
/// unit: condition (load_mpa, flow_lmin, temp_c), target_mm, strategy,
/// scenario (empty: steady), reached, t_close_s, speed_at_close_mm_s,
/// x_true_at_close_mm, x_rest_mm, x_rest_true_mm, error_mm, error_true_mm,
/// stopped. `position --runs-csv`.
void write_runs_csv(std::ostream& out, const std::vector<PositioningRun>& runs);

/// Every condition of the campaign strokes whose indices are given, distinct,
/// in matrix order, thinned evenly to at most max_count (0: all).
std::vector<Condition> conditions_of(const std::vector<Condition>& all, int max_count);

}  // namespace hydrocast::eval
