// SPDX-License-Identifier: GPL-3.0-or-later
// io::ReplaySource against a campaign written here: every sample once and in
// device-time order within its epoch, as fast as possible and in real time;
// on the continuous clock (the desktop app's replay) the spacing of the file
// kept, the gaps between strokes and epochs closed, the sequence run on,
// and the file looped; an unreadable file fails with one error naming it.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <functional>
#include <vector>

#include "../support/core_app.hpp"
#include "data/campaign_store.hpp"
#include "io/replay_source.hpp"

using namespace hydrocast;
using namespace hydrocast::io;

namespace {

QCoreApplication& app() { return hydrocast::test::core_app(); }

using hydrocast::test::wait_for;

Sample sample(double t, uint32_t epoch, double x) {
  Sample s;
  s.t = t;
  s.epoch = epoch;
  s.measured.x = x;
  return s;
}

/// Two strokes of 50 samples at 100 Hz (t 10.00.., 20.00..) in epoch 1 and 30 samples of continuous
/// acquisition in epoch 2 from t 0.5; x is the sample's index in device order.
std::filesystem::path write_campaign(const QTemporaryDir& dir) {
  const auto path = std::filesystem::path(dir.path().toStdString()) / "replay.hcdb";
  CampaignStore st = CampaignStore::create(path);
  Condition c;
  c.index = 0;
  c.load_pa = 2e6;
  c.flow_m3s = 1e-4;
  c.temp_c = 30;
  int k = 0;
  for (double t0 : {10.0, 20.0}) {
    const int64_t id = st.begin_stroke(c, t0);
    std::vector<Sample> s;
    for (int i = 0; i < 50; ++i) s.push_back(sample(t0 + 0.01 * i, 1, k++));
    st.append_samples(id, s);
    st.finish_stroke(id, StrokeStatus::complete);
  }
  std::vector<Sample> rest;
  for (int i = 0; i < 30; ++i) rest.push_back(sample(0.5 + 0.01 * i, 2, k++));
  st.append_samples(std::nullopt, rest);
  return path;
}

struct Taken {
  std::vector<Sample> samples;
  std::vector<LinkState> states;
  std::vector<QString> errors;
  explicit Taken(Source& s) {
    QObject::connect(&s, &Source::samplesReady, [this](const SampleBatch& b) {
      samples.insert(samples.end(), b.samples.begin(), b.samples.end());
    });
    QObject::connect(&s, &Source::stateChanged,
                     [this](LinkState st, const QString&) { states.push_back(st); });
    QObject::connect(&s, &Source::errorOccurred, [this](const QString& e) { errors.push_back(e); });
  }
};

}  // namespace

TEST(Replay, EverySampleOnceInDeviceOrderAsFastAsPossible) {
  app();
  QTemporaryDir dir;
  ReplayOptions o;
  o.speed = 0;
  ReplaySource src(write_campaign(dir), o);
  Taken got(src);
  src.start();
  ASSERT_TRUE(wait_for([&] { return !got.states.empty() && got.states.back() == LinkState::closed; }, 10000));
  src.stop();
  ASSERT_EQ(got.samples.size(), 130u);
  // epoch 1 (both strokes, in time order), then epoch 2
  for (std::size_t i = 0; i < got.samples.size(); ++i)
    EXPECT_EQ(got.samples[i].measured.x, static_cast<double>(i));
  EXPECT_EQ(got.samples[99].epoch, 1u);
  EXPECT_EQ(got.samples[100].epoch, 2u);
  EXPECT_EQ(got.states.front(), LinkState::streaming);
  EXPECT_TRUE(got.errors.empty());
}

TEST(Replay, RealTimeKeepsThePace) {
  app();
  QTemporaryDir dir;
  ReplayOptions o;
  o.speed = 1.0;
  ReplaySource src(write_campaign(dir), o);
  Taken got(src);
  QElapsedTimer wall;
  wall.start();
  src.start();
  // the first stroke's 50 samples span 0.49 s: not all of them at once
  ASSERT_TRUE(wait_for([&] { return !got.samples.empty(); }, 5000));
  EXPECT_LT(got.samples.size(), 50u);
  ASSERT_TRUE(wait_for([&] { return got.samples.size() >= 50; }, 5000));
  EXPECT_GE(wall.elapsed(), 400);
  src.stop();
}

TEST(Replay, ContinuousClockClosesTheGapsAndLoops) {
  app();
  QTemporaryDir dir;
  ReplayOptions o;
  o.speed = 0;
  o.loop = true;
  o.continuous_clock = true;
  ReplaySource src(write_campaign(dir), o);
  Taken got(src);
  src.start();
  ASSERT_TRUE(wait_for([&] { return got.samples.size() >= 300; }, 10000));
  src.stop();
  for (std::size_t i = 1; i < 300; ++i) {
    const Sample& a = got.samples[i - 1];
    const Sample& b = got.samples[i];
    EXPECT_EQ(b.measured.x, static_cast<double>(i % 130)) << i;  // looped in device order
    EXPECT_EQ(b.seq, a.seq + 1) << i;                            // one run of sequence numbers
    EXPECT_EQ(b.epoch, 1u);
    // the file's 10 ms spacing kept; the jumps (stroke to stroke, epoch to epoch, end to start) closed
    EXPECT_NEAR(b.t - a.t, 0.01, 1e-9) << i;
  }
}

TEST(Replay, AnUnreadableFileFailsWithOneErrorNamingIt) {
  app();
  QTemporaryDir dir;
  const auto missing = std::filesystem::path(dir.path().toStdString()) / "no-such.hcdb";
  ReplaySource src(missing);
  Taken got(src);
  src.start();
  ASSERT_TRUE(wait_for([&] { return !got.errors.empty(); }, 5000));
  EXPECT_EQ(got.errors.size(), 1u);
  EXPECT_NE(got.errors[0].indexOf(QStringLiteral("no-such.hcdb")), -1) << got.errors[0].toStdString();
  ASSERT_FALSE(got.states.empty());
  EXPECT_EQ(got.states.back(), LinkState::failed);
  src.stop();
}
