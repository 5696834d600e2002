// SPDX-License-Identifier: GPL-3.0-or-later
// Runs the experimental protocol on the simulated rig: for every condition of
// the test matrix it acts as the operator would (set relief valve 25, bring
// the load cylinder up, set the flow, extend cylinder 12, retract), detects
// the stroke on the measured signals (start of motion to stop), validates it
// (complete, flow stable, temperature stable, few missing values) and labels
// it with its condition. Temperature steps run in parallel: each block starts
// by heating the oil from the step below, with its own seed, so that the
// result does not depend on the number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "rig/protocol.hpp"
#include "rig/rig_config.hpp"
#include "rig/simulated_rig.hpp"

namespace hydrocast::rig {

struct RunOptions {
  uint64_t seed = 1;
  int max_strokes = -1;  ///< run only the first N conditions of the matrix (-1: all)
  int threads = 0;       ///< 0: all cores
  /// progress(done strokes, total strokes); return false to cancel.
  std::function<bool(int, int)> progress;
};

struct RunStats {
  int strokes = 0, complete = 0, rejected = 0, aborted = 0;
  std::map<std::string, int> scenarios;  ///< strokes per scenario (protocols with a scenario mix)
  long long samples = 0;
  double simulated_s = 0.0;  ///< rig time, heating included
  double wall_s = 0.0;
  long long solver_steps = 0;
  bool cancelled = false;
};

/// One recorded stroke and the events logged around it.
struct RecordedStroke {
  Stroke stroke;
  std::vector<Event> events;
};

/// Validates a recorded stroke against the protocol's thresholds; returns an
/// empty string when usable, else the reason.
std::string validate_stroke(const Stroke& s, const Protocol& p);

/// Operator's throttle 9 opening for a flow at a load (from the rig's gauges:
/// steady force balance and the supply pressure), m^2.
double throttle_area_for(const RigConfig& rig, double load_pa, double flow);

/// Brings the rig to a stroke's start as the operator does (protocol steps 4 and 6): relief valve 25 to
/// the load, load cylinder 16 up against rod 12 with cylinder 12 retracted, then both directional valves
/// centred and the flow set (throttle 9, or valve 8 alone). Samples every dt; logs the set points when
/// events is given; returns the settings now applied.
RigInputs retract_and_set_flow(SimulatedRig& rig, const Condition& c, double dt,
                               std::vector<Event>* events = nullptr);

/// The stored part of a recorded extension: from its first sample at the
/// protocol's record_from to its last at record_to (measured displacement);
/// empty when the recording never reaches record_from.
std::vector<Sample> recording_window(const std::vector<Sample>& rec, const Protocol& p);

/// Runs one stroke of a condition on a rig at rest; appends to events. With a
/// scenario, its disturbances start when the measured displacement reaches
/// their onset positions and end with the stroke; the stroke is labelled
/// with the scenario's name. Every sample gets its phase (data/phases.hpp).
RecordedStroke run_stroke(SimulatedRig& rig, const Condition& c, const Protocol& p,
                          const Scenario* scenario = nullptr);

/// Starts a disturbance on the rig now: adds it to the schedule (for a flow
/// step on throttle 9 with the area change the flow step needs at the
/// condition's load) and hands the schedule to the simulator.
void start_disturbance(SimulatedRig& rig, const Condition& c, const Disturbance& d,
                       DisturbanceSchedule& sched);

/// Starts the disturbances of `pending` due at sample s (those without a
/// position, and those whose position the measured displacement reached),
/// removes them from `pending` and returns them, in order.
std::vector<Disturbance> start_due_disturbances(SimulatedRig& rig, const Condition& c,
                                                std::vector<Disturbance>& pending, DisturbanceSchedule& sched,
                                                const Sample& s);

/// The seed of a condition's scenario draw in a campaign (independent of threads and blocks).
uint64_t scenario_seed(uint64_t campaign_seed, int condition_index);

/// Runs the protocol; sink receives the strokes in matrix order (on the calling thread).
RunStats run_campaign(const RigConfig& rig, const Protocol& p, const RunOptions& opt,
                      const std::function<void(RecordedStroke&&)>& sink);

/// ISO 8601 time of day for a simulated device time (campaigns start 2026-01-05T08:00:00Z).
std::string simulated_wall_time(double device_time);

}  // namespace hydrocast::rig
