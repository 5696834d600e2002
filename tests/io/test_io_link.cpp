// SPDX-License-Identifier: GPL-3.0-or-later
// Integration tests: hydrocast-rig <-> hydrocast-cli acquire over a
// pseudo-terminal. The count of record is the rig's --log.
#include <fcntl.h>
#include <signal.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QProcess>
#include <QThread>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "daq/frame.hpp"
#include "daq/framer.hpp"
#include "data/campaign_store.hpp"
#include "link_harness.hpp"

using namespace hctest;

namespace {

struct Check {
  uint64_t written = 0;     // frames the log shows as written
  uint64_t missing = 0;     // of those, not in the store
  uint64_t excused = 0;     // missing, written in the last 100 ms before a disconnect
  uint64_t duplicates = 0;  // keys stored more than once
  uint64_t foreign = 0;     // stored keys that the log does not show as written frames
};

Check cross_check(const std::vector<LogLine>& log, const std::multiset<Key>& stored) {
  Check c;
  std::vector<double> disconnects;
  for (const auto& l : log)
    if (l.kind == "event" && l.what == "disconnect") disconnects.push_back(l.t);
  std::set<Key> written;
  for (const auto& l : log) {
    if (l.kind != "frame") continue;
    ++c.written;
    written.insert({l.epoch, l.seq});
    if (stored.count({l.epoch, l.seq}) > 0) continue;
    bool excused = false;
    for (double d : disconnects) excused = excused || (l.t <= d && l.t > d - 0.100);
    (excused ? c.excused : c.missing)++;
  }
  for (auto it = stored.begin(); it != stored.end(); it = stored.upper_bound(*it)) {
    if (stored.count(*it) > 1) ++c.duplicates;
    if (!written.count(*it)) ++c.foreign;
  }
  return c;
}

uint64_t count(const std::vector<LogLine>& log, const std::string& kind) {
  uint64_t n = 0;
  for (const auto& l : log) n += l.kind == kind;
  return n;
}

}  // namespace

TEST(RigLink, EveryLoggedFrameIsStored) {
  const std::string link = tmp_path("rig-a"), log = tmp_path("rig-a.log"), db = tmp_path("a.hcdb");
  Rig rig(link, log, {});
  const Acquired a = acquire(link, db, 4.0, {"--stroke-flow", "3"});
  rig.stop();
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto lg = read_log(log);
  const Check c = cross_check(lg, stored_keys(db));
  std::printf("written %llu, stored-missing %llu, received %lld, stored %lld, cpu %.1f %%\n",
              (unsigned long long)c.written, (unsigned long long)c.missing, a.figures.value("received", -1LL),
              a.figures.value("stored", -1LL), a.figures.value("cpu_pct", -1.0));
  EXPECT_GT(c.written, 3000u);
  EXPECT_EQ(c.missing, 0u);
  EXPECT_EQ(c.foreign, 0u);
  EXPECT_EQ(c.duplicates, 0u);
  EXPECT_EQ(a.figures.value("received", 0ULL), c.written);
  EXPECT_EQ(a.figures.value("lost", -1LL), 0);
  // export-csv shows epoch and seq
  const std::string csv = tmp_path("a.csv");
  QProcess p;
  p.start(QString::fromStdString(bin("hydrocast-cli")),
          {"export-csv", "--campaign", QString::fromStdString(db), "--out", QString::fromStdString(csv)});
  p.waitForFinished(30000);
  if (p.exitCode() == 0 && std::filesystem::exists(csv)) {
    std::ifstream f(csv);
    std::string header;
    std::getline(f, header);
    EXPECT_NE(header.find("epoch"), std::string::npos) << header;
    EXPECT_NE(header.find("seq"), std::string::npos) << header;
  }
}

TEST(RigLink, CablePullMidStroke) {
  const std::string link = tmp_path("rig-b"), log = tmp_path("rig-b.log"), db = tmp_path("b.hcdb");
  Rig rig(link, log, {"--disconnect-after", "2.5", "--reconnect-after", "1.5"});
  const Acquired a = acquire(link, db, 7.0, {"--stroke-flow", "2"});
  rig.stop();
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto lg = read_log(log);
  const Check c = cross_check(lg, stored_keys(db));
  // reconnect time: from the reconnect event to the first frame written after it
  double t_re = -1, t_first = -1;
  for (const auto& l : lg) {
    if (l.kind == "event" && l.what == "reconnect") t_re = l.t;
    if (t_re >= 0 && t_first < 0 && l.kind == "frame" && l.t >= t_re) t_first = l.t;
  }
  std::printf("written %llu, missing %llu, lost in the last 100 ms before the pull %llu, reconnect %.3f s\n",
              (unsigned long long)c.written, (unsigned long long)c.missing, (unsigned long long)c.excused,
              t_first - t_re);
  ASSERT_GE(t_re, 0);
  ASSERT_GE(t_first, 0) << "no frame after the device came back";
  EXPECT_LE(t_first - t_re, 2.0);
  EXPECT_EQ(c.missing, 0u);
  EXPECT_EQ(c.foreign, 0u);
  EXPECT_EQ(a.figures.value("reconnects", 0), 1);
  const auto store = hydrocast::CampaignStore::open(db);
  int aborted = 0;
  for (const auto& s : store.strokes())
    if (s.status == hydrocast::StrokeStatus::aborted && s.reason.find("link lost") != std::string::npos)
      ++aborted;
  EXPECT_EQ(aborted, 1);
}

