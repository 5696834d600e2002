// Runs an acceptance plan on the digital twin, unattended, as the wizard runs
// it on a rig: for each step the valve and pressure settings of the procedure
// in docs/acceptance.md, the recording of what the sensors see, the operator's
// prompts answered with the plan's defaults, and the safety monitor (pressure
// alarm of the rig file, or the proof step's own) that stops the plan.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "accept/run.hpp"
#include "rig/rig_config.hpp"

namespace hydrocast::accept {

struct TwinRunOptions {
  uint64_t seed = 1;
  /// progress(step index, step count, step id), before each step and once at the end; return false to
  /// cancel (the run so far is returned, the steps not run marked "cancelled"). May block (a pause).
  std::function<bool(int, int, StepId)> progress;
  /// The operator's answer to a step's prompt, asked before the step runs (unset: the plan's default);
  /// nullopt cancels the run before the step.
  std::function<std::optional<std::string>(StepId, const Prompt&)> ask;
  /// Called after each step with the run so far (to store it: RunWriter).
  std::function<void(const Run&)> step_done;
  /// A run interrupted earlier (load_run of its campaign): its records and answers are kept, the steps
  /// it finished are not run again, the others run on the twin from rest. Its plan must be this one.
  const Run* resume = nullptr;
};

/// Validates the plan against the rig (validate_plan) and runs it. Throws PlanError when `resume` holds
/// another plan or another cylinder.
Run run_plan_on_twin(const rig::RigConfig& rig, const Plan& plan, const RunInfo& info,
                     const TwinRunOptions& opt = {});

}  // namespace hydrocast::accept
