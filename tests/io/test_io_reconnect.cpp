// SPDX-License-Identifier: GPL-3.0-or-later
// The one reconnect state machine (io::LinkLifecycle) driven by a mock
// transport on a fake clock: unplug, replug, device reset, no answer; the
// expected sequences of actions and reported states are written out here,
// not taken from the machine. Then the same machine on its QTimers, and the
// last working link remembered through QSettings.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "../support/core_app.hpp"
#include "io/link.hpp"
#include "io/link_lifecycle.hpp"
#include "io/mock_transport.hpp"

using namespace hydrocast;
using namespace hydrocast::io;

namespace {

QCoreApplication& app() { return hydrocast::test::core_app(); }

/// Virtual milliseconds: the lifecycle's two timers and the mock device's own delays, fired in time order
/// by advance().
class FakeClock : public LinkClock {
 public:
  void start(LinkTimer t, int ms) override { due_[t] = now + ms; }
  void stop(LinkTimer t) override { due_.erase(t); }
  void after(int ms, std::function<void()> f) { later_.push_back({now + ms, std::move(f)}); }

  /// Moves the time on by `ms`, firing what falls due on the way one at a time, in time order (at the
  /// same time the device's doings before the lifecycle's timers).
  void advance(int64_t ms) {
    const int64_t end = now + ms;
    for (;;) {
      int64_t next = end + 1;
      for (const auto& [t, at] : due_) next = std::min(next, at);
      for (const auto& l : later_) next = std::min(next, l.at);
      if (next > end) break;
      now = next;
      const auto l = std::find_if(later_.begin(), later_.end(), [&](const Later& x) { return x.at == now; });
      if (l != later_.end()) {
        const std::function<void()> f = std::move(l->f);
        later_.erase(l);
        f();
        continue;
      }
      for (LinkTimer t : {LinkTimer::identify, LinkTimer::reopen}) {
        const auto it = due_.find(t);
        if (it == due_.end() || it->second != now) continue;
        due_.erase(it);
        life->timeout(t);
        break;
      }
    }
    now = end;
  }

  int64_t now = 0;
  LinkLifecycle* life = nullptr;

 private:
  struct Later {
    int64_t at;
    std::function<void()> f;
  };
  std::map<LinkTimer, int64_t> due_;
  std::vector<Later> later_;
};

/// A device on a port that the test unplugs and plugs back, resets, or silences. Each call of the lifecycle
/// is written to `log` as the owner of a real link would perform it.
class MockPort : public LinkActions {
 public:
  /// The mock device answers an identify after this long.
  static constexpr int kAnswerMs = 5;

  explicit MockPort(std::function<void(int, std::function<void()>)> after) : after_(std::move(after)) {}

  void open_link() override {
    log.push_back("open");
    open_times.push_back(now());
    if (!plugged) {
      life->open_failed("No such file or directory");
      return;
    }
    open = true;
    life->opened();
  }
  void close_link() override {
    log.push_back("close");
    open = false;
  }
  void identify_link() override {
    log.push_back("identify");
    const int generation = ++generation_;
    after_(kAnswerMs, [this, generation] {
      if (open && answers && generation == generation_) life->identified();
    });
  }
  QString no_answer_text() const override { return QStringLiteral("mock does not answer"); }
  void report_state(LinkState s, const QString& detail) override {
    log.push_back(std::string("state ") + to_string(s) + ": " + detail.toStdString());
  }
  void report_error(const QString& message) override {
    log.push_back("error " + message.toStdString());
    ++errors;
  }
  void report_event(const QString& message) override { log.push_back("event " + message.toStdString()); }

  /// The cable is pulled: an open port reports a resource error, as QSerialPort does.
  void unplug() {
    plugged = false;
    if (open) {
      open = false;
      life->lost("device unplugged");
    }
  }
  /// The log since the last call.
  std::vector<std::string> take() { return std::exchange(log, {}); }

  bool plugged = true, answers = true, open = false;
  int errors = 0;
  std::vector<std::string> log;
  std::vector<int64_t> open_times;
  std::function<int64_t()> now;
  LinkLifecycle* life = nullptr;

