// SPDX-License-Identifier: GPL-3.0-or-later
#include "accept/run.hpp"

#include <nlohmann/json.hpp>

namespace hydrocast::accept {

using nlohmann::json;

namespace {
constexpr const char* kPrefix = "acceptance:";
constexpr const char* kMetaKey = "acceptance_run";
}  // namespace

std::vector<const Record*> Run::records_of(StepId s) const {
  std::vector<const Record*> out;
  for (const auto& r : records)
    if (r.step == s) out.push_back(&r);
  return out;
}

const Record* Run::record(StepId s, const std::string& part) const {
  for (const auto& r : records)
    if (r.step == s && r.part == part) return &r;
  return nullptr;
}

std::string record_label(const Record& r) { return kPrefix + std::string(to_string(r.step)) + ":" + r.part; }

RunWriter::RunWriter(CampaignStore& store) : store_(store) {
  const auto text = store.meta(kMetaKey);
  if (!text) return;
  const json j = json::parse(*text);  // (a named object: a range-for over a temporary's member would dangle)
  for (const json& e : j.at("records"))
    ids_[kPrefix + e.at("step").get<std::string>() + ":" + e.at("part").get<std::string>()] =
        e.at("stroke").get<int64_t>();
}

void RunWriter::supersede(StepId step) {
  const std::string prefix = kPrefix + std::string(to_string(step)) + ":";
  for (auto it = ids_.begin(); it != ids_.end();) {
    if (it->first.rfind(prefix, 0) == 0) {
      store_.finish_stroke(it->second, StrokeStatus::aborted,
                           "superseded: the step ran again when the run resumed");
      it = ids_.erase(it);
    } else {
      ++it;
    }
  }
}

void RunWriter::write(const Run& run) {
  CampaignStore::Transaction tx(store_);
  json recs = json::array();
  for (const Record& r : run.records) {
    const std::string label = record_label(r);
    auto it = ids_.find(label);
    if (it == ids_.end()) {
      const double t0 = r.samples.empty() ? 0.0 : r.samples.front().t;
      const int64_t id = store_.begin_stroke(r.condition, t0, label);
      store_.append_samples(id, r.samples);
      store_.finish_stroke(id, StrokeStatus::complete);
      it = ids_.emplace(label, id).first;
    }
    recs.push_back({{"stroke", it->second},
                    {"step", std::string(to_string(r.step))},
                    {"part", r.part},
                    {"marks", r.marks}});
  }
  const json j = {{"plan", json::parse(plan_to_json(run.plan))},
                  {"info",
                   {{"serial", run.info.serial},
                    {"cylinder_type", run.info.cylinder_type},
                    {"operator", run.info.operator_name},
                    {"date", run.info.date},
                    {"rig_id", run.info.rig_id},
                    {"oil", run.info.oil}}},
                  {"records", recs},
                  {"answers", run.answers},
                  {"aborted", run.aborted}};
  store_.set_meta(kMetaKey, j.dump());
  store_.set_meta("kind", "acceptance");
  store_.set_meta("cylinder_serial", run.info.serial);
  tx.commit();
}

void init_campaign(CampaignStore& store, const rig::RigConfig& rig, const Plan& plan,
                   const std::string& source) {
  store.set_rig_json(rig::rig_to_json(rig));
  store.set_protocol_json(plan_to_json(plan));
  store.set_sensors(rig::sensor_infos(rig));
  store.set_meta("source", source);
  store.set_meta("rig_id", rig.id);
}

void save_run(CampaignStore& store, const Run& run) { RunWriter(store).write(run); }

std::optional<Run> load_run(const CampaignStore& store) {
  const auto text = store.meta(kMetaKey);
  if (!text) return std::nullopt;
  const json j = json::parse(*text);
  Run run;
  run.plan = parse_plan_json(j.at("plan").dump());
  const json& info = j.at("info");
  run.info.serial = info.value("serial", "");
  run.info.cylinder_type = info.value("cylinder_type", "");
  run.info.operator_name = info.value("operator", "");
  run.info.date = info.value("date", "");
  run.info.rig_id = info.value("rig_id", "");
  run.info.oil = info.value("oil", "");
  run.answers = j.value("answers", std::map<std::string, std::string>{});
  run.aborted = j.value("aborted", std::map<std::string, std::string>{});
  for (const json& e : j.at("records")) {
    const Stroke s = store.stroke(e.at("stroke").get<int64_t>(), true);
    Record r;
    r.step = step_id_from_string(e.at("step").get<std::string>());
    r.part = e.at("part").get<std::string>();
    r.condition = s.condition;
    r.samples = s.samples;
    r.marks = e.value("marks", std::map<std::string, double>{});
    run.records.push_back(std::move(r));
  }
  return run;
}

}  // namespace hydrocast::accept
