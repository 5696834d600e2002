// SPDX-License-Identifier: GPL-3.0-or-later
// The twin checks the acceptance methods: run on the paper rig, each method
// must recover what the rig file says (the leakage coefficient with eq. 10's
// viscosity, the static friction, the stroke), a worn seal must fail the
// leakage step and a stick-slip friction must be found as crawling.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../data/temp_path.hpp"
#include "../rig/rig_test_util.hpp"
#include "accept/judge.hpp"
#include "accept/twin_runner.hpp"
#include "rig/rig_model.hpp"

using namespace hydrocast;
using namespace hydrocast::accept;

namespace {

Plan only(std::initializer_list<StepId> ids) {
  Plan full = default_plan(), p = full;
  p.steps.clear();
  for (StepId id : ids) p.steps.push_back(*full.find(id));
  return p;
}

rig::RigConfig rig_file(const char* name) {
  return rig::load_rig_file(hctest::source_dir() + "/resources/rigs/" + name + ".json");
}

/// The rig file's internal leakage coefficient at the oil temperature and the mean chamber pressure
/// (eq. 10's viscosity law), with eq. 13's compressibility factor at the pressure difference.
double k1_expected(const rig::RigConfig& rig, double temp, double pn, double dp) {
  const rig::RigModel m(rig);
  const double pr = pn - dp;
  const double mu_ref = m.viscosity(rig.cylinder.k1_ref_temp, 0.0), mu = m.viscosity(temp, 0.5 * (pn + pr));
  return rig.cylinder.k1_ref * mu_ref / mu * (1.0 + dp / m.bulk_modulus(pn));
}

void expect_leakage_methods_match(const rig::RigConfig& rig, const StepResult& r, double temp) {
  for (const char* m : {"decay", "settle"}) {
    const std::string k(m);
    const double pn = r.detail(k + ".cap_pressure") * 1e6, dp = r.detail(k + ".pressure_difference") * 1e6;
    const double expected = k1_expected(rig, temp, pn, dp);
    const double measured = r.detail(k + ".coefficient");
    EXPECT_NEAR(measured / expected, 1.0, 0.05)
        << m << ": " << measured << " vs " << expected << " m3/(s*Pa)";
  }
}

}  // namespace

TEST(TwinAcceptance, PaperRigPassesAndEachMethodRecoversTheRigFile) {
  const auto rig = rig_file("paper");
  const Plan plan = default_plan();
  const accept::Run run = run_plan_on_twin(rig, plan, {});
  EXPECT_TRUE(run.aborted.empty());
  const Verdict v = judge(run, rig);
  for (const auto& s : v.steps)
    EXPECT_TRUE(s.pass) << to_string(s.id) << ": " << s.value << " " << s.unit << " " << s.reason;
  EXPECT_TRUE(v.pass);
  ASSERT_EQ(v.steps.size(), static_cast<size_t>(kStepCount));

  // internal leakage: both methods equal K1 * dp within 5 %
  expect_leakage_methods_match(rig, *v.find(StepId::internal_leakage), plan.temperature);

  // starting pressure: the breakaway force (net pressure x area) is the static friction within 5 %, widened
  // by the two pressure transducers' calibration bound (+-0.125 % of their 25 MPa span each, rig file)
  const double fs = rig.friction.coulomb * rig.friction.static_ratio;
  const double off_pn = 0.5 * rig.sensor(Channel::pn).accuracy_fs * rig.sensor(Channel::pn).range_hi * 1e6;
  const double off_pr = 0.5 * rig.sensor(Channel::pr).accuracy_fs * rig.sensor(Channel::pr).range_hi * 1e6;
  const double a0 = rig.piston_area(), aa = rig.annulus_area();
  EXPECT_NEAR(v.find(StepId::starting_pressure_extend)->detail("breakaway_force"), fs,
              0.05 * fs + off_pn * a0 + off_pr * aa);
  EXPECT_NEAR(v.find(StepId::starting_pressure_retract)->detail("breakaway_force"), fs,
              0.05 * fs + off_pr * aa + off_pn * a0);

  // stroke: within the displacement sensor's linearity (0.05 % of 300 mm) and two resolution steps
  const auto& xs = rig.sensor(Channel::x);
  EXPECT_NEAR(v.find(StepId::stroke)->value, rig.cylinder.stroke * 1e3,
              xs.linearity_fs * (xs.range_hi - xs.range_lo) + 2 * xs.resolution);

  // no crawling with the paper's friction; the proof pressure was held (and above the rig's normal alarm)
  EXPECT_LT(v.find(StepId::low_pressure_run)->value, 5.0);
  EXPECT_GT(v.find(StepId::proof_pressure)->detail("extended.mean_pressure"), rig.max_pressure_alarm / 1e6);
}

