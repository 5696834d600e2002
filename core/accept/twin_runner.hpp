// SPDX-License-Identifier: GPL-3.0-or-later
// Runs an acceptance plan on a rig, as the operator and the rig controller
// would: for each step the set points of the procedure in docs/acceptance.md
// (in the DAQ protocol's terms, rig/setpoints.hpp), the recording of what the
// sensors see, the operator's prompts (answered with the plan's defaults when
// nobody asks), and the safety monitor (the rig file's pressure alarm, or the
// proof step's own) that stops the plan. The rig is a RigPort: the twin in
// process (TwinPort) or a device over its serial link (io/rig_link_port.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "accept/run.hpp"
#include "rig/rig_config.hpp"
#include "rig/setpoints.hpp"
#include "rig/simulated_rig.hpp"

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
  /// Before the first step the oil must come within 1 degC of the plan's temperature (measured; the
  /// heater is set to it); the plan stops when it has not after this many seconds of rig time.
  double warmup_s = 1800.0;
};

/// A rig the plan's procedures command and read.
class RigPort {
 public:
  virtual ~RigPort() = default;
  virtual const rig::RigConfig& config() const = 0;
  /// Applies the set points now (a device over a link gets the commands for what changed).
  virtual void apply(const rig::Setpoints& s) = 0;
  /// The next sample; a live link waits for it and throws std::runtime_error when none comes in time.
  virtual Sample next() = 0;
  /// The sample period [s].
  virtual double period() const = 0;
};

/// The digital twin in process: the rig file's model at rest at the plan's temperature, sampled at the
/// plan's rate.
class TwinPort : public RigPort {
 public:
  TwinPort(const rig::RigConfig& rig, const Plan& plan, uint64_t seed);
  const rig::RigConfig& config() const override { return cfg_; }
  void apply(const rig::Setpoints& s) override;
  Sample next() override;
  double period() const override { return dt_; }

 private:
  rig::RigConfig cfg_;
  rig::SimulatedRig rig_;
  double dt_;
};

/// Validates the plan against the port's rig (validate_plan) and runs it.
Run run_plan(RigPort& port, const Plan& plan, const RunInfo& info, const TwinRunOptions& opt = {});

/// Validates the plan against the rig (validate_plan) and runs it on a TwinPort. Throws PlanError when
/// `resume` holds another plan or another cylinder.
Run run_plan_on_twin(const rig::RigConfig& rig, const Plan& plan, const RunInfo& info,
                     const TwinRunOptions& opt = {});

}  // namespace hydrocast::accept