TEST(RigLink, GarbageAndCorruptFramesAreCountedAndDropped) {
  const std::string link = tmp_path("rig-c"), log = tmp_path("rig-c.log"), db = tmp_path("c.hcdb");
  Rig rig(link, log, {"--corrupt", "2", "--garbage-every", "0.25", "--drop", "1"});
  const Acquired a = acquire(link, db, 4.0);
  rig.stop();
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto lg = read_log(log);
  const auto keys = stored_keys(db);
  const Check c = cross_check(lg, keys);
  uint64_t corrupt_stored = 0;
  for (const auto& l : lg)
    if ((l.kind == "corrupt" || l.kind == "drop") && keys.count({l.epoch, l.seq})) ++corrupt_stored;
  double t_last = 0;  // garbage after the last data frame may have met a closed port
  for (const auto& l : lg)
    if (l.kind == "frame") t_last = std::max(t_last, l.t);
  uint64_t garbage = 0;
  for (const auto& l : lg) garbage += l.kind == "garbage" && l.t < t_last;
  const uint64_t corrupt = count(lg, "corrupt");
  std::printf("written %llu, corrupt %llu, garbage bursts %llu, bad %lld, resyncs %lld, gaps %lld\n",
              (unsigned long long)c.written, (unsigned long long)corrupt, (unsigned long long)garbage,
              a.figures.value("bad", -1LL), a.figures.value("resyncs", -1LL), a.figures.value("gaps", -1LL));
  EXPECT_GT(corrupt, 10u);
  EXPECT_GT(garbage, 5u);
  EXPECT_EQ(c.missing, 0u);
  EXPECT_EQ(c.foreign, 0u);
  EXPECT_EQ(corrupt_stored, 0u);
  EXPECT_EQ(a.figures.value("bad_checksum", 0ULL), corrupt);
  EXPECT_GE(a.figures.value("resyncs", 0ULL), garbage);
  EXPECT_GT(a.figures.value("gaps", 0ULL), 0u);
}

TEST(RigLink, DeviceResetIsDetectedAndLogged) {
  const std::string link = tmp_path("rig-d"), log = tmp_path("rig-d.log"), db = tmp_path("d.hcdb");
  Rig rig(link, log, {"--reset-after", "1.5"});
  const Acquired a = acquire(link, db, 4.0);
  rig.stop();
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto lg = read_log(log);
  const auto keys = stored_keys(db);
  const Check c = cross_check(lg, keys);
  std::set<uint32_t> epochs;
  for (const auto& k : keys) epochs.insert(k.first);
  EXPECT_EQ(count(lg, "event"), 1u);
  EXPECT_EQ(epochs.size(), 2u);
  EXPECT_EQ(c.missing, 0u);
  EXPECT_EQ(a.figures.value("resets", 0), 1);
  const auto store = hydrocast::CampaignStore::open(db);
  int logged = 0;
  for (const auto& e : store.events()) logged += e.message.find("device reset") != std::string::npos;
  EXPECT_EQ(logged, 1);
}

TEST(RigLink, WrongBaudGivesAClearErrorWithin2s) {
  const std::string link = tmp_path("rig-e"), log = tmp_path("rig-e.log"), db = tmp_path("e.hcdb");
  Rig rig(link, log, {"--wrong-baud"});
  const Acquired a = acquire(link, db, 10.0);
  rig.stop();
  std::printf("wrong baud: exit %d after %.3f s: %s", a.exit_code, a.wall_s, a.err.c_str());
  EXPECT_NE(a.exit_code, 0);
  EXPECT_NE(a.err.find("baud"), std::string::npos);
  EXPECT_LE(a.wall_s, 2.0);
}

