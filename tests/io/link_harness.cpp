// SPDX-License-Identifier: GPL-3.0-or-later
#include "link_harness.hpp"

#include <QDir>
#include <QElapsedTimer>
#include <QStandardPaths>
#include <QThread>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "data/campaign_store.hpp"

namespace hctest {

std::string bin(const std::string& name) {
  const char* d = std::getenv("HC_BIN_DIR");
  return std::string(d ? d : ".") + "/" + name;
}

std::string tmp_path(const std::string& name) {
  static const std::string dir = [] {
    std::string t = std::filesystem::temp_directory_path() / ("hc-io-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(t);
    return t;
  }();
  const std::string p = dir + "/" + name;
  std::filesystem::remove(p);
  std::filesystem::remove(p + "-wal");
  std::filesystem::remove(p + "-shm");
  return p;
}

std::vector<LogLine> read_log(const std::string& path) {
  std::vector<LogLine> out;
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line)) {
    std::istringstream is(line);
    LogLine l;
    is >> l.kind;
    if (l.kind == "event") {
      is >> l.what >> l.t;
    } else if (l.kind == "garbage") {
      double n = 0;
      is >> n >> l.t;
    } else {
      is >> l.epoch >> l.seq >> l.t;
    }
    if (is || is.eof()) out.push_back(l);
  }
  return out;
}

Rig::Rig(const std::string& l, const std::string& lg, const QStringList& extra) : link(l), log(lg) {
  QStringList args = {"--link", QString::fromStdString(link), "--log", QString::fromStdString(log)};
  args += extra;
  p_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
  p_.start(QString::fromStdString(bin("hydrocast-rig")), args);
  p_.waitForStarted();
  QElapsedTimer t;
  t.start();
  while (!std::filesystem::exists(link) && t.elapsed() < 5000) QThread::msleep(10);
}

Rig::~Rig() { stop(); }

void Rig::stop() {
  if (p_.state() == QProcess::NotRunning) return;
  p_.terminate();
  if (!p_.waitForFinished(5000)) {
    p_.kill();
    p_.waitForFinished();
  }
}

Acquired acquire(const std::string& port, const std::string& campaign, double seconds,
                 const QStringList& extra) {
  QProcess p;
  QStringList args = {"acquire",
                      "--port",
                      QString::fromStdString(port),
                      "--campaign",
                      QString::fromStdString(campaign),
                      "--seconds",
                      QString::number(seconds),
                      "--json"};
  args += extra;
  QElapsedTimer t;
  t.start();
  p.start(QString::fromStdString(bin("hydrocast-cli")), args);
  p.waitForFinished(static_cast<int>(seconds * 1000) + 60000);
  Acquired a;
  a.wall_s = t.nsecsElapsed() * 1e-9;
  a.exit_code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  a.err = p.readAllStandardError().toStdString();
  const std::string out = p.readAllStandardOutput().toStdString();
  if (!out.empty()) {
    try {
      a.figures = nlohmann::json::parse(out);
    } catch (...) {
      a.figures = nlohmann::json();
    }
  }
  return a;
}

std::multiset<Key> stored_keys(const std::string& campaign) {
  const hydrocast::CampaignStore s = hydrocast::CampaignStore::open(campaign);
  std::multiset<Key> keys;
  for (const auto& x : s.unassigned_samples()) keys.insert({x.epoch, x.seq});
  for (const auto& st : s.strokes(true))
    for (const auto& x : st.samples) keys.insert({x.epoch, x.seq});
  return keys;
}

}  // namespace hctest