TEST(TwinAcceptance, StartingPressureIsTheStaticFrictionWithIdealTransducers) {
  auto rig = rig_file("paper");
  for (Channel c : {Channel::pn, Channel::pr}) rig.sensors[static_cast<int>(c)].accuracy_fs = 0.0;
  const double fs = rig.friction.coulomb * rig.friction.static_ratio;
  for (uint64_t seed : {1u, 2u}) {
    TwinRunOptions o;
    o.seed = seed;
    const auto run = run_plan_on_twin(
        rig, only({StepId::starting_pressure_extend, StepId::starting_pressure_retract}), {}, o);
    const Verdict v = judge(run, rig);
    const auto* ext = v.find(StepId::starting_pressure_extend);
    const auto* ret = v.find(StepId::starting_pressure_retract);
    EXPECT_NEAR(ext->detail("breakaway_force") / fs, 1.0, 0.05);
    EXPECT_NEAR(ret->detail("breakaway_force") / fs, 1.0, 0.05);
    // the gross pressure carries the other chamber's back pressure: net = p - p_other * A_other / A
    EXPECT_NEAR(ext->detail("net_pressure"),
                ext->value - ext->detail("opposite_pressure") * rig.annulus_area() / rig.piston_area(), 1e-9);
  }
}

TEST(TwinAcceptance, WornSealFailsTheLeakageStep) {
  const auto paper = rig_file("paper"), worn = rig_file("worn-seal");
  const Plan plan = only({StepId::internal_leakage});
  const Verdict vp = judge(run_plan_on_twin(paper, plan, {}), paper);
  const Verdict vw = judge(run_plan_on_twin(worn, plan, {}), worn);
  const auto& p = *vp.find(StepId::internal_leakage);
  const auto& w = *vw.find(StepId::internal_leakage);
  EXPECT_TRUE(p.pass) << p.value;
  EXPECT_FALSE(w.pass) << w.value;
  EXPECT_GT(w.value, p.limit);
  expect_leakage_methods_match(worn, w, plan.temperature);
  EXPECT_NEAR(w.detail("settle.coefficient") / p.detail("settle.coefficient"), 10.0, 0.5);
}

TEST(TwinAcceptance, StickSlipIsFoundAsCrawling) {
  const auto slip = rig_file("stick-slip");
  const Verdict v = judge(run_plan_on_twin(slip, only({StepId::low_pressure_run}), {}), slip);
  const auto& r = *v.find(StepId::low_pressure_run);
  EXPECT_FALSE(r.pass);
  EXPECT_GT(r.value, 3.0 * r.limit);
  EXPECT_NE(r.reason.find("crawling"), std::string::npos);
}

TEST(TwinAcceptance, SafetyMonitorStopsThePlan) {
  auto rig = rig_file("paper");
  rig.max_pressure_alarm = 5e6;  // below what the 10 MPa load needs
  const auto run = run_plan_on_twin(rig, only({StepId::load_efficiency, StepId::stroke}), {});
  ASSERT_TRUE(run.aborted.count("load_efficiency"));
  EXPECT_NE(run.aborted.at("load_efficiency").find("pressure alarm"), std::string::npos);
  EXPECT_NE(run.aborted.at("stroke").find("not run"), std::string::npos);
  const Verdict v = judge(run, rig);
  EXPECT_FALSE(v.pass);
  EXPECT_FALSE(v.find(StepId::load_efficiency)->run);
}

