// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-cli simulate: runs the experimental protocol on the rig's digital
// twin and writes a campaign store.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "accept/twin_runner.hpp"
#include "cli.hpp"
#include "data/campaign_store.hpp"
#include "rig/campaign_runner.hpp"

namespace hydrocast::cli {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("cannot open '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// An acceptance plan on the twin, unattended (prompts answered by the plan's defaults), into a new campaign.
int simulate_acceptance(const Options& o, const std::string& plan_text, const rig::RigConfig& rigc,
                        const std::filesystem::path& out, const std::filesystem::path& part) {
  accept::Plan plan;
  try {
    plan = accept::parse_plan_json(plan_text);
  } catch (const accept::PlanError& e) {
    throw UsageError("plan file '" + o.str("protocol") + "': " + e.what());
  }
  accept::RunInfo info;
  info.serial = o.str("serial");
  info.operator_name = o.str("operator");
  info.date = o.has("date") ? o.str("date") : rig::simulated_wall_time(0.0).substr(0, 10);
  info.oil = o.str("oil");
  accept::TwinRunOptions opt;
  opt.seed = static_cast<uint64_t>(o.integer("seed"));
  Progress bar("acceptance");
  opt.progress = [&](int i, int n, accept::StepId id) {
    bar.update(static_cast<double>(i) / std::max(n, 1), std::string(accept::to_string(id)));
    return true;
  };
  const auto t0 = std::chrono::steady_clock::now();
  accept::Run run;
  try {
    run = accept::run_plan_on_twin(rigc, plan, info, opt);
  } catch (const accept::PlanError& e) {
    bar.done();
    std::cerr << "hydrocast-cli simulate: the plan cannot run on rig '" << rigc.id << "': " << e.what()
              << '\n';
    return 1;
  }
  bar.done();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  {
    CampaignStore store = CampaignStore::create(part);
    accept::init_campaign(store, rigc, plan, "simulated");
    store.set_meta("seed", std::to_string(opt.seed));
    accept::save_run(store, run);
  }
  std::filesystem::rename(part, out);
  size_t samples = 0;
  double rig_s = 0;
  for (const auto& r : run.records) {
    samples += r.samples.size();
    if (!r.samples.empty()) rig_s += r.samples.back().t - r.samples.front().t;
  }
  if (o.on("json")) {
    nlohmann::json j = {
        {"plan", plan.id}, {"records", run.records.size()}, {"samples", samples},    {"recorded_s", rig_s},
        {"wall_s", wall},  {"campaign", out.string()},      {"aborted", run.aborted}};
    std::cout << j.dump() << std::endl;
  } else {
    std::printf("acceptance plan '%s': %zu records, %zu samples (%.0f s recorded) in %.1f s wall -> %s\n",
                plan.id.c_str(), run.records.size(), samples, rig_s, wall, out.string().c_str());
    for (const auto& [step, why] : run.aborted) std::printf("  %s: %s\n", step.c_str(), why.c_str());
  }
  return run.aborted.empty() ? 0 : 1;
}

int cmd_simulate(const std::vector<std::string>& args) {
  Options o(
      "simulate",
      "Runs the experimental protocol (or an acceptance-test plan, unattended) on the simulated rig and "
      "writes a campaign file.");
  o.value("rig", "FILE", "rig file (JSON); default: the paper's rig built in")
      .value("protocol", "FILE", "experiment protocol file (JSON); default: the paper's protocol built in")
      .value("strokes", "N", "run only the first N conditions of the test matrix", "-1")
      .value("seed", "S", "random seed of the sensors' noise", "1")
      .value("threads", "N", "worker threads (0: all cores)", "0")
      .value("campaign", "FILE", "campaign file to create (.hcdb)", std::nullopt, true)
      .value("serial", "S", "acceptance plans: the cylinder's serial number", "SIM-0001")
      .value("operator", "NAME", "acceptance plans: who ran the test", "hydrocast-cli")
      .value("date", "YYYY-MM-DD", "acceptance plans: the date of the test (default: the twin's)")
      .value("oil", "NAME", "acceptance plans: the oil's designation", "HM 46")
      .flag("json", "print one JSON object with the figures");
  if (!o.parse(args)) return 0;
  const rig::RigConfig rigc = o.has("rig") ? rig::load_rig_file(o.str("rig")) : rig::default_rig();
  const std::filesystem::path out = o.str("campaign");
  if (std::filesystem::exists(out)) throw UsageError("campaign file '" + out.string() + "' exists already");
  std::filesystem::path part = out;
  part += ".part";
  std::filesystem::remove(part);
  if (o.has("protocol")) {
    const std::string text = read_text(o.str("protocol"));
    if (accept::is_acceptance_plan(text)) return simulate_acceptance(o, text, rigc, out, part);
  }
  const rig::Protocol proto =
      o.has("protocol") ? rig::load_protocol_file(o.str("protocol")) : rig::paper_protocol();

  rig::RunOptions ro;
  ro.seed = static_cast<uint64_t>(o.integer("seed"));
  ro.max_strokes = static_cast<int>(o.integer("strokes"));
  ro.threads = static_cast<int>(o.integer("threads"));
  Progress bar("simulate");
  ro.progress = [&](int done, int total) {
    bar.update(static_cast<double>(done) / std::max(total, 1),
               std::to_string(done) + "/" + std::to_string(total));
    return true;
  };
  double store_s = 0.0;
  rig::RunStats st;
  {
    CampaignStore store = CampaignStore::create(part);
    store.set_rig_json(rig::rig_to_json(rigc));
    store.set_protocol_json(rig::protocol_to_json(proto));
    store.set_sensors(rig::sensor_infos(rigc));
    store.set_meta("source", "simulated");
    store.set_meta("rig_id", rigc.id);
    store.set_meta("seed", std::to_string(ro.seed));
    auto tx = std::make_unique<CampaignStore::Transaction>(store);
    int in_tx = 0;
    st = rig::run_campaign(rigc, proto, ro, [&](rig::RecordedStroke&& r) {
      const auto t0 = std::chrono::steady_clock::now();
      const double t_start = r.stroke.samples.empty() ? 0.0 : r.stroke.samples.front().t;
      const int64_t id = store.begin_stroke(r.stroke.condition, t_start, r.stroke.scenario);
      store.append_samples(id, r.stroke.samples);
      store.finish_stroke(id, r.stroke.status, r.stroke.reason);
      for (const auto& e : r.events) store.log_event(e);
      if (++in_tx >= 50) {
        tx->commit();
        tx = std::make_unique<CampaignStore::Transaction>(store);
        in_tx = 0;
      }
      store_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    });
    tx->commit();
    tx.reset();
  }
  bar.done();
  std::filesystem::rename(part, out);
  if (o.on("json")) {
    nlohmann::json j = {{"strokes", st.strokes},
                        {"complete", st.complete},
                        {"rejected", st.rejected},
                        {"samples", st.samples},
                        {"simulated_s", st.simulated_s},
                        {"wall_s", st.wall_s},
                        {"store_s", store_s},
                        {"simulated_per_wall", st.simulated_s / std::max(st.wall_s, 1e-9)},
                        {"solver_steps", st.solver_steps},
                        {"campaign", out.string()}};
    if (!st.scenarios.empty()) j["scenarios"] = st.scenarios;
    std::cout << j.dump() << std::endl;
  } else {
    std::printf(
        "%d strokes (%d complete, %d rejected), %lld samples, %.0f s of rig time in %.1f s wall "
        "(%.0f simulated s per wall s) -> %s\n",
        st.strokes, st.complete, st.rejected, st.samples, st.simulated_s, st.wall_s,
        st.simulated_s / std::max(st.wall_s, 1e-9), out.string().c_str());
    for (const auto& [name, n] : st.scenarios) std::printf("  %-15s %d strokes\n", name.c_str(), n);
  }
  return 0;
}

const Register register_simulate("simulate", "run the protocol on the simulated rig into a campaign file",
                                 cmd_simulate);

}  // namespace
}  // namespace hydrocast::cli
