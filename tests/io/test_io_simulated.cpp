// SPDX-License-Identifier: GPL-3.0-or-later
// io::SimulatedSource, the app's built-in rig: the operator's command frames
// reach the twin (its inputs, then its spools), before start() too; the
// sequence numbers run on without a gap while plugged; a cable pull loses
// frames and the link, and plugging back counts exactly the frames lost, by
// the sequence numbers the twin kept stamping; ESTOP holds the safe state
// until CLEAR; the twin keeps its time across stop() and start().
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <cmath>
#include <vector>

#include "../support/core_app.hpp"
#include "io/simulated_source.hpp"
#include "rig/rig_model.hpp"

using namespace hydrocast;
using namespace hydrocast::io;
using hydrocast::test::wait_for;

namespace {

struct Taken {
  std::vector<Sample> samples;
  std::vector<std::pair<LinkState, QString>> states;
  LinkStats stats;
  explicit Taken(Source& s) {
    QObject::connect(&s, &Source::samplesReady, [this](const SampleBatch& b) {
      samples.insert(samples.end(), b.samples.begin(), b.samples.end());
    });
    QObject::connect(&s, &Source::stateChanged,
                     [this](LinkState st, const QString& d) { states.emplace_back(st, d); });
    QObject::connect(&s, &Source::statsUpdated, [this](const LinkStats& st) { stats = st; });
  }
};

/// Stops the source and delivers what its worker emitted up to its end (queued to this thread).
void stop(Source& s) {
  s.stop();
  QCoreApplication::sendPostedEvents();
}

SimulatedOptions fast() {
  SimulatedOptions o;
  o.speed = 20.0;
  o.load_pa = 3e6;
  o.temp_c = 30.0;
  return o;
}

}  // namespace

TEST(Simulated, StartsWithItsSettingsAndStreamsWithoutAGap) {
  hydrocast::test::core_app();
  SimulatedSource src(fast());
  const rig::Setpoints sp = src.setpoints();
  EXPECT_EQ(sp.relief25, 3e6);
  EXPECT_EQ(sp.heater_set, 30.0);
  EXPECT_TRUE(sp.heater_on);
  EXPECT_EQ(sp.valve7, 0);
  Taken got(src);
  src.start();
  ASSERT_TRUE(wait_for([&] { return got.samples.size() >= 400; }, 10000));
  stop(src);
  ASSERT_FALSE(got.states.empty());
  EXPECT_EQ(got.states.front().first, LinkState::streaming);
  EXPECT_EQ(got.states.back().first, LinkState::closed);
  for (std::size_t i = 1; i < got.samples.size(); ++i) {
    ASSERT_EQ(got.samples[i].seq, got.samples[i - 1].seq + 1) << i;
    EXPECT_NEAR(got.samples[i].t - got.samples[i - 1].t, 0.01, 1e-9);  // 100 Hz
    EXPECT_EQ(got.samples[i].epoch, 1u);
  }
  EXPECT_EQ(got.stats.frames, got.samples.size());
  EXPECT_EQ(got.stats.gaps, 0u);
  // the twin's own time: one sample period per frame, and the last frame is the twin's last step
  EXPECT_NEAR(src.snapshot().time, got.samples.back().t, 1e-9);
}

TEST(Simulated, CommandFramesReachTheTwinAlsoBeforeStart) {
  hydrocast::test::core_app();
  SimulatedSource src(fast());
  src.send(daq::SetDirectionalValve{0, 17, daq::ValvePosition::extend});  // before start
  src.send(daq::SetRelief25{0, 4500});
  EXPECT_EQ(src.snapshot().inputs.valve17, 1);
  EXPECT_EQ(src.setpoints().relief25, 4.5e6);
  EXPECT_EQ(src.snapshot().inputs.relief25_set, 4.5e6);
  src.start();
  ASSERT_TRUE(wait_for([&] { return src.snapshot().state[rig::kY17] > 0.5; }, 5000));
  // ESTOP: valves centred and heater off, held until CLEAR
  src.send(daq::EmergencyStop{});
  EXPECT_EQ(src.snapshot().inputs.valve17, 0);
  EXPECT_FALSE(src.snapshot().inputs.heater_on);
  src.send(daq::SetHeater{0, true});
  EXPECT_FALSE(src.snapshot().inputs.heater_on);
  src.send(daq::ClearSafeState{});
  src.send(daq::SetHeater{0, true});
  EXPECT_TRUE(src.snapshot().inputs.heater_on);
  ASSERT_TRUE(wait_for([&] { return std::abs(src.snapshot().state[rig::kY17]) < 0.02; }, 5000));
  stop(src);
}

TEST(Simulated, ACablePullLosesTheFramesItsSequenceNumbersCount) {
  hydrocast::test::core_app();
  SimulatedSource src(fast());
  Taken got(src);
  src.start();
  ASSERT_TRUE(wait_for([&] { return got.samples.size() >= 100; }, 10000));
  src.set_cable_plugged(false, QStringLiteral("pulled by the test"));
  ASSERT_TRUE(wait_for([&] { return got.states.back().first == LinkState::lost; }, 5000));
  EXPECT_EQ(got.states.back().second, QStringLiteral("pulled by the test"));
  const std::size_t before = got.samples.size();
  const double t_pulled = src.snapshot().time;
  ASSERT_TRUE(wait_for([&] { return src.snapshot().time > t_pulled + 2.0; }, 10000));  // the rig runs on
  EXPECT_EQ(got.samples.size(), before);
  src.set_cable_plugged(true);
  ASSERT_TRUE(wait_for([&] { return got.samples.size() >= before + 100; }, 10000));
  stop(src);
  EXPECT_EQ(got.states[got.states.size() - 2].first, LinkState::streaming);
  const uint32_t lost = got.samples[before].seq - got.samples[before - 1].seq - 1;
  EXPECT_GE(lost, 200u);  // at least the 2 s of device time at 100 Hz waited for above
  EXPECT_EQ(got.stats.gaps, 1u);
  EXPECT_EQ(got.stats.missing, lost);
  EXPECT_EQ(got.stats.reconnects, 1u);
  EXPECT_EQ(got.stats.frames, got.samples.size());
}

TEST(Simulated, TheTwinKeepsItsStateAcrossStopAndStart) {
  hydrocast::test::core_app();
  SimulatedSource src(fast());
  Taken got(src);
  src.start();
  ASSERT_TRUE(wait_for([&] { return got.samples.size() >= 50; }, 10000));
  stop(src);
  const std::size_t first = got.samples.size();
  src.start();
  ASSERT_TRUE(wait_for([&] { return got.samples.size() >= first + 50; }, 10000));
  stop(src);
  EXPECT_EQ(got.samples[first].seq, got.samples[first - 1].seq + 1);
  EXPECT_NEAR(got.samples[first].t - got.samples[first - 1].t, 0.01, 1e-9);
}
