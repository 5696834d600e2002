// SPDX-License-Identifier: GPL-3.0-or-later
#include "data/cleaning.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace hydrocast {
namespace {

/// A smooth stroke: pn and x ramp, the other channels flat; t = 6 ms * i.
Stroke ramp_stroke(int64_t id, int n) {
  Stroke k;
  k.id = id;
  for (int i = 0; i < n; ++i) {
    Sample s;
    s.t = 0.006 * i;
    s.seq = static_cast<uint32_t>(i);
    s.measured = {2e6 + 1000.0 * i, 1.5e5, 1e-4, 40.0, 0.001 * i};
    k.samples.push_back(s);
  }
  return k;
}

std::vector<uint32_t> seqs(const Stroke& k) {
  std::vector<uint32_t> out;
  for (const auto& s : k.samples) out.push_back(s.seq);
  return out;
}

bool has_seq(const Stroke& k, uint32_t seq) {
  const auto v = seqs(k);
  return std::find(v.begin(), v.end(), seq) != v.end();
}

TEST(Cleaning, CountsEachReasonPerChannel) {
  Stroke k = ramp_stroke(4, 30);
  k.samples[3].measured.pn = kNaN;
  k.samples[5].measured.pn = kNaN;
  k.samples[5].measured.x = kNaN;
  k.samples[7].truth.qs = 1.0;         // truth channels are not looked at
  k.samples[15].measured.pr += 1e6;    // a spike of 1 MPa on a flat 0.15 MPa
  k.samples[20].measured.temp = 45.0;  // 5 degC on a flat 40 degC
  Sample dup = k.samples[8];
  dup.seq = 100;
  k.samples.insert(k.samples.begin() + 9, dup);  // same t as sample 8

  const std::vector<Stroke> in = {k};
  const auto r = clean_strokes(in, CleaningOptions{});
  ASSERT_EQ(r.strokes.size(), 1u);
  const CleaningReport& rep = r.report;
  EXPECT_EQ(rep.strokes_in, 1u);
  EXPECT_EQ(rep.strokes_out, 1u);
  EXPECT_EQ(rep.samples_in, 31u);
  EXPECT_EQ(rep.missing_samples, 2u);
  EXPECT_EQ(rep.missing_by_channel[static_cast<size_t>(Channel::pn)], 2u);
  EXPECT_EQ(rep.missing_by_channel[static_cast<size_t>(Channel::x)], 1u);
  EXPECT_EQ(rep.missing_by_channel[static_cast<size_t>(Channel::pr)], 0u);
  EXPECT_EQ(rep.duplicate_samples, 1u);
  EXPECT_EQ(rep.outlier_samples, 2u);
  EXPECT_EQ(rep.outliers_by_channel[static_cast<size_t>(Channel::pr)], 1u);
  EXPECT_EQ(rep.outliers_by_channel[static_cast<size_t>(Channel::temp)], 1u);
  EXPECT_EQ(rep.outliers_by_channel[static_cast<size_t>(Channel::pn)], 0u);  // the ramp is not an outlier
  EXPECT_EQ(rep.outliers_by_channel[static_cast<size_t>(Channel::x)], 0u);
  EXPECT_EQ(rep.samples_out, 26u);
  const Stroke& out = r.strokes[0];
  EXPECT_EQ(out.samples.size(), 26u);
  EXPECT_EQ(out.id, 4);
  for (uint32_t gone : {3u, 5u, 100u, 15u, 20u}) EXPECT_FALSE(has_seq(out, gone)) << gone;
  for (uint32_t kept : {0u, 4u, 7u, 8u, 14u, 16u, 29u}) EXPECT_TRUE(has_seq(out, kept)) << kept;
  EXPECT_NE(rep.summary().find("outliers: 2 samples (pr 1, T 1)"), std::string::npos) << rep.summary();
}

TEST(Cleaning, DropsShortStrokesAndSaysWhich) {
  std::vector<Stroke> in = {ramp_stroke(1, 12), ramp_stroke(2, 9), ramp_stroke(3, 12)};
  in[2].samples[0].measured.qs = kNaN;
  in[2].samples[1].measured.qs = kNaN;  // 10 left
  in[2].samples[2].measured.qs = kNaN;  // 9 left: too short
  CleaningOptions opt;
  opt.min_samples = 10;
  const auto r = clean_strokes(in, opt);
  ASSERT_EQ(r.strokes.size(), 1u);
  EXPECT_EQ(r.strokes[0].id, 1);
  EXPECT_EQ(r.report.short_strokes, 2u);
  EXPECT_EQ(r.report.short_stroke_samples, 18u);
  EXPECT_EQ(r.report.samples_in, 33u);
  EXPECT_EQ(r.report.samples_out, 12u);
  ASSERT_EQ(r.report.dropped_strokes.size(), 2u);
  EXPECT_EQ(r.report.dropped_strokes[0].first, 2);
  EXPECT_EQ(r.report.dropped_strokes[1].first, 3);
  EXPECT_NE(r.report.dropped_strokes[1].second.find("9 samples < 10"), std::string::npos);
}

TEST(Cleaning, RuleThresholdAndSwitchesAreHonoured) {
  Stroke k = ramp_stroke(1, 40);
  k.samples[10].measured.pr += 2e5;  // 0.2 MPa: above 5 * 20 kPa, below 20 * 20 kPa
  k.samples[11].measured.pn = kNaN;
  k.samples[12].t = k.samples[13].t;
  const std::vector<Stroke> in = {k};

  CleaningOptions opt;
  auto r = clean_strokes(in, opt);
  EXPECT_EQ(r.report.outlier_samples, 1u);
  EXPECT_EQ(r.report.duplicate_samples, 1u);
  EXPECT_EQ(r.report.missing_samples, 1u);

  opt.outlier_k = 20.0;
  r = clean_strokes(in, opt);
  EXPECT_EQ(r.report.outlier_samples, 0u);

  opt.outlier_k = 5.0;
  opt.outlier_channels[static_cast<size_t>(Channel::pr)] = false;
  r = clean_strokes(in, opt);
  EXPECT_EQ(r.report.outlier_samples, 0u);

  CleaningOptions off;
  off.drop_missing = off.drop_duplicates = off.drop_outliers = false;
  r = clean_strokes(in, off);
  EXPECT_EQ(r.report.samples_out, 40u);
  EXPECT_EQ(r.report.missing_samples + r.report.duplicate_samples + r.report.outlier_samples, 0u);
  EXPECT_EQ(r.strokes[0].samples.size(), 40u);
}

}  // namespace
}  // namespace hydrocast
