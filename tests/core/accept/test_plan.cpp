// SPDX-License-Identifier: GPL-3.0-or-later
// Acceptance plans as data: the shipped file is the built-in plan, bad plans
// and plans the rig cannot run are refused with the field named.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../rig/rig_test_util.hpp"
#include "accept/plan.hpp"
#include "rig/protocol.hpp"

using namespace hydrocast;
using namespace hydrocast::accept;
using nlohmann::json;

namespace {

std::string plan_file() { return hctest::source_dir() + "/resources/protocols/acceptance.json"; }

/// The field a bad plan is refused for.
std::string refused_field(const json& j) {
  try {
    parse_plan_json(j.dump());
  } catch (const PlanError& e) {
    return e.field;
  }
  return "(accepted)";
}

std::string refused_on_rig(const Plan& p, const rig::RigConfig& rig) {
  try {
    validate_plan(p, rig);
  } catch (const PlanError& e) {
    return e.field;
  }
  return "(accepted)";
}

json step_of(json& j, const char* id) {
  for (auto& s : j["steps"])
    if (s["id"] == id) return s;
  return {};
}

}  // namespace

TEST(Plan, ShippedFileIsTheBuiltInPlan) {
  const Plan file = load_plan_file(plan_file());
  EXPECT_EQ(plan_to_json(file), plan_to_json(default_plan()));
  EXPECT_EQ(file.steps.size(), static_cast<size_t>(kStepCount));
  EXPECT_TRUE(is_acceptance_plan(hctest::read_file(plan_file())));
  EXPECT_FALSE(
      is_acceptance_plan(hctest::read_file(hctest::source_dir() + "/resources/protocols/paper.json")));
  // every step id by name, in order
  for (int i = 0; i < kStepCount; ++i)
    EXPECT_EQ(step_id_from_string(to_string(static_cast<StepId>(i))), static_cast<StepId>(i));
}

TEST(Plan, ValuesAreReadInTheirUnits) {
  const Plan p = default_plan();
  EXPECT_DOUBLE_EQ(p.rated_pressure, 10e6);
  EXPECT_DOUBLE_EQ(p.find(StepId::proof_pressure)->hold, 10.0);
  EXPECT_DOUBLE_EQ(p.find(StepId::proof_pressure)->limit2, 0.05e-3);
  EXPECT_NEAR(p.find(StepId::internal_leakage)->limit, 200e-6 / 60.0, 1e-15);
  EXPECT_NEAR(p.find(StepId::trial_run)->flow, 4e-3 / 60.0, 1e-15);
  EXPECT_DOUBLE_EQ(p.find(StepId::low_pressure_run)->limit, 0.10);
}

TEST(Plan, BadPlansNameTheField) {
  const json good = json::parse(plan_to_json(default_plan()));
  EXPECT_EQ(refused_field(good), "(accepted)");
  {
    json j = good;
    for (auto& s : j["steps"])
      if (s["id"] == "proof_pressure") s["limits"].erase("max_drop_MPa");
    EXPECT_EQ(refused_field(j), "steps.proof_pressure.limits.max_drop_MPa");
  }
  {
    json j = good;
    for (auto& s : j["steps"])
      if (s["id"] == "internal_leakage") s["limits"]["max_mL_min"] = -1.0;
    EXPECT_EQ(refused_field(j), "steps.internal_leakage.limits.max_mL_min");
  }
  {
    json j = good;
    j["steps"][0]["id"] = "burst";
    EXPECT_EQ(refused_field(j), "id");
  }
  {
    json j = good;
    j["steps"].push_back(step_of(j, "stroke"));
    EXPECT_EQ(refused_field(j), "steps.stroke");
  }
  {
    json j = good;
    j["cylinder"].erase("rated_pressure_MPa");
    EXPECT_EQ(refused_field(j), "cylinder.rated_pressure_MPa");
  }
  {
    json j = good;
    for (auto& s : j["steps"])
      if (s["id"] == "internal_leakage") s["methods"] = {"ultrasound"};
    EXPECT_EQ(refused_field(j), "steps.internal_leakage.methods");
  }
  // an experiment protocol reader refuses a plan and says what it is
  try {
    rig::parse_protocol_json(good.dump());
    ADD_FAILURE() << "a plan read as a protocol";
  } catch (const rig::ProtocolError& e) {
    EXPECT_EQ(e.field, "kind");
  }
}

TEST(Plan, StepsTheRigCannotDoAreRefusedBeforeAnyValveMoves) {
  const rig::RigConfig rig = rig::default_rig();
  EXPECT_EQ(refused_on_rig(default_plan(), rig), "(accepted)");
  {
    Plan p = default_plan();
    for (auto& s : p.steps)
      if (s.id == StepId::proof_pressure) s.factor = 2.0;  // 20 MPa above relief valve 23's 16 MPa
    EXPECT_EQ(refused_on_rig(p, rig), "steps.proof_pressure.factor");
  }
  {
    Plan p = default_plan();
    for (auto& s : p.steps)
      if (s.id == StepId::proof_pressure) s.alarm = 14e6;  // below the proof pressure
    EXPECT_EQ(refused_on_rig(p, rig), "steps.proof_pressure.limits.alarm_MPa");
  }
  {
    Plan p = default_plan();
    for (auto& s : p.steps)
      if (s.id == StepId::load_efficiency) s.loads.push_back(20e6);
    EXPECT_EQ(refused_on_rig(p, rig), "steps.load_efficiency.loads_MPa[5]");
  }
  {
    Plan p = default_plan();
    for (auto& s : p.steps)
      if (s.id == StepId::internal_leakage) s.position = 0.245;
    EXPECT_EQ(refused_on_rig(p, rig), "steps.internal_leakage.position_mm");
  }
  {
    Plan p = default_plan();
    p.find(StepId::trial_run);
    for (auto& s : p.steps)
      if (s.id == StepId::trial_run) s.flow = 20e-3 / 60.0;  // above the pump's 10 L/min
    EXPECT_EQ(refused_on_rig(p, rig), "steps.trial_run.flow_Lmin");
  }
  {
    Plan p = default_plan();
    p.temperature = 70.0;
    EXPECT_EQ(refused_on_rig(p, rig), "temperature_C");
  }
}