TEST(RigLink, NotAHydroCastDeviceGivesAClearErrorWithin2s) {
  const std::string link = tmp_path("other");
  QProcess socat;
  socat.start("socat",
              {QString::fromStdString("pty,raw,echo=0,link=" + link),
               // bounded (about 10 s): socat's SYSTEM child outlives socat's SIGTERM, and an endless loop
               // left behind by every run loads the machine
               "SYSTEM:i=0; while [ $i -lt 1000 ]; do echo '$GPGGA,123519,4807.038,N,01131.000,E,1,08*47'; "
               "sleep 0.01; i=$((i+1)); done"});
  ASSERT_TRUE(socat.waitForStarted());
  for (int i = 0; i < 300 && !std::filesystem::exists(link); ++i) QThread::msleep(10);
  const Acquired a = acquire(link, tmp_path("f.hcdb"), 10.0);
  socat.terminate();
  socat.waitForFinished();
  std::printf("not HydroCast: exit %d after %.3f s: %s", a.exit_code, a.wall_s, a.err.c_str());
  EXPECT_NE(a.exit_code, 0);
  EXPECT_NE(a.err.find("not a HydroCast"), std::string::npos);
  EXPECT_LE(a.wall_s, 2.0);
}

// The link that came up is remembered (in the desktop app's settings): acquire --last opens it again, with
// its sample rate; before any link has worked it says so, and a link that never came up is not remembered.
TEST(RigLink, LastOpensTheLinkThatWorkedLast) {
  const QByteArray saved = qgetenv("XDG_CONFIG_HOME");
  const std::string config = tmp_path("config-last");
  std::filesystem::create_directories(config);
  qputenv("XDG_CONFIG_HOME", QByteArray::fromStdString(config));  // the settings the children see
  struct Run {
    int exit_code = -1;
    std::string err;
    nlohmann::json figures;
  };
  const auto acquire_last = [](const std::string& db, const QStringList& extra = {}) {
    QProcess p;
    p.start(QString::fromStdString(bin("hydrocast-cli")),
            QStringList{"acquire", "--last", "--campaign", QString::fromStdString(db), "--seconds", "2",
                        "--json"} +
                extra);
    p.waitForFinished(60000);
    Run r;
    r.exit_code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.err = p.readAllStandardError().toStdString();
    const std::string out = p.readAllStandardOutput().toStdString();
    if (!out.empty()) r.figures = nlohmann::json::parse(out, nullptr, false);
    return r;
  };
  const Run none = acquire_last(tmp_path("last-0.hcdb"));
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("no link has worked yet"), std::string::npos) << none.err;
  const Acquired nowhere = acquire(tmp_path("no-such-port"), tmp_path("last-1.hcdb"), 1.0);
  EXPECT_EQ(nowhere.exit_code, 1) << "a port that does not open";
  EXPECT_NE(acquire_last(tmp_path("last-2.hcdb")).err.find("no link has worked yet"), std::string::npos)
      << "a link that never came up is not remembered";

  const std::string link = tmp_path("rig-last"), log = tmp_path("rig-last.log");
  Rig rig(link, log, {});  // 1000 Hz unless told otherwise
  const Acquired first = acquire(link, tmp_path("last-3.hcdb"), 2.0, {"--rate", "500"});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string db = tmp_path("last-4.hcdb");
  const Run again = acquire_last(db);
  rig.stop();
  ASSERT_EQ(again.exit_code, 0) << again.err;
  std::printf("--last: %lld samples, %.0f samples/s\n", again.figures.value("received", -1LL),
              again.figures.value("samples_per_s", -1.0));
  EXPECT_EQ(again.figures.value("wire", std::string()), "line");
  EXPECT_GT(again.figures.value("received", 0LL), 200);
  EXPECT_LT(again.figures.value("samples_per_s", 1e9), 750.0)
      << "the remembered rate (500 Hz) was not asked for";
  EXPECT_EQ(again.figures.value("received", -1LL), again.figures.value("stored", -2LL));
  EXPECT_EQ(hydrocast::CampaignStore::open(db).meta("port").value_or(""), link);
  const Run both = acquire_last(tmp_path("last-5.hcdb"), {"--port", "/dev/ttyS0"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("leave out --port"), std::string::npos) << both.err;
  if (saved.isNull())
    qunsetenv("XDG_CONFIG_HOME");
  else
    qputenv("XDG_CONFIG_HOME", saved);
}

