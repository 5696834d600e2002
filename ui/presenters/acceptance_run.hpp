// SPDX-License-Identifier: GPL-3.0-or-later
// An acceptance plan run off the GUI thread, on the simulated rig in process
// or on a device over its serial link (line protocol or Modbus RTU, through
// io::RigLinkPort; docs/acceptance.md): each step announced before it runs, the operator's
// prompts asked on the GUI thread (the run waits for the answer), a pause
// that holds the run before the next step, cancel, and at the end the run
// stored in a new campaign file (written to a temporary name and renamed, so
// a failed run leaves none) and judged.
#pragma once

#include <QObject>
#include <QString>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>

#include "accept/judge.hpp"
#include "presenters/background_job.hpp"

namespace hydrocast::ui {

/// Where a plan runs: the twin in process, or a device behind a serial port.
struct AcceptanceLink {
  enum class Kind { twin, serial_line, modbus_rtu };
  Kind kind = Kind::twin;
  QString port;  ///< device name or path (COM3, /dev/ttyUSB0, a hydrocast-rig link)
  int baud = 0;  ///< 0: the protocol's default (921600 for the line protocol, the register map's for Modbus)
  int unit = 0;  ///< Modbus slave address (0: the register map's)
  /// A line for the dialog ("Serial line /dev/ttyUSB0, 921600 Bd").
  QString describe() const;
};

struct AcceptanceRequest {
  rig::RigConfig rig;  ///< the rig the plan runs on (behind the link, it must describe the device's rig)
  AcceptanceLink link;
  accept::Plan plan;
  accept::RunInfo info;
  QString campaign;  ///< campaign file to create (.hcdb)
  uint64_t seed = 1;
  /// Continue the run interrupted in `campaign`.part (interrupted_run) instead of starting afresh.
  bool resume = false;
};

/// The run an interrupted acceptance run left in `campaign`.part (written step by step), if any.
std::optional<accept::Run> interrupted_run(const QString& campaign);

struct AcceptanceResult {
  accept::Run run;
  accept::Verdict verdict;
  rig::RigConfig rig;
  QString campaign;
};

class AcceptanceRunner : public QObject {
  Q_OBJECT
 public:
  explicit AcceptanceRunner(QObject* parent = nullptr);
  ~AcceptanceRunner() override;
  /// Starts the run; false (and failed()) when one is running, the plan does not fit the rig or the file
  /// exists.
  bool start(const AcceptanceRequest& request);
  /// The pending prompt's answer (empty: the plan's default).
  void answer(const QString& text);
  /// Holds the run before its next step (true) or lets it go on.
  void setPaused(bool paused);
  bool paused() const;
  /// Stops at the next step; the steps not run are marked cancelled and the run so far is stored.
  void cancel();
  bool running() const { return job_.running(); }
  /// The last finished run (nullptr before).
  const AcceptanceResult* result() const { return result_.get(); }

 signals:
  void stepStarted(int index, int count, const QString& step);
  /// A prompt of `step` waits for answer().
  void prompt(const QString& step, const QString& text, bool reading, const QString& unit,
              const QString& answer);
  void finished(bool pass);
  /// The run stopped with an error; over a link, the steps finished stay in the campaign's .part file.
  void failed(const QString& message);

 private:
  std::optional<std::string> wait_answer(const accept::Prompt& p);
  bool wait_unpaused();

  BackgroundJob job_;
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::optional<std::string> answer_;
  bool paused_ = false, cancel_ = false;
  std::shared_ptr<AcceptanceResult> result_;
};

}  // namespace hydrocast::ui
