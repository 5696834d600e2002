// SPDX-License-Identifier: GPL-3.0-or-later
// core/io without a link: stroke detection, calibration, the set points as
// commands, and the acquisition session driven by a MockTransport into a real
// campaign store.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <filesystem>

#include "../support/source_dir.hpp"
#include "data/campaign_store.hpp"
#include "data/stroke_detector.hpp"
#include "io/acquisition_session.hpp"
#include "io/calibration.hpp"
#include "io/mock_transport.hpp"
#include "io/setpoint_commands.hpp"
#include "rig/campaign_runner.hpp"
#include "rig/protocol.hpp"
#include "rig/simulated_rig.hpp"

using namespace hydrocast;
using namespace hydrocast::io;

namespace {

// rest 1 s, extend at 10 mm/s for 2 s, rest 1 s; 1 kHz
std::vector<Sample> stroke_profile(uint32_t epoch, uint32_t seq0, double t0) {
  std::vector<Sample> v;
  for (int i = 0; i < 4000; ++i) {
    Sample s;
    s.t = t0 + i * 1e-3;
    s.epoch = epoch;
    s.seq = seq0 + static_cast<uint32_t>(i);
    const double tt = i * 1e-3;
    s.measured.x = tt < 1.0 ? 0.0 : tt < 3.0 ? (tt - 1.0) * 0.010 : 0.020;
    s.measured.pn = 1e6;
    v.push_back(s);
  }
  return v;
}

std::string fresh(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / (name + std::to_string(::getpid()) + ".hcdb");
  std::filesystem::remove(p);
  return p.string();
}

/// The Qt core application of a session test (one per test).
struct CoreApp {
  int argc = 1;
  char name[2] = "t";
  char* argv[2] = {name, nullptr};
  QCoreApplication app{argc, argv};
};

/// A fresh store at `path`, a mock source and an acquisition session on them, the source started.
struct SessionRig {
  explicit SessionRig(const std::string& path)
      : store(CampaignStore::create(path)), session(store, mock, 100000) {
    mock.start();
  }
  CampaignStore store;
  MockTransport mock;
  AcquisitionSession session;
};

}  // namespace

TEST(ArrivalLatency, ExcessOverTheFastestArrivalPerEpoch) {
  ArrivalLatency l;
  EXPECT_EQ(l.take_mean_ms(), 0.0);
  // offsets 10, 12, 11 ms: the excess over the smallest seen so far is 0, 2, 1 ms
  l.add(1.010, 1.000, 1);
  l.add(1.022, 1.010, 1);
  l.add(1.031, 1.020, 1);
  EXPECT_NEAR(l.take_mean_ms(), 1.0, 1e-9);
  EXPECT_EQ(l.take_mean_ms(), 0.0);  // taken
  // a faster arrival becomes the new reference
  l.add(2.005, 2.000, 1);
  l.add(2.016, 2.010, 1);
  EXPECT_NEAR(l.take_mean_ms(), 0.5, 1e-9);
  // a new epoch (device reset, new clock) starts from its own first offset
  l.add(0.500, 0.010, 2);
  l.add(0.511, 0.020, 2);
  EXPECT_NEAR(l.take_mean_ms(), 0.5, 1e-9);
}

TEST(StrokeDetector, FindsStartAndStopOfAnExtension) {
  StrokeDetector d;
  int started = -1, finished = -1;
  const auto v = stroke_profile(1, 0, 0.0);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto step = d.feed(v[i]);
    if (step == StrokeDetector::Step::started) started = static_cast<int>(i);
    if (step == StrokeDetector::Step::finished) finished = static_cast<int>(i);
  }
  // 0.2 mm at 10 mm/s: 20 ms after the start of motion at 1.000 s
  EXPECT_NEAR(started, 1021, 3);
  // stop at 3.000 s, plus 0.2 s slow, plus the 50 ms speed window
  EXPECT_NEAR(finished, 3200, 60);
}

TEST(StrokeDetector, NeedsStillnessBeforeAStroke) {
  StrokeDetector d;
  int starts = 0;
  // moving from the first sample (a link came back mid-stroke)
  for (int i = 0; i < 1000; ++i) {
    Sample s;
    s.t = i * 1e-3;
    s.measured.x = 0.1 + i * 1e-5;
    starts += d.feed(s) == StrokeDetector::Step::started;
  }
  EXPECT_EQ(starts, 0);
}

