// SPDX-License-Identifier: GPL-3.0-or-later
#include "presenters/campaign.hpp"

#include <QFileInfo>

#include "presenters/experiment_run.hpp"

namespace hydrocast::ui {

Campaign::Campaign(CampaignStore s, rig::RigConfig r, rig::Protocol p)
    : store_(std::move(s)), rig_(std::move(r)), protocol_(std::move(p)) {}

std::unique_ptr<Campaign> Campaign::create(const std::filesystem::path& path, const rig::RigConfig& rig,
                                           const rig::Protocol& protocol) {
  CampaignStore s = CampaignStore::create(path);
  s.set_rig_json(rig::rig_to_json(rig));
  s.set_protocol_json(rig::protocol_to_json(protocol));
  s.set_sensors(rig::sensor_infos(rig));
  s.set_meta("rig_id", rig.id);
  s.set_meta("created_by", "hydrocast " HC_VERSION);
  return std::unique_ptr<Campaign>(new Campaign(std::move(s), rig, protocol));
}

std::unique_ptr<Campaign> Campaign::open(const std::filesystem::path& path) {
  CampaignStore s = CampaignStore::open(path);
  const std::string rj = s.rig_json(), pj = s.protocol_json();
  rig::RigConfig r = rj.empty() ? rig::default_rig() : rig::parse_rig_json(rj);
  rig::Protocol p = pj.empty() ? rig::paper_protocol() : rig::parse_protocol_json(pj);
  return std::unique_ptr<Campaign>(new Campaign(std::move(s), std::move(r), std::move(p)));
}

void Campaign::setProtocol(const rig::Protocol& p) {
  protocol_ = p;
  store_.set_protocol_json(rig::protocol_to_json(p));
}

QString Campaign::title() const { return QFileInfo(path()).fileName(); }

bool Campaign::interrupted() const {
  const auto st = store_.meta("run_state");
  if (!st || (*st != "running" && *st != "paused")) return false;
  return resumeIndex() < static_cast<int>(protocol_.matrix().size());
}

int Campaign::resumeIndex() const { return ExperimentRun::resumePoint(store_, protocol_.matrix()); }

}  // namespace hydrocast::ui
