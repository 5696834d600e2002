// SPDX-License-Identifier: GPL-3.0-or-later
// Disturbances during a stroke (docs/disturbances.md): load steps, ramps, a
// sinusoid and band-limited random fluctuation on the load cylinder (as a
// trajectory of relief valve 25's setting or as an external force), flow
// set-point steps on throttle 9 or speed-control valve 8, and the scenario mix
// a protocol draws them from by seed. A disturbance is a function of the time
// since its onset that is added to the operator's settings; the simulator
// evaluates it at every solver stage, so the profiles are smooth (raised-cosine
// rises, faded-in oscillations) and the solver's largest step resolves them.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "data/sample.hpp"
#include "rig/rig_model.hpp"

namespace hydrocast::rig {

/// What a stroke of a disturbed protocol runs under (one per stroke).
enum class ScenarioKind : int {
  steady = 0,
  load_step_up,
  load_step_down,
  load_ramp,
  load_sinusoid,
  load_random,
  flow_step,
};
inline constexpr int kScenarioCount = 7;
std::string_view to_string(ScenarioKind k);
/// Parses a scenario name; throws std::invalid_argument naming the valid ones.
ScenarioKind scenario_from_string(std::string_view s);

/// Where a load disturbance acts.
enum class LoadPath : int {
  relief25,  ///< relief valve 25's setting follows the trajectory (the load cylinder's pressure follows it)
  force,     ///< an external force on the load cylinder's rod (trajectory in Pa times its area)
};
std::string_view to_string(LoadPath p);
LoadPath load_path_from_string(std::string_view s);

/// One disturbance: its shape in time after the onset and what it acts on.
struct Disturbance {
  enum class Kind : int { load_step, load_ramp, load_sinusoid, load_random, flow_step };
  Kind kind = Kind::load_step;
  /// Onset when the measured displacement first reaches this [m] (NaN: at the valve command).
  double at_position = std::numeric_limits<double>::quiet_NaN();
  double size = 0.0;       ///< step: change [Pa] or, for flow_step, [m^3/s]; ramp: total change [Pa]
  double rise_time = 0.0;  ///< step: raised-cosine rise [s]
  double rate = 0.0;       ///< ramp: |dp/dt| [Pa/s]
  double amplitude = 0.0;  ///< sinusoid: [Pa]
  double frequency = 0.0;  ///< sinusoid [Hz]
  double rms = 0.0;        ///< random: RMS [Pa]
  double band_lo = 0.5, band_hi = 20.0;  ///< random: band [Hz]
  uint64_t seed = 0;                     ///< random: the components' frequencies and phases
  std::vector<double> freq, phase;       ///< random: the components (draw_components())
  LoadPath path = LoadPath::relief25;

  /// Random load: draws its components' frequencies and phases from seed and the band.
  void draw_components();
  bool is_load() const { return kind != Kind::flow_step; }
  /// Time from onset until the disturbance has settled [s] (infinity for the
  /// sinusoid and the random load, which last to the end of the stroke).
  double settle_time() const;
  /// The disturbance's value tau seconds after onset ([Pa] or [m^3/s]; 0 before onset).
  double value(double tau) const;
  /// The largest solver step that resolves the profile [s].
  double max_step() const;
  /// One line for the event log, with units.
  std::string describe() const;
};

/// The disturbances active in a stroke, with their onset times, applied to the
/// operator's settings at any time.
class DisturbanceSchedule {
 public:
  struct Active {
    Disturbance d;
    double onset = 0.0;                 ///< device time [s]
    double throttle_area_per_flow = 0;  ///< flow_step on throttle 9: d(area)/d(flow) [m^2/(m^3/s)]
    bool on_valve8 = false;             ///< flow_step acts on valve 8's set point
  };
  void add(const Active& a) { active_.push_back(a); }
  void clear() { active_.clear(); }
  bool empty() const { return active_.empty(); }
  const std::vector<Active>& active() const { return active_; }
  /// The settings in force at device time t: base plus every disturbance's value.
  RigInputs apply(double t, const RigInputs& base, double load_area) const;
  /// The largest solver step that resolves every active profile [s].
  double max_step() const;

 private:
  std::vector<Active> active_;
};

/// A protocol's scenario mix (protocol file section "scenarios"): the weights
/// of the scenarios and the ranges each disturbance's size and timing are
/// drawn from, uniformly, by seed.
struct ScenarioMix {
  struct Range {
    double lo = 0, hi = 0;
  };
  std::vector<double> weights = std::vector<double>(kScenarioCount, 1.0);  ///< by ScenarioKind
  Range onset{0.040, 0.200};                                               ///< m, measured displacement
  Range step_size{1e6, 5e6};                                               ///< Pa
  Range step_rise{0.005, 0.020};                                           ///< s
  Range ramp_rate{5e6, 50e6};                                              ///< Pa/s
  Range ramp_change{1e6, 4e6};                                             ///< Pa
  Range sine_amplitude{0.2e6, 1.0e6};                                      ///< Pa
  Range sine_frequency{1.0, 10.0};                                         ///< Hz
  Range random_rms{0.01, 0.05};                                            ///< fraction of the set load
  Range random_band{0.5, 20.0};   ///< Hz (the band itself, not drawn)
  Range flow_change{0.2, 0.5};    ///< fraction of the set flow (sign drawn)
  Range flow_rise{0.020, 0.100};  ///< s
  LoadPath path = LoadPath::relief25;
  double min_load = 0.5e6;   ///< Pa: a load never goes below it
  double max_load = 10.5e6;  ///< Pa: nor above it (relief valve 23 at 12 MPa must still pass the flow)
};

/// A drawn scenario: its kind and its disturbances (none for steady).
struct Scenario {
  ScenarioKind kind = ScenarioKind::steady;
  std::vector<Disturbance> disturbances;
};

/// Draws a stroke's scenario for a condition. Scenarios that do not fit the
/// condition (a step up or ramp with less than the smallest step of headroom
/// below max_load, a step down with too little above min_load) are left out
/// of that condition's draw, so the mix is the weights among the feasible ones.
Scenario draw_scenario(const ScenarioMix& mix, const Condition& c, uint64_t seed);
/// The disturbance of a given scenario kind for a condition, its size and
/// timing drawn from the mix's ranges by seed (none for steady).
std::vector<Disturbance> draw_disturbance(const ScenarioMix& mix, const Condition& c, ScenarioKind kind,
                                          uint64_t seed);

}  // namespace hydrocast::rig