TEST(Calibration, ZeroSpanTareAnd4to20mA) {
  Calibration c;
  c.channel[0] = {1000.0, 2.0};
  Sample s;
  s.measured.pn = 3000.0;
  s.measured.pr = 5.0;
  c.apply(s);
  EXPECT_DOUBLE_EQ(s.measured.pn, 4000.0);
  EXPECT_DOUBLE_EQ(s.measured.pr, 5.0);
  Reading rest;
  rest.pn = 1500.0;
  rest.pr = 7.0;
  c.tare(rest);
  Sample r;
  r.measured = rest;
  c.apply(r);
  EXPECT_DOUBLE_EQ(r.measured.pn, 0.0);
  EXPECT_DOUBLE_EQ(r.measured.pr, 0.0);
  const auto ma = ChannelCalibration::from_4_20mA(0.0, 25e6);
  EXPECT_NEAR((4.0 - ma.zero) * ma.span, 0.0, 1e-6);
  EXPECT_NEAR((20.0 - ma.zero) * ma.span, 25e6, 1e-6);
  EXPECT_NEAR((12.0 - ma.zero) * ma.span, 12.5e6, 1e-6);
  const Calibration back = Calibration::parse(c.to_json());
  EXPECT_EQ(back.channel[0], c.channel[0]);
  EXPECT_DOUBLE_EQ(back.pn_tare, c.pn_tare);
  EXPECT_THROW(Calibration::parse("{}"), std::invalid_argument);
}

TEST(AcquisitionSession, StoresEverySampleAndMarksALinkLossAborted) {
  CoreApp qt;
  const std::string path = fresh("session");
  {
    SessionRig setup(path);
    MockTransport& mock = setup.mock;
    AcquisitionSession& session = setup.session;
    const auto a = stroke_profile(1, 0, 0.0);
    mock.push(a);  // one complete stroke
    auto b = stroke_profile(1, 4000, 4.0);
    b.resize(2000);  // cut mid-stroke
    mock.push(b);
    mock.set_state(LinkState::lost, "test pull");
    auto c = stroke_profile(1, 7000, 7.0);  // after the reconnect: a full stroke again
    mock.set_state(LinkState::streaming, "back");
    mock.push(c);
    session.finish();
    EXPECT_EQ(session.counts().received, 10000u);
    EXPECT_EQ(session.counts().stored, 10000u);
  }
  const CampaignStore store = CampaignStore::open(path);
  EXPECT_EQ(store.sample_count(), 10000);
  const auto strokes = store.strokes(true);
  ASSERT_EQ(strokes.size(), 3u);
  EXPECT_EQ(strokes[0].status, StrokeStatus::complete);
  EXPECT_EQ(strokes[1].status, StrokeStatus::aborted);
  EXPECT_NE(strokes[1].reason.find("link lost"), std::string::npos);
  EXPECT_EQ(strokes[2].status, StrokeStatus::complete);
  // the cut stroke holds samples only from before the loss
  for (const auto& s : strokes[1].samples) EXPECT_LT(s.seq, 6000u);
  std::set<uint32_t> seqs;
  for (const auto& s : store.unassigned_samples()) seqs.insert(s.seq);
  for (const auto& st : strokes)
    for (const auto& s : st.samples) seqs.insert(s.seq);
  EXPECT_EQ(seqs.size(), 10000u);
  std::filesystem::remove(path);
}

TEST(AcquisitionSession, CompleteStrokesGetTheirPhasesFromCommandsOrMotion) {
  CoreApp qt;
  const std::string path = fresh("phases");
  {
    SessionRig setup(path);
    MockTransport& mock = setup.mock;
    AcquisitionSession& session = setup.session;
    // stroke 1 with its commands: extend at 0.9 s (before the motion at 1 s), centre at 2.9 s
    auto a = stroke_profile(1, 0, 0.0);
    mock.push({a.begin(), a.begin() + 901});
    session.note_command(daq::SetDirectionalValve{0, 7, daq::ValvePosition::extend});
    mock.push({a.begin() + 901, a.begin() + 2901});
    session.note_command(daq::SetDirectionalValve{0, 17, daq::ValvePosition::centre});  // another valve
    session.note_command(daq::SetDirectionalValve{0, 7, daq::ValvePosition::centre});
    mock.push({a.begin() + 2901, a.end()});
    // stroke 2 without any command: marks from the motion alone
    mock.push(stroke_profile(1, 4000, 4.0));
    session.finish();
  }
  CampaignStore store = CampaignStore::open(path);
  const auto strokes = store.strokes(true);
  ASSERT_EQ(strokes.size(), 2u);
  auto phase_at = [](const Stroke& s, double t) {
    for (const auto& x : s.samples)
      if (x.t >= t - 1e-9) return x.phase;
    return Phase::unknown;
  };
  for (int k = 0; k < 2; ++k) {
    const Stroke& s = strokes[static_cast<std::size_t>(k)];
    const double t0 = 4.0 * k;
    ASSERT_EQ(s.status, StrokeStatus::complete);
    EXPECT_EQ(s.samples.front().phase, Phase::startup) << k;  // the LS speed still sees the rest
    EXPECT_EQ(phase_at(s, t0 + 2.0), Phase::steady) << k;
    EXPECT_EQ(phase_at(s, t0 + 3.1), Phase::stopping) << k;
  }
  // with the close command noted, stopping starts at it; from the motion, where the speed drops
  EXPECT_EQ(phase_at(strokes[0], 2.95), Phase::stopping);
  EXPECT_EQ(phase_at(strokes[1], 6.95), Phase::steady);
  // every stored sample of a complete stroke has a phase
  for (const auto& st : strokes)
    for (const auto& x : st.samples) EXPECT_NE(x.phase, Phase::unknown);
  // a sample that is not in the stroke is an error, not a silent no-op
  Sample stray = strokes[0].samples.front();
  stray.seq = 999999;
  EXPECT_THROW(store.set_phases(strokes[0].id, std::vector<Sample>{stray}), StoreError);
  std::filesystem::remove(path);
}

