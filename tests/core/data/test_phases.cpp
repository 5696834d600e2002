// SPDX-License-Identifier: GPL-3.0-or-later
// Phase labels worked out by hand, the phase and scenario columns of the
// store (round trip, upgrade of a version-1 file) and of the CSV (round
// trip, a bad phase named by row and column).
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <sstream>

#include "data/campaign_store.hpp"
#include "data/csv.hpp"
#include "data/phases.hpp"
#include "temp_path.hpp"

namespace hydrocast {
namespace {

/// At rest until 0.2 s, then a ramp at 40 mm/s, sampled at 100 Hz from -0.1 s to 4 s.
std::vector<Sample> ramp_stroke() {
  std::vector<Sample> s;
  for (int k = -10; k <= 400; ++k) {
    Sample x;
    x.t = k * 0.01;
    x.measured.x = x.t > 0.2 ? 0.040 * (x.t - 0.2) : 0.0;
    s.push_back(x);
  }
  return s;
}

TEST(Phases, LabelsWorkedOutByHand) {
  std::vector<Sample> s = ramp_stroke();
  PhaseMarks m;
  m.t_command = 0.0;
  m.t_close = 3.0;
  m.disturbances.push_back({2.0, 2.05});
  const double steady = label_phases(s, m);
  EXPECT_NEAR(steady, 0.040, 1e-9);
  for (const auto& x : s) {
    Phase want = Phase::steady;
    // the 50 ms least-squares slope is exact from 0.25 s (six samples on the ramp); at 0.24 s the
    // sample at 0.19 s lies 0.4 mm above the ramp's line and pulls the slope to 0.857 * 40 mm/s
    if (x.t < -1e-9) {
      want = Phase::unknown;
    } else if (x.t < 0.25 - 1e-9) {
      want = Phase::startup;
    }
    if (x.t >= 2.0 - 1e-9 && x.t <= 2.25 + 1e-9) want = Phase::disturbed;
    if (x.t >= 3.0 - 1e-9) want = Phase::stopping;
    EXPECT_EQ(x.phase, want) << "t = " << x.t;
  }
  // an unending disturbance (a sinusoid) is disturbed to the close command
  std::vector<Sample> u = ramp_stroke();
  m.disturbances = {{1.0, INFINITY}};
  label_phases(u, m);
  for (const auto& x : u) {
    if (x.t >= 1.0 - 1e-9 && x.t < 3.0 - 1e-9) {
      EXPECT_EQ(x.phase, Phase::disturbed) << x.t;
    }
  }
}

TEST(Phases, NamesRoundTripAndUnknownNamesAreRefused) {
  for (int i = 0; i < kPhaseCount; ++i) {
    const auto p = static_cast<Phase>(i);
    EXPECT_EQ(phase_from_string(to_string(p)), p);
  }
  EXPECT_EQ(phase_from_string(""), Phase::unknown);
  EXPECT_THROW(phase_from_string("cruise"), std::invalid_argument);
}

Stroke labelled_stroke() {
  Stroke k;
  k.condition = {4, 3e6, 1e-4, 30.0, false};
  k.scenario = "load_ramp";
  k.status = StrokeStatus::complete;
  const Phase ph[] = {Phase::startup, Phase::steady, Phase::disturbed, Phase::stopping, Phase::unknown};
  for (int i = 0; i < 10; ++i) {
    Sample s;
    s.t = 1.0 + 0.01 * i;
    s.measured = {2e6, 1e5, 1e-4, 30.0, 0.001 * i};
    s.phase = ph[i % 5];
    k.samples.push_back(s);
  }
  k.t_start = k.samples.front().t;
  return k;
}

TEST(Phases, StoreKeepsPhasesAndScenarioAndUpgradesVersion1) {
  test::TempPath path("phases.hcdb");
  const Stroke k = labelled_stroke();
  {
    CampaignStore st = CampaignStore::create(path.path());
    const int64_t id = st.begin_stroke(k.condition, k.t_start, k.scenario);
    st.append_samples(id, k.samples);
    st.finish_stroke(id, StrokeStatus::complete);
    const Stroke back = st.stroke(id);
    EXPECT_EQ(back.scenario, "load_ramp");
    ASSERT_EQ(back.samples.size(), k.samples.size());
    for (size_t i = 0; i < k.samples.size(); ++i) EXPECT_EQ(back.samples[i].phase, k.samples[i].phase) << i;
    EXPECT_EQ(st.strokes(true).at(0).samples.at(2).phase, Phase::disturbed);
  }
  // make it a version-1 file as HydroCast 1 wrote it (no phase, no scenario), then reopen
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.path().c_str(), &db), SQLITE_OK);
    const char* sql =
        "ALTER TABLE samples DROP COLUMN phase; ALTER TABLE strokes DROP COLUMN scenario; "
        "UPDATE meta SET value = '1' WHERE key = 'schema_version';";
    char* err = nullptr;
    ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
    sqlite3_close(db);
  }
  CampaignStore st = CampaignStore::open(path.path());
  EXPECT_EQ(st.schema_version(), 2);
  EXPECT_EQ(st.meta("schema_version"), "2");
  const Stroke back = st.strokes(true).at(0);
  EXPECT_EQ(back.scenario, "");
  for (const auto& s : back.samples) EXPECT_EQ(s.phase, Phase::unknown);
  EXPECT_EQ(back.samples.size(), k.samples.size());
}

TEST(Phases, CsvCarriesPhaseAndScenario) {
  test::TempPath a("a.hcdb"), b("b.hcdb");
  const Stroke k = labelled_stroke();
  {
    CampaignStore st = CampaignStore::create(a.path());
    const int64_t id = st.begin_stroke(k.condition, k.t_start, k.scenario);
    st.append_samples(id, k.samples);
    st.finish_stroke(id, StrokeStatus::complete);
  }
  std::ostringstream out;
  export_csv(CampaignStore::open(a.path()), out);
  const std::string text = out.str();
  EXPECT_NE(text.find(",load_ramp,disturbed\n"), std::string::npos);
  EXPECT_NE(text.find(",load_ramp,\n"), std::string::npos);  // unknown phase: an empty cell
  CampaignStore st = CampaignStore::create(b.path());
  std::istringstream in(text);
  import_csv(in, st);
  const Stroke back = st.strokes(true).at(0);
  EXPECT_EQ(back.scenario, "load_ramp");
  ASSERT_EQ(back.samples.size(), k.samples.size());
  for (size_t i = 0; i < k.samples.size(); ++i) EXPECT_EQ(back.samples[i].phase, k.samples[i].phase) << i;

  // a bad phase: the error names the row and the column; a scenario that changes within a stroke too
  std::string bad = text;
  bad.replace(bad.find(",load_ramp,steady\n"), 18, ",load_ramp,cruise\n");
  std::istringstream in2(bad);
  try {
    parse_campaign_csv(in2.str());
    FAIL() << "accepted";
  } catch (const CsvError& e) {
    EXPECT_EQ(e.column(), "phase");
    EXPECT_EQ(e.row(), 3u);
  }
  std::string changed = text;
  changed.replace(changed.rfind(",load_ramp,"), 11, ",flow_step,");
  try {
    parse_campaign_csv(changed);
    FAIL() << "accepted";
  } catch (const CsvError& e) {
    EXPECT_EQ(e.column(), "scenario");
  }
}

}  // namespace
}  // namespace hydrocast