 private:
  std::function<void(int, std::function<void()>)> after_;
  int generation_ = 0;
};

constexpr int kReopenMs = 200, kIdentifyMs = 1500;

/// A lifecycle for the mock port on the fake clock.
struct Rig {
  Rig() : port([this](int ms, std::function<void()> f) { clock->after(ms, std::move(f)); }) {
    auto c = std::make_unique<FakeClock>();
    clock = c.get();
    life = std::make_unique<LinkLifecycle>(
        port, LinkLifecycleOptions{"mock", "/dev/mock0", kReopenMs, kIdentifyMs}, std::move(c));
    clock->life = life.get();
    port.life = life.get();
    port.now = [this] { return clock->now; };
  }
  /// Started and up: the first answer came.
  void bring_up() {
    life->start();
    clock->advance(MockPort::kAnswerMs);
    ASSERT_EQ(life->phase(), LinkPhase::up);
    port.take();
  }

  MockPort port;
  FakeClock* clock = nullptr;
  std::unique_ptr<LinkLifecycle> life;
};

using Log = std::vector<std::string>;

}  // namespace

// ---- the state machine on a fake clock ---------------------------------------------------------

TEST(LinkLifecycle, OpensIdentifiesAndComesUp) {
  Rig r;
  EXPECT_EQ(r.life->phase(), LinkPhase::closed);
  r.life->start();
  EXPECT_EQ(r.life->phase(), LinkPhase::identifying);
  EXPECT_EQ(r.port.take(), (Log{"open", "state identifying: mock", "identify"}));
  r.clock->advance(MockPort::kAnswerMs);
  EXPECT_EQ(r.life->phase(), LinkPhase::up);
  EXPECT_EQ(r.port.take(), (Log{"state streaming: mock"}));
  EXPECT_TRUE(r.life->ever_up());
  EXPECT_EQ(r.life->reconnects(), 0u);
  r.life->identified();  // every later valid frame says so again: nothing happens
  EXPECT_TRUE(r.port.take().empty());
}

TEST(LinkLifecycle, UnplugAndReplugReconnectsWithOneError) {
  Rig r;
  r.bring_up();
  r.clock->advance(1000 - MockPort::kAnswerMs);  // streaming until t = 1000 ms
  r.port.unplug();
  EXPECT_EQ(r.life->phase(), LinkPhase::waiting);
  EXPECT_EQ(r.port.take(),
            (Log{"close", "error link to mock lost: device unplugged",
                 "event link to mock lost: device unplugged", "state lost: device unplugged"}));
  // unplugged for 1.05 s: a reopening every 200 ms, each one failing, none of them another error
  r.clock->advance(1050);
  Log retries;
  for (int i = 0; i < 5; ++i) {
    retries.push_back("open");
    retries.push_back("state lost: No such file or directory");
  }
  EXPECT_EQ(r.port.take(), retries);
  EXPECT_EQ(r.port.open_times, (std::vector<int64_t>{0, 1200, 1400, 1600, 1800, 2000}));
  EXPECT_EQ(r.life->phase(), LinkPhase::waiting);
  EXPECT_EQ(r.life->reconnects(), 0u);
  // plugged back at t = 2050: the next reopening (2200) opens, identifies, and the link is up again
  r.port.plugged = true;
  r.clock->advance(150);
  EXPECT_EQ(r.port.open_times.back(), 2200);
  EXPECT_EQ(r.life->phase(), LinkPhase::identifying);
  EXPECT_EQ(r.life->reconnects(), 0u) << "open is not back: the device has not answered yet";
  r.clock->advance(MockPort::kAnswerMs);
  EXPECT_EQ(r.port.take(), (Log{"open", "state identifying: mock", "identify", "event link to mock restored",
                                "state streaming: mock"}));
  EXPECT_EQ(r.life->phase(), LinkPhase::up);
  EXPECT_EQ(r.life->reconnects(), 1u);
  EXPECT_EQ(r.port.errors, 1) << "one error per disconnect";
  // and it stays up: no timer left running
  r.clock->advance(10000);
  EXPECT_TRUE(r.port.take().empty());
  EXPECT_EQ(r.port.open_times.size(), 7u);
}