TEST(StrokeDetector, RunnerWizardAndAcquisitionCutTheSameStroke) {
  // one whole stroke of the twin, recorded by the protocol runner with 0.5 s
  // of rest before its extend command; the wizard's path (every sample fed,
  // expect_motion at the command) and the acquisition (armed by stillness,
  // through a mock source) cut the same samples from that recording
  rig::Protocol p = rig::load_protocol_file(hctest::source_dir() + "/resources/protocols/disturbed.json");
  ASSERT_TRUE(p.whole_stroke);
  p.pre_command = 0.5;
  rig::SimulatedRig twin(rig::default_rig(), 11, 30.0, 4e6);
  Condition c;
  c.load_pa = 4e6;
  c.flow_m3s = 5.0e-3 / 60.0;
  c.temp_c = 30.0;
  const rig::RecordedStroke r = rig::run_stroke(twin, c, p);
  ASSERT_EQ(r.stroke.status, StrokeStatus::complete) << r.stroke.reason;
  const std::vector<Sample>& rec = r.stroke.samples;
  const std::size_t n_pre = static_cast<std::size_t>(std::lround(p.pre_command * p.sample_rate));
  ASSERT_GT(rec.size(), n_pre + 100);

  StrokeDetector wizard;  // fed from the rest on, as the wizard feeds every sample
  std::size_t start = 0, stop = 0;
  for (std::size_t i = 0; i < rec.size(); ++i) {
    if (i == n_pre) wizard.expect_motion();
    const auto step = wizard.feed(rec[i]);
    if (step == StrokeDetector::Step::started && start == 0) start = i;
    if (step == StrokeDetector::Step::finished) stop = i;
  }
  ASSERT_GT(start, n_pre);
  EXPECT_EQ(stop, rec.size() - 1);  // the runner's recording ends at the detector's stop

  CoreApp qt;
  const std::string path = fresh("same-strokes");
  {
    SessionRig setup(path);
    MockTransport& mock = setup.mock;
    AcquisitionSession& session = setup.session;
    std::vector<Sample> numbered = rec;
    for (std::size_t i = 0; i < numbered.size(); ++i) numbered[i].seq = static_cast<uint32_t>(i);
    mock.push(numbered);
    session.finish();
  }
  const CampaignStore store = CampaignStore::open(path);
  const auto strokes = store.strokes(true);
  ASSERT_EQ(strokes.size(), 1u);
  EXPECT_EQ(strokes[0].status, StrokeStatus::complete);
  ASSERT_FALSE(strokes[0].samples.empty());
  EXPECT_EQ(strokes[0].samples.front().t, rec[start].t);
  EXPECT_EQ(strokes[0].samples.back().t, rec[stop].t);
  EXPECT_EQ(strokes[0].samples.size(), stop - start + 1);
  std::filesystem::remove(path);
}

namespace {

rig::Setpoints applied(const std::vector<daq::Frame>& frames, rig::Setpoints sp = {}) {
  for (const daq::Frame& f : frames) EXPECT_TRUE(apply_command(f, sp));
  return sp;
}

template <class T>
int count_of(const std::vector<daq::Frame>& frames) {
  return static_cast<int>(std::count_if(frames.begin(), frames.end(),
                                        [](const daq::Frame& f) { return std::holds_alternative<T>(f); }));
}

}  // namespace

