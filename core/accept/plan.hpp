// SPDX-License-Identifier: GPL-3.0-or-later
// Acceptance-test plans as data (docs/acceptance.md): the steps a rig runs on
// every cylinder before it leaves the line (trial run, minimum starting
// pressure both ways, proof pressure, internal leakage, low-pressure run,
// load efficiency, stroke), each with its parameters and its limits. Read from
// resources/protocols/acceptance*.json ("format": "hydrocast-protocol",
// "kind": "acceptance"); every key carries its unit; held here in SI units.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rig/rig_config.hpp"

namespace hydrocast::accept {

/// A bad plan, or a plan the rig cannot run: `field` is the JSON path (e.g. "steps.proof_pressure.factor").
struct PlanError : std::runtime_error {
  PlanError(std::string field_path, const std::string& reason)
      : std::runtime_error(field_path.empty() ? reason : field_path + ": " + reason),
        field(std::move(field_path)) {}
  std::string field;
};

/// The steps, in the order a plan runs them; their names are the JSON and CLI ids.
enum class StepId {
  trial_run,
  starting_pressure_extend,
  starting_pressure_retract,
  proof_pressure,
  internal_leakage,
  low_pressure_run,
  load_efficiency,
  stroke
};
inline constexpr int kStepCount = 8;
std::string_view to_string(StepId s);
/// Parses a step id; throws PlanError naming the accepted ids.
StepId step_id_from_string(std::string_view s);

/// Something only a person can do at a step: confirm an action ("connect the
/// cylinder") or enter a reading ("external leakage seen"). Headless runs
/// answer with `default_answer`.
struct Prompt {
  std::string id;
  std::string text;
  bool reading = false;  ///< a value to type (with unit), not a yes/no confirmation
  std::string unit;      ///< of a reading
  std::string default_answer;
};

struct StepPlan {
  StepId id = StepId::trial_run;
  std::vector<Prompt> prompts;
  // parameters (SI; which ones a step reads is in docs/acceptance.md)
  int cycles = 0;                     ///< full strokes (trial run, low-pressure run)
  double flow = 0.0;                  ///< m^3/s set on throttle 9
  double pressure = 0.0;              ///< Pa: relief valve 23 (low-pressure run, stroke check)
  double ramp = 0.0;                  ///< Pa/s: pressure ramp of relief valve 23
  double motion = 0.0;                ///< m: first movement (starting pressure)
  double factor = 0.0;                ///< proof pressure over the rated pressure
  double hold = 0.0;                  ///< s the proof pressure is held
  double position = 0.0;              ///< m: piston position of the settle method
  double settle = 0.0;                ///< s before the leakage is measured
  double measure = 0.0;               ///< s the leakage is measured over
  bool decay = false, creep = false;  ///< internal-leakage methods: pressure decay, settle (creep under load)
  std::vector<double> loads;          ///< Pa, relief valve 25 (load efficiency)
  // limits (SI)
  double limit = 0.0;   ///< the step's main limit (see limit_type)
  double limit2 = 0.0;  ///< proof pressure: largest movement during the hold [m]
  double alarm = 0.0;   ///< proof pressure: the pressure alarm in force during the step [Pa]
};

struct Plan {
  std::string id = "acceptance";
  std::string name;
  double rated_pressure = 10e6;  ///< Pa, the cylinder's nameplate pressure
  double temperature = 40.0;     ///< degC of the oil during the tests
  double sample_rate = 200.0;    ///< Hz recorded
  std::vector<StepPlan> steps;   ///< in run order, each id at most once

  const StepPlan* find(StepId id) const;
};

/// Whether a protocol file's JSON text holds an acceptance plan ("kind": "acceptance").
bool is_acceptance_plan(std::string_view json_text);
Plan parse_plan_json(std::string_view text);
Plan load_plan_file(const std::string& path);
std::string plan_to_json(const Plan& p);
/// The default plan (what resources/protocols/acceptance.json holds).
Plan default_plan();

/// Refuses, before any valve moves, a plan the rig cannot run: a proof
/// pressure above relief valve 23's highest setting or the pressure sensors'
/// range, a load above relief valve 25's, a flow above the pump's, a settle
/// position outside the stroke, a test temperature at the alarm. Throws
/// PlanError naming the plan's field.
void validate_plan(const Plan& p, const rig::RigConfig& rig);

}  // namespace hydrocast::accept
