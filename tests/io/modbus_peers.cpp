// SPDX-License-Identifier: GPL-3.0-or-later
#include "modbus_peers.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

#include "link_harness.hpp"

namespace hctest {

Background::Background(const std::string& program, const QStringList& args) {
  p_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
  p_.start(QString::fromStdString(program), args);
  p_.waitForStarted();
}

Background::~Background() { stop(); }

void Background::stop() {
  if (p_.state() == QProcess::NotRunning) return;
  p_.terminate();
  if (!p_.waitForFinished(5000)) {
    p_.kill();
    p_.waitForFinished();
  }
}

PtyPair::PtyPair(const std::string& tag)
    : a(tmp_path(tag + "-a")),
      b(tmp_path(tag + "-b")),
      socat("socat", {"pty,raw,echo=0,link=" + QString::fromStdString(a),
                      "pty,raw,echo=0,link=" + QString::fromStdString(b)}) {
  QElapsedTimer t;
  t.start();
  while (!(std::filesystem::exists(a) && std::filesystem::exists(b)) && t.elapsed() < 5000)
    QThread::msleep(10);
}

std::unique_ptr<Background> modbus_rig(const std::string& where, bool device, const std::string& log,
                                       const QStringList& extra) {
  QStringList args = {
      device ? "--device" : "--link", QString::fromStdString(where), "--wire", "modbus", "--log",
      QString::fromStdString(log)};
  args += extra;
  auto p = std::make_unique<Background>(bin("hydrocast-rig"), args);
  QElapsedTimer t;
  t.start();
  // the rig logs its first sample once it runs
  while (t.elapsed() < 5000) {
    std::ifstream f(log);
    std::string first;
    if (std::getline(f, first) && !first.empty() && (device || std::filesystem::exists(where))) break;
    QThread::msleep(20);
  }
  return p;
}

MbpollResult mbpoll(const std::string& port, const QStringList& args, int slave) {
  QProcess p;
  QStringList a = {"-m", "rtu", "-a", QString::number(slave), "-b", "115200", "-P", "none", "-0",
                   "-1", "-o",  "0.5"};
  a += args;
  // the port goes before write data (the arguments after it)
  int at = 0;
  for (int i = 0; i < a.size(); ++i)
    if (a[i] == "--") at = i;
  if (at > 0) {
    a.removeAt(at);
    a.insert(at, QString::fromStdString(port));
  } else {
    a << QString::fromStdString(port);
  }
  p.start("mbpoll", a);
  p.waitForFinished(10000);
  MbpollResult r;
  r.exit_code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = p.readAllStandardOutput().toStdString() + p.readAllStandardError().toStdString();
  std::istringstream is(r.out);
  std::string line;
  while (std::getline(is, line)) {
    if (line.size() < 4 || line[0] != '[') continue;
    const auto close = line.find("]:");
    if (close == std::string::npos) continue;
    const int ref = std::stoi(line.substr(1, close - 1));
    std::string v = line.substr(close + 2);
    v.erase(0, v.find_first_not_of(" \t"));
    if (v.empty()) continue;
    r.values[ref] = static_cast<uint32_t>(std::stoll(v, nullptr, 0));
  }
  return r;
}

std::vector<ModbusLogLine> read_modbus_log(const std::string& path) {
  std::vector<ModbusLogLine> out;
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line)) {
    std::istringstream is(line);
    ModbusLogLine l;
    is >> l.kind;
    if (l.kind == "event") {
      is >> l.what >> l.t;
    } else if (l.kind == "poll" || l.kind == "sample" || l.kind == "stale" || l.kind == "drop" ||
               l.kind == "corrupt" || l.kind == "write") {
      is >> l.epoch >> l.seq >> l.t;
      std::string v;
      while (is >> v) l.values.push_back(v);
    } else {
      continue;
    }
    if (!is.fail() || is.eof()) out.push_back(l);
  }
  return out;
}

}  // namespace hctest

namespace hctest {

ModbusRun modbus_run(const std::string& tag, double rate_hz, double seconds, const QStringList& rig_extra,
                     const QStringList& acquire_extra) {
  const std::string link = tmp_path(tag), log = link + ".log", db = link + ".hcdb";
  QStringList rx = {"--rate", QString::number(rate_hz)};
  rx += rig_extra;
  auto rig = modbus_rig(link, false, log, rx);
  QStringList ax = {"--wire", "modbus"};
  ax += acquire_extra;
  const Acquired a = acquire(link, db, seconds, ax);
  QThread::msleep(250);
  rig->stop();
  ModbusRun r;
  r.exit_code = a.exit_code;
  r.err = a.err;
  if (a.exit_code != 0) return r;
  std::set<Key> polled, sampled, stale;
  for (const auto& l : read_modbus_log(log)) {
    if (l.kind == "poll") polled.insert({l.epoch, l.seq});
    if (l.kind == "sample") sampled.insert({l.epoch, l.seq});
    if (l.kind == "stale") stale.insert({l.epoch, l.seq});
  }
  const auto keys = stored_keys(db);
  r.served = polled.size();
  for (const auto& k : polled) r.missing += keys.count(k) == 0;
  if (!polled.empty())
    for (const auto& k : sampled)
      if (k >= *polled.begin() && k <= *polled.rbegin()) {
        ++r.taken;
        r.unserved += polled.count(k) == 0;
      }
  if (!polled.empty())
    for (const auto& k : stale) r.stale += k >= *polled.begin() && k <= *polled.rbegin();
  r.host_missing = a.figures.value("missing", 0ULL);
  r.polls_per_s = a.figures.value("polls_per_s", 0.0);
  r.samples_per_s = a.figures.value("samples_per_s", 0.0);
  r.cpu_pct = a.figures.value("cpu_pct", 0.0);
  r.wall_s = a.figures.value("wall_s", 0.0);
  return r;
}

}  // namespace hctest
