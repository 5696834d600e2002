// SPDX-License-Identifier: GPL-3.0-or-later
// A text-stream device on a pseudo-terminal: hydrocast-rig --wire text prints
// one line per sample with junk lines between (comments, which the profile's
// prefix leaves out, and broken data lines, which are malformed), and
// hydrocast-cli acquire --wire text reads it through a profile. The count of
// record is the rig's --log: from the first line stored to the last, every
// sample line the rig wrote is stored once, none that it did not write, each
// broken line after the first stored one counted malformed; at 100 Hz and at
// 1 kHz. Without its sequence column (the same device read by a profile that
// skips it) the samples are matched by their device time, and the figures say
// that losses cannot be counted.
#include <gtest/gtest.h>

#include <QStringList>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "../support/source_dir.hpp"
#include "data/campaign_store.hpp"
#include "io/text_profile.hpp"
#include "link_harness.hpp"

using namespace hctest;

namespace {

std::string profile(bool with_seq) {
  const std::string path = hctest::source_dir() + "/resources/text-profiles/hydrocast-rig.json";
  if (with_seq) return path;
  hydrocast::io::TextProfile p = hydrocast::io::load_text_profile(path);
  p.columns[0].channel = "skip";
  p.columns[0].unit.clear();
  const std::string f = tmp_path("no-seq.json");
  std::ofstream(f) << hydrocast::io::text_profile_to_json(p);
  return f;
}

/// Device times [us] of the samples stored, in order.
std::vector<long long> stored_times(const std::string& campaign) {
  const hydrocast::CampaignStore s = hydrocast::CampaignStore::open(campaign);
  std::vector<long long> t;
  for (const auto& x : s.unassigned_samples()) t.push_back(std::llround(x.t * 1e6));
  for (const auto& st : s.strokes(true))
    for (const auto& x : st.samples) t.push_back(std::llround(x.t * 1e6));
  std::sort(t.begin(), t.end());
  return t;
}

void run(int rate, bool with_seq) {
  const std::string tag = std::to_string(rate) + (with_seq ? "" : "-noseq");
  const std::string link = tmp_path("text-" + tag), log = tmp_path("text-" + tag + ".log"),
                    db = tmp_path("text-" + tag + ".hcdb");
  Rig rig(link, log, {"--wire", "text", "--rate", QString::number(rate), "--garbage-every", "0.05"});
  const Acquired a =
      acquire(link, db, 3.0, {"--wire", "text", "--profile", QString::fromStdString(profile(with_seq))});
  rig.stop();
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.figures.at("wire"), "text");
  EXPECT_EQ(a.figures.at("counts_losses").get<bool>(), with_seq);

  const auto lg = read_log(log);
  const std::vector<long long> times = stored_times(db);
  ASSERT_GT(times.size(), static_cast<std::size_t>(rate * 2)) << a.figures.dump();
  // the rig's sample lines by device time (a text line carries t in ms to 3 decimals: 1 us)
  std::map<long long, uint32_t> written;
  for (const auto& l : lg)
    if (l.kind == "frame") written[std::llround(l.t * 1e6)] = l.seq;
  const long long first = times.front(), last = times.back();
  std::size_t expected = 0;
  for (const auto& [t, seq] : written) {
    (void)seq;
    expected += t >= first && t <= last;
  }
  std::set<long long> unique(times.begin(), times.end());
  EXPECT_EQ(unique.size(), times.size()) << "a sample stored twice";
  std::size_t foreign = 0;
  for (long long t : times) foreign += written.count(t) == 0;
  EXPECT_EQ(foreign, 0u) << "samples the rig did not write";
  EXPECT_EQ(times.size(), expected) << "sample lines lost between the first and the last stored";
  if (with_seq) {
    const auto keys = stored_keys(db);
    EXPECT_EQ(keys.size(), times.size());
    EXPECT_EQ(a.figures.at("gaps").get<uint64_t>(), 0u);
  }
  // the broken data lines are malformed; the comments are not data and not counted
  std::size_t junk = 0;
  for (const auto& l : lg) junk += l.kind == "garbage" && l.t * 1e6 >= first && l.t * 1e6 <= last;
  const auto malformed = a.figures.at("malformed").get<uint64_t>();
  EXPECT_GE(malformed, junk / 2 - 1) << junk << " junk lines";
  EXPECT_LE(malformed, junk / 2 + 2) << junk << " junk lines";
  std::printf(
      "text %d Hz%s: %zu samples stored (%zu written in their span), %llu malformed of %zu junk lines, "
      "%.0f samples/s\n",
      rate, with_seq ? "" : " (no seq column)", times.size(), expected,
      static_cast<unsigned long long>(malformed), junk, a.figures.value("samples_per_s", 0.0));
}

}  // namespace

TEST(TextStream, HundredHertzWithJunkLines) { run(100, true); }
TEST(TextStream, OneKilohertzWithJunkLines) { run(1000, true); }
TEST(TextStream, WithoutSequenceColumnMatchedByTime) { run(1000, false); }
