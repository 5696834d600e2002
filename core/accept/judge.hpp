// SPDX-License-Identifier: GPL-3.0-or-later
// Judges an acceptance run (docs/acceptance.md): from each step's records the
// figure the step measures (starting pressure, pressure drop, leakage, speed
// variation, efficiency, stroke) against the plan's limit. Only the measured
// signals, the rig file's geometry and oil model are used, never the twin's
// truth: the same judge reads a real rig's campaign.
#pragma once

#include <string>
#include <vector>

#include "accept/run.hpp"
#include "rig/rig_config.hpp"

namespace hydrocast::accept {

/// A figure beside the step's value (per cycle, per method, per end), in its display unit.
struct Figure {
  std::string key;
  double value = kNaN;
  std::string unit;
};

struct StepResult {
  StepId id = StepId::trial_run;
  bool run = false;     ///< the step has records and was not aborted
  double value = kNaN;  ///< in `unit`
  std::string unit;     ///< MPa, mL/min, %, mm
  double limit = kNaN;  ///< in `unit`
  std::string
      limit_type;  ///< "max": value <= limit; "min": value >= limit; "within": |value - nominal| <= limit
  double nominal = kNaN;  ///< for "within"
  bool pass = false;
  std::string reason;  ///< why it failed or was not run; empty on a pass
  std::vector<Figure> details;
  /// The detail called key (NaN when absent).
  double detail(const std::string& key) const;
};

struct Verdict {
  std::vector<StepResult> steps;  ///< in the plan's order
  bool pass = false;              ///< every step run and passed
  const StepResult* find(StepId id) const;
};

Verdict judge(const Run& run, const rig::RigConfig& rig);
/// {"pass": .., "steps": {"<id>": {"value", "unit", "limit", "limit_type", "pass", "reason", "details"}},
/// "info": ..}
std::string verdict_to_json(const Run& run, const Verdict& v);

}  // namespace hydrocast::accept