TEST(LinkLifecycle, ASecondUnplugIsASecondDisconnect) {
  Rig r;
  r.bring_up();
  for (int i = 0; i < 2; ++i) {
    r.port.unplug();
    r.clock->advance(500);
    r.port.plugged = true;
    r.clock->advance(kReopenMs + MockPort::kAnswerMs);
    ASSERT_EQ(r.life->phase(), LinkPhase::up);
  }
  EXPECT_EQ(r.life->reconnects(), 2u);
  EXPECT_EQ(r.port.errors, 2);
}

TEST(LinkLifecycle, ADeviceResetIsCountedAndNotALoss) {
  Rig r;
  r.bring_up();
  r.life->device_reset("device reset: epoch 2");  // the owner saw a new epoch (or a RESET and a hello)
  EXPECT_EQ(r.port.take(), (Log{"event device reset: epoch 2"}));
  EXPECT_EQ(r.life->phase(), LinkPhase::up);
  EXPECT_EQ(r.life->resets(), 1u);
  r.clock->advance(5000);  // no identify timer, no reopening behind it
  EXPECT_TRUE(r.port.take().empty());
  EXPECT_EQ(r.port.open_times.size(), 1u);
  EXPECT_EQ(r.life->reconnects(), 0u);
  EXPECT_EQ(r.port.errors, 0);
}

TEST(LinkLifecycle, NoAnswerAtTheFirstOpeningGivesUp) {
  Rig r;
  r.port.answers = false;
  r.life->start();
  r.port.take();
  r.clock->advance(kIdentifyMs - 1);
  EXPECT_EQ(r.life->phase(), LinkPhase::identifying);
  EXPECT_TRUE(r.port.take().empty());
  r.clock->advance(1);
  EXPECT_EQ(r.port.take(),
            (Log{"close", "state failed: mock does not answer", "error mock does not answer"}));
  EXPECT_EQ(r.life->phase(), LinkPhase::failed);
  r.clock->advance(10000);
  EXPECT_EQ(r.port.open_times.size(), 1u) << "given up: not opened again";
  EXPECT_FALSE(r.life->ever_up());
}

TEST(LinkLifecycle, NoAnswerAfterTheLinkWasUpIsLostAndRetried) {
  Rig r;
  r.bring_up();
  // the device stops answering (a Modbus poll timed out four times in a row)
  r.port.answers = false;
  r.life->lost("no answer to 4 requests in a row");
  EXPECT_EQ(r.port.take(), (Log{"close", "error link to mock lost: no answer to 4 requests in a row",
                                "event link to mock lost: no answer to 4 requests in a row",
                                "state lost: no answer to 4 requests in a row"}));
  const int64_t lost_at = r.clock->now;
  // reopened after 200 ms; the port opens but nothing answers in 1.5 s: still lost, closed, retried
  r.clock->advance(kReopenMs + kIdentifyMs);
  EXPECT_EQ(r.port.take(), (Log{"open", "state identifying: mock", "identify", "close",
                                "state lost: no answer in 1500 ms after reconnecting"}));
  EXPECT_EQ(r.life->phase(), LinkPhase::waiting);
  r.clock->advance(kReopenMs + kIdentifyMs);
  EXPECT_EQ(r.port.open_times,
            (std::vector<int64_t>{0, lost_at + kReopenMs, lost_at + 2 * kReopenMs + kIdentifyMs}));
  r.port.take();
  // it answers again
  r.port.answers = true;
  r.clock->advance(kReopenMs + MockPort::kAnswerMs);
  EXPECT_EQ(r.port.take(), (Log{"open", "state identifying: mock", "identify", "event link to mock restored",
                                "state streaming: mock"}));
  EXPECT_EQ(r.life->reconnects(), 1u);
  EXPECT_EQ(r.port.errors, 1) << "one error for the whole disconnect";
}

