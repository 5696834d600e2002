// SPDX-License-Identifier: GPL-3.0-or-later
// The acceptance plan the over-the-link tests run (tests/io, tests/ui): the
// default plan's starting pressure (extending), its proof pressure with a 2 s
// hold, and its stroke check; and that plan's verdict on the twin in process,
// the figures a run over a link is compared with.
#pragma once

#include <string>

#include "accept/judge.hpp"
#include "accept/twin_runner.hpp"

namespace hctest {

inline hydrocast::accept::Plan link_plan(const std::string& id) {
  using hydrocast::accept::StepId;
  const hydrocast::accept::Plan full = hydrocast::accept::default_plan();
  hydrocast::accept::Plan p = full;
  p.id = id;
  p.steps = {*full.find(StepId::starting_pressure_extend), *full.find(StepId::proof_pressure),
             *full.find(StepId::stroke)};
  p.steps[1].hold = 2.0;
  return p;
}

inline const hydrocast::accept::Verdict& link_plan_in_process() {
  static const hydrocast::accept::Verdict v = [] {
    const auto rig = hydrocast::rig::default_rig();
    return hydrocast::accept::judge(hydrocast::accept::run_plan_on_twin(rig, link_plan("in-process"), {}),
                                    rig);
  }();
  return v;
}

}  // namespace hctest
