// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers of the Modbus tests: background processes (hydrocast-rig, socat,
// the libmodbus test slave), mbpoll runs and their parsed output, and the
// Modbus lines of the rig's --log.
#pragma once

#include <QProcess>
#include <QStringList>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../support/core_app.hpp"

namespace hctest {

/// A program in the background, stopped with SIGTERM on destruction.
class Background {
 public:
  Background(const std::string& program, const QStringList& args);
  ~Background();
  void stop();
  bool running() const { return p_.state() == QProcess::Running; }

 private:
  QProcess p_;
};

/// A pseudo-terminal pair made by socat: a and b are symlinks to its ends.
struct PtyPair {
  explicit PtyPair(const std::string& tag);
  std::string a, b;
  Background socat;
};

/// hydrocast-rig --wire modbus on an existing device (--device), or on its own pty (--link).
std::unique_ptr<Background> modbus_rig(const std::string& where, bool device, const std::string& log,
                                       const QStringList& extra = {});

struct MbpollResult {
  int exit_code = -1;
  std::string out;
  std::map<int, uint32_t> values;  // [reference]: value, parsed from the output
};
/// Runs mbpoll in RTU mode at 115200 8N1, 0-based references, once.
MbpollResult mbpoll(const std::string& port, const QStringList& args, int slave = 1);

/// A Modbus line of the rig's log: poll, sample, write, exception, drop, corrupt, event.
struct ModbusLogLine {
  std::string kind, what;       // what: the event's name
  uint32_t epoch = 0, seq = 0;  // poll, sample, drop, corrupt; write: address, value
  double t = 0;
  std::vector<std::string> values;  // poll: pn pr qs T x as written
};
std::vector<ModbusLogLine> read_modbus_log(const std::string& path);

/// Runs the Qt event loop until cond() holds or ms pass.
using hydrocast::test::wait_for;

}  // namespace hctest

namespace hctest {

/// One run of hydrocast-cli acquire --wire modbus against hydrocast-rig --wire
/// modbus at `rate_hz`, polling as fast as the link allows, checked against the
/// rig's log.
struct ModbusRun {
  int exit_code = -1;
  std::string err;
  uint64_t taken = 0;         // samples the rig took while served (first to last served)
  uint64_t served = 0;        // distinct samples the log shows as served
  uint64_t unserved = 0;      // in the registers but never served: lost to polling too slowly
  uint64_t stale = 0;         // replaced before the rig could answer for them (the rig ran late)
  uint64_t missing = 0;       // served but not in the store
  uint64_t host_missing = 0;  // samples the host counted as missing from the counter (--json "missing")
  double polls_per_s = 0, samples_per_s = 0, cpu_pct = 0, wall_s = 0;
};
ModbusRun modbus_run(const std::string& tag, double rate_hz, double seconds,
                     const QStringList& rig_extra = {}, const QStringList& acquire_extra = {});

}  // namespace hctest
