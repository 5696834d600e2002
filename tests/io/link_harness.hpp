// SPDX-License-Identifier: GPL-3.0-or-later
// Test harness: runs hydrocast-rig and hydrocast-cli acquire as processes
// over a pseudo-terminal and reads back the rig's log and the campaign store.
#pragma once

#include <QProcess>
#include <QStringList>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace hctest {

using Key = std::pair<uint32_t, uint32_t>;  // (epoch, seq)

struct LogLine {
  std::string kind;  // frame, corrupt, drop, garbled, garbage, event
  std::string what;  // event: disconnect, reconnect, reset, stall, safe
  uint32_t epoch = 0, seq = 0;
  double t = 0;  // device time [s]
};

std::string bin(const std::string& name);
std::string tmp_path(const std::string& name);  // a fresh path in a per-run temporary directory
std::vector<LogLine> read_log(const std::string& path);

/// hydrocast-rig in the background; stop() sends SIGTERM and waits.
class Rig {
 public:
  Rig(const std::string& link, const std::string& log, const QStringList& extra);
  ~Rig();
  void stop();
  std::string link, log;

 private:
  QProcess p_;
};

struct Acquired {
  int exit_code = -1;
  nlohmann::json figures;
  std::string err;
  double wall_s = 0;
};
/// Runs hydrocast-cli acquire to the end.
Acquired acquire(const std::string& port, const std::string& campaign, double seconds,
                 const QStringList& extra = {});

/// (epoch, seq) of every sample in the store, and their count with duplicates.
std::multiset<Key> stored_keys(const std::string& campaign);

}  // namespace hctest
