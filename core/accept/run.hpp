// SPDX-License-Identifier: GPL-3.0-or-later
// One acceptance run: what was recorded at each step of a plan (the samples,
// the moments the procedure acted, the operator's answers) and who ran it on
// which cylinder. Written into and read from a campaign store: each record is
// a stroke labelled "acceptance:<step>:<part>", the rest is the campaign's
// "acceptance_run" meta entry (docs/file-formats.md).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "accept/plan.hpp"
#include "data/campaign_store.hpp"
#include "data/sample.hpp"

namespace hydrocast::accept {

/// A stretch of samples a step recorded, e.g. the ramp of a starting-pressure
/// step or the second extension of the trial run.
struct Record {
  StepId step = StepId::trial_run;
  std::string part;     ///< "extend_1", "ramp", "decay", "settle", "load_3", ...
  Condition condition;  ///< set points in force (load, flow, temperature)
  std::vector<Sample> samples;
  std::map<std::string, double> marks;  ///< device times the procedure acted: "shut", "hold_start", ...
};

struct RunInfo {
  std::string serial;         ///< the cylinder's serial number
  std::string cylinder_type;  ///< type designation
  std::string operator_name;
  std::string date;  ///< ISO date of the test
  std::string rig_id;
  std::string oil;  ///< the oil's designation
};

struct Run {
  Plan plan;
  RunInfo info;
  std::vector<Record> records;
  /// The operator's answers, by "<step>.<prompt id>".
  std::map<std::string, std::string> answers;
  /// Steps not completed and why (an alarm, a timeout, the operator's abort).
  std::map<std::string, std::string> aborted;

  std::vector<const Record*> records_of(StepId s) const;
  const Record* record(StepId s, const std::string& part) const;
};

/// Writes a run into a campaign step by step: each write() stores the records not stored yet as strokes
/// and rewrites the run's meta entry, in one transaction, so that a campaign interrupted between two
/// steps holds every step finished before (and resumes from there, TwinRunOptions::resume).
class RunWriter {
 public:
  /// Over a new campaign, or one that holds a run already (its records are kept).
  explicit RunWriter(CampaignStore& store);
  void write(const Run& run);
  /// The stored records of a step that runs again (resumed after an abort): their strokes are marked
  /// aborted ("superseded") and leave the run.
  void supersede(StepId step);

 private:
  CampaignStore& store_;
  std::map<std::string, int64_t> ids_;  ///< stroke of each record written, by record_label
};

/// What a new campaign of an acceptance run holds before its first record: the rig file, the plan, the
/// sensors, `source` (simulated, acquired) and the rig's id.
void init_campaign(CampaignStore& store, const rig::RigConfig& rig, const Plan& plan,
                   const std::string& source);

/// Stores a run in a (new) campaign: its records as strokes, the rest as meta.
void save_run(CampaignStore& store, const Run& run);
/// The run a campaign holds; nullopt when it holds none (a prediction campaign).
std::optional<Run> load_run(const CampaignStore& store);
/// The stroke label of a record ("acceptance:proof_pressure:extended").
std::string record_label(const Record& r);

}  // namespace hydrocast::accept