TEST(TwinAcceptance, RunRoundTripsThroughTheCampaignStore) {
  const auto rig = rig_file("paper");
  RunInfo info;
  info.serial = "HC-50-0001";
  info.operator_name = "A. Tester";
  info.date = "2026-12-20";
  const auto run = run_plan_on_twin(
      rig, only({StepId::starting_pressure_extend, StepId::proof_pressure, StepId::stroke}), info);
  const hydrocast::test::TempPath tmp(".hcdb");
  const auto& path = tmp.path();
  {
    auto store = CampaignStore::create(path);
    save_run(store, run);
  }
  const auto store = CampaignStore::open(path);
  const auto back = load_run(store);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->info.serial, "HC-50-0001");
  EXPECT_EQ(back->records.size(), run.records.size());
  EXPECT_EQ(verdict_to_json(*back, judge(*back, rig)), verdict_to_json(run, judge(run, rig)));
}

TEST(TwinAcceptance, AnInterruptedRunResumesFromTheStepsItFinished) {
  const auto rig = rig_file("paper");
  const Plan plan = only(
      {StepId::starting_pressure_extend, StepId::stroke, StepId::load_efficiency, StepId::proof_pressure});
  RunInfo info;
  info.serial = "HC-50-0009";
  const hydrocast::test::TempPath tmp(".hcdb");
  size_t stored = 0;
  {
    // the run stops after its second step (as a crash between steps would: what step_done wrote stays)
    auto store = CampaignStore::create(tmp.path());
    RunWriter writer(store);
    TwinRunOptions o;
    o.step_done = [&](const accept::Run& r) {
      writer.write(r);
      stored = r.records.size();
    };
    o.progress = [](int i, int, StepId) { return i < 2; };
    const auto run = run_plan_on_twin(rig, plan, info, o);
    ASSERT_EQ(run.aborted.at("load_efficiency"), "cancelled");
  }
  auto store = CampaignStore::open(tmp.path());
  const auto partial = load_run(store);
  ASSERT_TRUE(partial.has_value());
  ASSERT_EQ(partial->records.size(), stored);
  ASSERT_GT(stored, 0u);
  EXPECT_FALSE(judge(*partial, rig).pass);  // two steps without records
  // resumed: the steps not finished run on the twin from rest, the finished ones are kept as they were
  RunWriter writer(store);
  TwinRunOptions o;
  o.resume = &*partial;
  o.step_done = [&](const accept::Run& r) { writer.write(r); };
  std::vector<StepId> ran;
  o.progress = [&](int i, int n, StepId id) {
    if (i < n) ran.push_back(id);
    return true;
  };
  const auto resumed = run_plan_on_twin(rig, plan, info, o);
  writer.write(resumed);
  EXPECT_EQ(ran, (std::vector<StepId>{StepId::load_efficiency, StepId::proof_pressure}));
  EXPECT_TRUE(resumed.aborted.empty());
  for (size_t i = 0; i < stored; ++i) EXPECT_EQ(resumed.records[i].samples, partial->records[i].samples);
  const auto back = load_run(store);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->records.size(), resumed.records.size());
  EXPECT_EQ(static_cast<size_t>(store.stroke_count()), back->records.size());  // nothing written twice
  EXPECT_TRUE(judge(*back, rig).pass);
  // a step that runs again: its stored strokes are marked superseded and the new ones written
  writer.supersede(StepId::stroke);
  writer.write(resumed);
  int superseded = 0;
  for (const auto& s : store.strokes())
    if (s.status == StrokeStatus::aborted && s.reason.find("superseded") != std::string::npos) ++superseded;
  EXPECT_EQ(superseded, 2);  // the stroke check's retraction and extension
  EXPECT_EQ(static_cast<size_t>(store.stroke_count()), resumed.records.size() + 2);
  EXPECT_EQ(load_run(store)->records.size(), resumed.records.size());
  // another cylinder's interrupted run is refused
  RunInfo other = info;
  other.serial = "HC-50-0010";
  EXPECT_THROW(run_plan_on_twin(rig, plan, other, o), PlanError);
}
