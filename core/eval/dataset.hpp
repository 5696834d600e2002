// SPDX-License-Identifier: GPL-3.0-or-later
// Stage datasets of HydroCast (docs/training.md): strokes of a campaign in
// memory (measured channels only, the true displacement kept aside for
// metrics), rows at a stated stride with the dx feature over a stated window,
// the stage-1 flow target (lag-shifted measured flow by default) and the raw
// input and target matrices of every stage (features x rows, SI units).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "data/sample.hpp"
#include "predict/model.hpp"
#include "rig/rig_config.hpp"

namespace hydrocast::eval {

/// Unusable data or settings for training or evaluation; the message says
/// what and where (stroke id, sample, channel).
struct EvalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One stroke: measured channels (what every model is fed and trained on)
/// and, apart, the true displacement (metrics only; NaN when unknown).
struct StrokeSeries {
  int64_t id = 0;
  Condition condition;
  std::vector<double> t, pn, pr, qs, temp, x;
  std::vector<double> x_true;
  std::vector<Phase> phase;  ///< each sample's phase (unknown where not labelled)
  std::string scenario;      ///< the stroke's disturbance scenario (empty: none)
  std::size_t size() const { return t.size(); }
};

struct CampaignData {
  std::vector<StrokeSeries> strokes;  ///< complete strokes, id order
  double sample_period = 0.01;        ///< s
  rig::RigConfig rig;
  std::string protocol_json;  ///< the protocol the campaign ran (empty if unknown)
  bool has_truth = false;
};

/// Loads the complete strokes of a campaign file. Throws EvalError for a
/// campaign without complete strokes or with an irregular sample period.
CampaignData load_campaign(const std::string& path);
/// Same from strokes already in memory (tests); `rig` gives geometry and sensors.
CampaignData make_campaign(const std::vector<Stroke>& strokes, const rig::RigConfig& rig);

/// Stage-1 target (docs/method.md section 2).
enum class FlowTarget {
  LagShifted,  ///< measured qs shifted back by the identified sensor lag (default)
  Measured,    ///< measured qs at t0
  Theoretical  ///< QL = S0 * dx / window (eq. 20)
};
FlowTarget flow_target_from_string(const std::string& s);
const char* to_string(FlowTarget t);

struct RowSettings {
  double horizon = 0.1;  ///< s
  double window = 0.05;  ///< dx feature window [s]
  double stride = 0.1;   ///< s between rows of a stroke
  int history = 20;      ///< samples before t0 every row must have (kinematic fit)
  double slope_span =
      0.0;           ///< dx by the least-squares slope over this span [s] (0: two-point; predict::dx_feature)
  int lag = 0;       ///< samples of flow sensor lag (stage-1 target)
  int max_lag = 10;  ///< samples of lag every row must leave after t1
  FlowTarget flow_target = FlowTarget::LagShifted;
  bool skip_nonfinite = false;  ///< drop rows that touch a NaN instead of throwing
  /// false: a log without a flow meter; the measured flow is not read (rows carry NaN for it), which
  /// needs the theoretical stage-1 target (eq. 20 from the displacement) and leaves out what reads
  /// the flow (the eq. 17 and oracle baselines, the paper's single-network inputs)
  bool measured_flow = true;
};
/// The kinematic extrapolation's gain on the dx feature, x_kin = x0 + gain x dx
/// (dx is the displacement change over the window): horizon / window. The
/// base the single network (StageData::slope_gain) and stage 3
/// (predict::Cascade::stage3_dx_gain) learn over with `--residual kinematic`.
inline double kinematic_gain(const RowSettings& rs) { return rs.horizon / rs.window; }

/// Whether any sample of the campaign has a flow reading (a rig with a flow meter).
bool has_flow_readings(const CampaignData& data);

/// Samples of a duration at a period; throws EvalError if not a whole number.
int samples_of(double seconds, double period, const char* what);

/// One row: the features at t0 and every target one horizon later.
struct Row {
  int stroke = 0;  ///< index into CampaignData::strokes
  int i = 0;       ///< sample index of t0
  predict::Features f;
  double qs0 = 0;                               ///< stage-1 target
  double pn1 = 0, pr1 = 0, temp1 = 0, qs1 = 0;  ///< measured at t1 (qs1 lag-shifted like qs0)
  double x1 = 0;                                ///< measured displacement at t1
  double x1_true = 0;                           ///< true displacement at t1 (NaN if unknown)
  Phase phase = Phase::unknown;  ///< the phase at t0 (what the predictor is in when it predicts)
};

/// Rows of the given strokes (indices into data.strokes), in stroke order.
std::vector<Row> build_rows(const CampaignData& data, const std::vector<int>& strokes, const RowSettings& rs);

/// Flow sensor lag identification (docs/training.md "Stage-1 target").
struct LagIdentification {
  int lag = 0;                      ///< samples; 0 when not identifiable
  int best_shift = 0;               ///< shift of the correlation peak, identifiable or not
  double best_correlation = 0;      ///< correlation at best_shift
  std::vector<double> correlation;  ///< per shift 0..max_lag
  std::size_t samples = 0;          ///< sample pairs used (at shift 0)
  bool identifiable = false;        ///< best_correlation >= min_correlation
};
/// Cross-correlation of qs(t + s) with QL(t) = S0 (x(t+1) - x(t-1)) / (2 period)
/// for s in [0, max_lag], both detrended per stroke (least-squares line
/// removed), pooled over the given strokes. The peak is accepted only if its
/// correlation reaches min_correlation: on strokes at constant flow, the
/// measured flow is sensor noise around a constant and every shift correlates
/// near 0, so no lag can be identified and the lag is 0.
LagIdentification identify_flow_lag_detail(const CampaignData& data, const std::vector<int>& strokes,
                                           int max_lag, double min_correlation = 0.2);
/// identify_flow_lag_detail(...).lag
int identify_flow_lag(const CampaignData& data, const std::vector<int>& strokes, int max_lag,
                      double min_correlation = 0.2);

/// Raw matrices of one stage (features x rows) with input names.
struct StageData {
  Eigen::MatrixXd x, y;
  std::vector<std::string> in_names, out_names;
  std::vector<int> fixed;  ///< input rows constant by design
  /// Noise of each target [SI] (empty: unknown). When set, fit_stage and the
  /// node search weigh each output's error by 1 / noise^2 (docs/training.md
  /// "Stage 2's loss").
  Eigen::VectorXd target_noise;
  /// A displacement network's target over the kinematic extrapolation: the
  /// residual input plus slope_gain x input slope_input (-1: none;
  /// predict::ScaledNet::slope_input).
  int slope_input = -1;
  double slope_gain = 0.0;
  /// Per row, a part of output 0's target that is no input of the network
  /// (empty: none): stage 3's kinematic base, predict::Cascade::stage3_dx_gain
  /// x dx. Training learns y(0) - base; whoever predicts adds it back.
  Eigen::RowVectorXd base;
};
StageData stage1_data(const std::vector<Row>& rows, const RowSettings& rs);
StageData stage2_data(const std::vector<Row>& rows, const RowSettings& rs);
/// Stage-3 rows; the target is x1 (the trainer makes it the change over x0).
StageData stage3_data(const std::vector<Row>& rows, const RowSettings& rs);
/// with_flow false: without the measured flow (predict::kSingleInputsNoFlow).
/// kinematic: the target over x0 + dx h / window (StageData::slope_input).
StageData single_data(const std::vector<Row>& rows, const RowSettings& rs, bool with_flow = true,
                      bool kinematic = false);

/// White-noise standard deviation of a sampled signal from its second
/// differences: for y_i = s_i + e_i with s smooth and e white,
/// var(y_{i+1} - 2 y_i + y_{i-1}) = 6 var(e). Pooled over the series; one
/// pass of 5-sigma clipping drops the second differences of real steps.
/// 0 when the series are constant or too short.
double noise_sd(const std::vector<const std::vector<double>*>& series);

/// The noise of stage 2's targets (pn1, pr1, dp1, T1, Qs1) [SI] over the
/// given strokes, each from its own sampled series (dp = pn - pr; Qs1 the
/// stage-1 target's series: lag-shifted or measured qs, or eq. 20's
/// theoretical flow from the displacement).
Eigen::VectorXd stage2_target_noise(const CampaignData& data, const std::vector<int>& strokes,
                                    const RowSettings& rs);

/// Throws EvalError naming the channel if a measured input that is not fixed
/// by design is constant over the rows (it cannot be min-max scaled).
void check_not_constant(const StageData& d, const std::string& stage);

}  // namespace hydrocast::eval