// A bare host on the pty: feeds the watchdog, sets valves and heater, then
// stops the heartbeat and waits for the safe state.
TEST(RigLink, HeartbeatLossPutsTheRigInItsSafeStateWithinTheWatchdogTime) {
  using namespace hydrocast::daq;
  const std::string link = tmp_path("rig-g"), log = tmp_path("rig-g.log");
  Rig rig(link, log, {});
  const int fd = ::open(link.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  termios t{};
  tcgetattr(fd, &t);
  cfmakeraw(&t);
  tcsetattr(fd, TCSANOW, &t);
  uint32_t id = 0;
  const auto send = [&](Frame f) {
    std::visit(
        [&](auto& c) {
          if constexpr (requires { c.id; }) c.id = ++id;
        },
        f);
    const std::string l = encode(f);
    ASSERT_EQ(::write(fd, l.data(), l.size()), static_cast<ssize_t>(l.size()));
  };
  LineFramer fr;
  std::optional<StatusFrame> last_status;
  bool safe_seen = false;
  const auto pump = [&] {
    char buf[8192];
    ssize_t n;
    while ((n = ::read(fd, buf, sizeof buf)) > 0) fr.feed(buf, static_cast<size_t>(n));
    fr.drain([&](const Frame& f) {
      if (auto* s = std::get_if<StatusFrame>(&f)) last_status = *s;
      if (auto* e = std::get_if<EventFrame>(&f); e && e->kind == EventKind::safe && e->detail == "watchdog")
        safe_seen = true;
    });
  };
  using clk = std::chrono::steady_clock;
  send(Identify{});
  send(StartStreaming{});
  send(SetHeater{0, true});
  send(SetDirectionalValve{0, 7, ValvePosition::extend});
  send(SetDirectionalValve{0, 17, ValvePosition::extend});
  clk::time_point last_hb = clk::now();
  const auto t0 = clk::now();
  while (clk::now() - t0 < std::chrono::milliseconds(1500)) {
    if (clk::now() - last_hb > std::chrono::milliseconds(250)) {
      send(Heartbeat{});
      last_hb = clk::now();
    }
    pump();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(last_status.has_value());
  EXPECT_FALSE(safe_seen);
  EXPECT_EQ(last_status->valve7, ValvePosition::extend);
  EXPECT_TRUE(last_status->heater_on);
  // heartbeat stops now
  send(Heartbeat{});
  last_hb = clk::now();
  while (!safe_seen && clk::now() - last_hb < std::chrono::seconds(3)) {
    pump();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const double after = std::chrono::duration<double>(clk::now() - last_hb).count();
  pump();
  ::close(fd);
  rig.stop();
  std::printf("safe state %.3f s after the last heartbeat (watchdog %u ms)\n", after, kWatchdogTimeoutMs);
  ASSERT_TRUE(safe_seen);
  EXPECT_LE(after, kWatchdogTimeoutMs * 1e-3 + 0.05);
  EXPECT_GE(after, kWatchdogTimeoutMs * 1e-3 - 0.05);
  ASSERT_TRUE(last_status.has_value());
  EXPECT_TRUE(last_status->safe);
  EXPECT_EQ(last_status->watchdog, WatchdogState::tripped);
  EXPECT_EQ(last_status->valve7, ValvePosition::centre);
  EXPECT_EQ(last_status->valve17, ValvePosition::centre);
  EXPECT_FALSE(last_status->heater_on);
}

TEST(RigLink, Kill9LeavesACleanStoreWithEveryFrameUpTo1sBefore) {
  const std::string link = tmp_path("rig-h"), log = tmp_path("rig-h.log"), db = tmp_path("h.hcdb");
  Rig rig(link, log, {});
  QProcess p;
  p.start(QString::fromStdString(bin("hydrocast-cli")),
          {"acquire", "--port", QString::fromStdString(link), "--campaign", QString::fromStdString(db),
           "--stroke-flow", "3", "--json"});
  ASSERT_TRUE(p.waitForStarted());
  QThread::msleep(4000);
  ::kill(static_cast<pid_t>(p.processId()), SIGKILL);
  p.waitForFinished();
  // the device time of the kill: the last frame the rig logged before it
  QThread::msleep(150);  // the rig flushes its log every 100 ms
  double t_kill = -1;
  for (const auto& l : read_log(log))
    if (l.kind == "frame") t_kill = std::max(t_kill, l.t);
  rig.stop();
  ASSERT_GT(t_kill, 2.0);
  std::multiset<Key> keys;
  ASSERT_NO_THROW(keys = stored_keys(db));
  uint64_t due = 0, missing = 0;
  for (const auto& l : read_log(log)) {
    if (l.kind != "frame" || l.t > t_kill - 1.0) continue;
    ++due;
    missing += keys.count({l.epoch, l.seq}) == 0;
  }
  std::printf("kill -9: %llu frames up to 1 s before the kill, %llu missing; %zu stored in all\n",
              (unsigned long long)due, (unsigned long long)missing, keys.size());
  EXPECT_GT(due, 2000u);
  EXPECT_EQ(missing, 0u);
  const auto store = hydrocast::CampaignStore::open(db);
  EXPECT_GE(store.stroke_count(), 1);
}