TEST(LinkLifecycle, AFirstOpeningThatFailsGivesUp) {
  Rig r;
  r.port.plugged = false;
  r.life->start();
  EXPECT_EQ(r.port.take(), (Log{"open", "state failed: No such file or directory",
                                "error cannot open /dev/mock0: No such file or directory"}));
  r.clock->advance(10000);
  EXPECT_EQ(r.port.open_times.size(), 1u);
}

TEST(LinkLifecycle, ADeviceThatIsNotTheOneIsGivenUp) {
  Rig r;
  r.life->start();
  r.port.take();
  r.life->give_up("mock is not a HydroCast simulated rig");
  EXPECT_EQ(r.port.take(), (Log{"close", "state failed: mock is not a HydroCast simulated rig",
                                "error mock is not a HydroCast simulated rig"}));
  r.clock->advance(10000);
  EXPECT_TRUE(r.port.take().empty()) << "no identify timeout, no reopening after giving up";
}

TEST(LinkLifecycle, StopClosesAnOpenLinkAndEndsTheRetries) {
  Rig up;
  up.bring_up();
  up.life->stop();
  EXPECT_EQ(up.port.take(), (Log{"close", "state closed: "}));
  Rig waiting;
  waiting.bring_up();
  waiting.port.unplug();
  waiting.port.take();
  waiting.life->stop();
  EXPECT_EQ(waiting.port.take(), (Log{"state closed: "})) << "nothing open to close";
  waiting.port.plugged = true;
  waiting.clock->advance(10000);
  EXPECT_TRUE(waiting.port.take().empty());
  EXPECT_EQ(waiting.life->phase(), LinkPhase::stopped);
}

TEST(LinkLifecycle, EventsThatDoNotFitThePhaseAreIgnored) {
  Rig r;
  r.life->identified();
  r.life->lost("noise");
  r.life->opened();
  EXPECT_TRUE(r.port.take().empty());
  EXPECT_EQ(r.life->phase(), LinkPhase::closed);
  r.bring_up();
  r.life->opened();
  r.life->open_failed("late");
  r.life->timeout(LinkTimer::reopen);
  r.life->timeout(LinkTimer::identify);
  EXPECT_TRUE(r.port.take().empty());
  EXPECT_EQ(r.life->phase(), LinkPhase::up);
}

// ---- the same machine on its QTimers (as the serial and Modbus workers run it) ------------------

namespace {
using hydrocast::test::wait_for;
}  // namespace

TEST(LinkLifecycle, OnQTimersItReopensEveryIntervalUntilThePortIsBack) {
  app();
  QObject owner;
  QElapsedTimer wall;
  wall.start();
  MockPort port([&owner](int ms, std::function<void()> f) { QTimer::singleShot(ms, &owner, std::move(f)); });
  port.now = [&wall] { return wall.elapsed(); };
  constexpr int kReopen = 30;
  LinkLifecycle life(port, {"mock", {}, kReopen, 2000}, &owner);
  port.life = &life;
  life.start();
  ASSERT_TRUE(wait_for([&] { return life.up(); }, 5000));
  port.unplug();
  ASSERT_TRUE(wait_for([&] { return port.open_times.size() >= 5; }, 5000));
  // between two reopenings the interval (a coarse QTimer may fire 5 % early; the clock counts whole ms)
  for (std::size_t i = 2; i < port.open_times.size(); ++i)
    EXPECT_GE(port.open_times[i] - port.open_times[i - 1], kReopen - kReopen / 10 - 1) << "reopened too soon";
  port.plugged = true;
  ASSERT_TRUE(wait_for([&] { return life.up(); }, 5000));
  EXPECT_EQ(life.reconnects(), 1u);
  EXPECT_EQ(port.errors, 1);
  life.stop();
  const std::size_t opens = port.open_times.size();
  QCoreApplication::processEvents();
  EXPECT_EQ(port.open_times.size(), opens);
}

// ---- the last working link, remembered ----------------------------------------------------------

