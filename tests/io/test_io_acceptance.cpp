// SPDX-License-Identifier: GPL-3.0-or-later
// An acceptance plan over the real path: hydrocast-rig on a pseudo-terminal
// (line protocol, then Modbus RTU), hydrocast-cli acquire --protocol driving
// it in real time (relief valve 23 ramps and the proof pressure through RV23,
// the heartbeat through the holds), the campaign judged here. The figures
// must agree with the same plan run on the twin in process: the starting
// pressure within 5 %, the stroke within 0.2 mm, the proof pressure reached.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/link_plan.hpp"
#include "accept/judge.hpp"
#include "accept/twin_runner.hpp"
#include "link_harness.hpp"

using namespace hydrocast;

namespace {

accept::Plan link_plan() { return hctest::link_plan("acceptance-link"); }

std::string plan_file() {
  const std::string f = hctest::tmp_path("link-plan.json");
  std::ofstream(f) << accept::plan_to_json(link_plan());
  return f;
}

const accept::Verdict& in_process() { return hctest::link_plan_in_process(); }

void run_over(const char* wire) {
  const std::string link = hctest::tmp_path(std::string("rig-") + wire),
                    campaign = hctest::tmp_path(std::string(wire) + ".hcdb");
  QStringList rig_args = {"--rate", "100", "--oil-temp", "40"};
  if (std::string(wire) == "modbus") rig_args += {"--wire", "modbus"};
  hctest::Rig rig(link, hctest::tmp_path(std::string("rig-") + wire + ".log"), rig_args);
  QStringList extra = {"--protocol", QString::fromStdString(plan_file()), "--serial", "HC-LINK-1", "--wire",
                       wire};
  const auto a = hctest::acquire(link, campaign, 60, extra);
  rig.stop();
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_TRUE(a.figures.at("pass").get<bool>()) << a.figures.dump();
  EXPECT_TRUE(a.figures.at("aborted").empty()) << a.figures.dump();

  const auto store = CampaignStore::open(campaign);
  const auto run = accept::load_run(store);
  ASSERT_TRUE(run.has_value());
  EXPECT_EQ(run->info.serial, "HC-LINK-1");
  const accept::Verdict v = accept::judge(*run, rig::default_rig());
  const auto* sp = v.find(accept::StepId::starting_pressure_extend);
  const auto* ref = in_process().find(accept::StepId::starting_pressure_extend);
  EXPECT_NEAR(sp->value / ref->value, 1.0, 0.05)
      << wire << ": " << sp->value << " vs " << ref->value << " MPa";
  EXPECT_NEAR(v.find(accept::StepId::stroke)->value, in_process().find(accept::StepId::stroke)->value, 0.2);
  // the proof pressure came through RV23: held above the rig's normal 14 MPa alarm at both ends
  const auto* proof = v.find(accept::StepId::proof_pressure);
  EXPECT_GT(proof->detail("extended.mean_pressure"), 14.5) << wire;
  EXPECT_GT(proof->detail("retracted.mean_pressure"), 14.5) << wire;
  EXPECT_TRUE(v.pass) << wire;
}

}  // namespace

TEST(AcceptanceOverTheLink, LineProtocol) { run_over("line"); }

TEST(AcceptanceOverTheLink, ModbusRtu) { run_over("modbus"); }