// The commands and the device's side of them are inverses, to the wire's
// resolution (kPa, mL/min, 0.01 degC); only what changed on the wire is sent
// again.
TEST(SetpointCommands, RoundTripThroughTheDevicesSide) {
  rig::Setpoints s;
  s.valve7 = 1;
  s.valve17 = -1;
  s.relief25 = 6.4321e6;
  s.relief23 = 15.0004e6;
  s.throttle9 = 12.3456e-3 / 60.0;  // 12.3456 L/min
  s.valve8 = 3.0 / 60000.0;
  s.line_a_shut = true;
  s.heater_on = false;
  s.heater_set = 41.237;
  SetpointCommands c;
  const auto first = c.frames(s);
  EXPECT_EQ(first.size(), 9u);  // every set point, valves 7 and 17 once each
  const rig::Setpoints back = applied(first);
  EXPECT_EQ(back.valve7, 1);
  EXPECT_EQ(back.valve17, -1);
  EXPECT_EQ(back.relief25, 6432e3);
  EXPECT_EQ(back.relief23, 15000e3);
  EXPECT_NEAR(back.throttle9, 12.346e-3 / 60.0, 1e-15);
  EXPECT_NEAR(back.valve8, 3.0 / 60000.0, 1e-15);
  EXPECT_TRUE(back.line_a_shut);
  EXPECT_FALSE(back.heater_on);
  EXPECT_DOUBLE_EQ(back.heater_set, 41.24);
  // The same again, or a change below the wire's resolution: nothing.
  EXPECT_TRUE(c.frames(s).empty());
  rig::Setpoints t = s;
  t.relief25 += 300.0;  // 6432.4 kPa: 6432 on the wire
  EXPECT_TRUE(c.frames(t).empty());
  t.relief25 += 300.0;  // 6432.7 kPa: 6433
  const auto one = c.frames(t);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(std::get<daq::SetRelief25>(one[0]).kpa, 6433);
  // Throttle 9 fully open fits the 16-bit register of the Modbus map.
  t.throttle9 = 1.0;
  const auto open = c.frames(t);
  ASSERT_EQ(open.size(), 1u);
  EXPECT_EQ(std::get<daq::SetThrottle9>(open[0]).ml_min, wire_ml_min(rig::kThrottleOpen));
  EXPECT_EQ(wire_ml_min(rig::kThrottleOpen), 60000);
  // After reset() every set point again; frames that are not set points are not applied.
  c.reset();
  EXPECT_EQ(c.frames(t).size(), 9u);
  rig::Setpoints untouched = s;
  EXPECT_FALSE(apply_command(daq::Heartbeat{}, untouched));
  EXPECT_FALSE(apply_command(daq::SetDirectionalValve{0, 9, daq::ValvePosition::extend}, untouched));
  EXPECT_EQ(untouched, s);
}

TEST(SetpointCommands, OptionalCommandsAndTheOrderOfValves) {
  rig::Setpoints s;
  s.relief25 = 5e6;
  // on_change: the system pressure and the shut-off valve only once changed.
  SetpointCommands gui(SetpointCommands::Optional::on_change), port;
  const auto g0 = gui.frames(s), p0 = port.frames(s);
  EXPECT_EQ(count_of<daq::SetRelief23>(g0) + count_of<daq::SetShutoff26>(g0), 0);
  EXPECT_EQ(count_of<daq::SetRelief23>(p0) + count_of<daq::SetShutoff26>(p0), 2);
  EXPECT_EQ(g0.size() + 2, p0.size());
  s.relief23 = 12e6;
  EXPECT_EQ(count_of<daq::SetRelief23>(gui.frames(s)), 1);
  // A valve that opens goes after the other settings; one that centres, before.
  s.valve7 = 1;
  s.relief25 = 7e6;
  const auto start = gui.frames(s);
  ASSERT_EQ(start.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<daq::SetRelief25>(start[0]));
  EXPECT_TRUE(std::holds_alternative<daq::SetDirectionalValve>(start[1]));
  s.valve7 = 0;
  s.relief25 = 3e6;
  const auto stop = gui.frames(s);
  ASSERT_EQ(stop.size(), 2u);
  EXPECT_EQ(std::get<daq::SetDirectionalValve>(stop[0]).position, daq::ValvePosition::centre);
  EXPECT_TRUE(std::holds_alternative<daq::SetRelief25>(stop[1]));
  // The device's safe state: valves centred and heater off as it holds them,
  // so the operator's next settings send them again.
  s.valve7 = 1;
  gui.frames(s);
  gui.device_safe();
  EXPECT_EQ(gui.last().valve7, 0);
  EXPECT_FALSE(gui.last().heater_on);
  const auto resume = gui.frames(s);
  EXPECT_EQ(count_of<daq::SetDirectionalValve>(resume), 1);
  EXPECT_EQ(count_of<daq::SetHeater>(resume), 1);
}