TEST(LastWorkingLink, EveryFieldRoundTripsThroughQSettings) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString file = dir.filePath("hydrocast.conf");
  LinkSettings s;  // every field away from its default
  s.wire = Wire::modbus_tcp;
  s.port = "/dev/ttyUSB3";
  s.baud = 57600;
  s.host = "192.168.7.20";
  s.tcp_port = 1502;
  s.unit = 17;
  s.map = "/home/rig/maps/module with spaces.json";
  s.profile = "/home/rig/profiles/arduino.json";
  s.poll_hz = 123.456789;
  s.rate_hz = 2500;
  s.calibration.channel[0] = {0.125, 1.0625};
  s.calibration.channel[4] = {-3.3e-4, 0.999999999};
  s.calibration.pn_tare = 1234.5;
  s.calibration.pr_tare = -0.1;
  {
    QSettings store(file, QSettings::IniFormat);
    EXPECT_FALSE(last_working(store)) << "nothing stored yet";
    save_last_working(s, store);
  }
  QSettings store(file, QSettings::IniFormat);  // read back from the file
  for (const char* key : {"wire", "port", "baud", "host", "tcp_port", "unit", "map", "profile", "poll_hz",
                          "rate_hz", "calibration"})
    EXPECT_TRUE(store.contains(QStringLiteral("link/last/") + key)) << key;
  const std::optional<LinkSettings> r = last_working(store);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->wire, Wire::modbus_tcp);
  EXPECT_EQ(r->port, s.port);
  EXPECT_EQ(r->baud, 57600);
  EXPECT_EQ(r->host, s.host);
  EXPECT_EQ(r->tcp_port, 1502);
  EXPECT_EQ(r->unit, 17);
  EXPECT_EQ(r->map, s.map);
  EXPECT_EQ(r->profile, s.profile);
  EXPECT_EQ(r->poll_hz, 123.456789);
  EXPECT_EQ(r->rate_hz, 2500u);
  for (std::size_t i = 0; i < s.calibration.channel.size(); ++i)
    EXPECT_EQ(r->calibration.channel[i], s.calibration.channel[i]) << "channel " << i;
  EXPECT_EQ(r->calibration.pn_tare, 1234.5);
  EXPECT_EQ(r->calibration.pr_tare, -0.1);
  // each wire by its name
  for (Wire w : {Wire::line, Wire::modbus_rtu, Wire::text}) {
    LinkSettings x;
    x.wire = w;
    save_last_working(x, store);
    ASSERT_TRUE(last_working(store));
    EXPECT_EQ(last_working(store)->wire, w);
  }
  store.setValue("link/last/wire", "usb");  // not understood: no record
  EXPECT_FALSE(last_working(store));
}

TEST(LastWorkingLink, OnlyALinkThatCameUpIsStored) {
  app();
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  QSettings store(dir.filePath("hydrocast.conf"), QSettings::IniFormat);
  LinkSettings first;
  first.wire = Wire::line;
  first.port = "/dev/ttyACM0";
  {
    MockTransport src;
    remember_when_up(src, first, store);
    for (LinkState s : {LinkState::connecting, LinkState::identifying, LinkState::lost, LinkState::failed,
                        LinkState::closed}) {
      src.set_state(s, "not up");
      EXPECT_FALSE(last_working(store)) << to_string(s);
    }
    src.set_state(LinkState::streaming, "up");
    ASSERT_TRUE(last_working(store));
    EXPECT_EQ(last_working(store)->port, "/dev/ttyACM0");
  }
  // another link that never comes up leaves the working one in place
  LinkSettings second;
  second.wire = Wire::modbus_rtu;
  second.port = "/dev/ttyUSB9";
  MockTransport src;
  remember_when_up(src, second, store);
  src.set_state(LinkState::identifying, "");
  src.set_state(LinkState::failed, "does not answer");
  ASSERT_TRUE(last_working(store));
  EXPECT_EQ(last_working(store)->wire, Wire::line);
  EXPECT_EQ(last_working(store)->port, "/dev/ttyACM0");
}
