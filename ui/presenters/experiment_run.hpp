// SPDX-License-Identifier: GPL-3.0-or-later
// The run of an experiment campaign over its test matrix (paper protocol
// steps 4-10): for each condition it gives the operator's instruction, acts
// through the source's commands when the rig can be commanded (or waits for
// the operator's confirmation), watches the live measured value against its
// tolerance, records the stroke, validates it and stores it. Pause, resume,
// redo and skip; a lost link or an emergency stop pauses the run and says why.
// The resume point is the first condition of the matrix without a complete
// or rejected stroke in the store, so nothing is recorded twice.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <optional>
#include <vector>

#include "data/campaign_store.hpp"
#include "data/stroke_detector.hpp"
#include "rig/protocol.hpp"
#include "rig/rig_config.hpp"
#include "sources/io_source.hpp"

namespace hydrocast::ui {

/// The live value the operator watches during a phase, in display units.
struct Watch {
  QString label;       ///< "Inlet flow Qs"
  QString unit;        ///< "L/min"
  double value = 0.0;  ///< latest measured value
  double target = 0.0;
  double tolerance = 0.0;  ///< +- around target (or upper bound when at_most)
  bool at_most = false;    ///< in tolerance when value <= target + tolerance
  bool valid = false;
  bool in_tolerance() const;
  QString text() const;  ///< "5.93 L/min (set 6.00 +- 0.90 L/min)"
};

class ExperimentRun : public QObject {
  Q_OBJECT
 public:
  enum class Phase { idle, retract, settle, heat, extend, paused, finished };
  Q_ENUM(Phase)

  ExperimentRun(CampaignStore& store, rig::RigConfig rig, rig::Protocol protocol, IoSource& source,
                QObject* parent = nullptr);
  ~ExperimentRun() override;

  /// First matrix index with no complete or rejected stroke (matrix size when none).
  static int resumePoint(const CampaignStore& store, const std::vector<Condition>& matrix);
  /// Matrix indices still to run, in order.
  static std::vector<int> remaining(const CampaignStore& store, const std::vector<Condition>& matrix);

  /// Starts (or resumes) at the resume point. Strokes left "recording" by an
  /// interrupted session are marked aborted first.
  void start();
  void pause(const QString& why);
  void resume();
  /// Runs the current condition again from its start; between strokes, the
  /// one just finished (its stroke is marked rejected as superseded).
  void redo();
  /// Leaves the current condition without a stroke and goes on.
  void skip();
  /// The operator confirms the action asked for (rig not commandable).
  void confirm();

  Phase phase() const { return phase_; }
  bool paused() const { return phase_ == Phase::paused; }
  bool finished() const { return phase_ == Phase::finished; }
  bool awaitingConfirmation() const { return awaiting_; }
  QString instruction() const;
  QString pauseReason() const { return pause_reason_; }
  Watch watch() const { return watch_; }
  /// The condition being run, if any.
  std::optional<Condition> current() const;
  int doneCount() const { return done_; }
  int totalCount() const { return static_cast<int>(todo_.size()); }
  /// Estimated wall time to the end [s], negative when unknown.
  double etaSeconds() const;
  const std::vector<Condition>& matrix() const { return matrix_; }
  const rig::Protocol& protocol() const { return proto_; }
  QString lastResult() const { return last_result_; }

 signals:
  void changed();
  void strokeStored(qint64 id, const QString& status, const QString& reason);
  void eventLogged(const hydrocast::Event& event);
  void runFinished();

 public slots:
  void onSamples(const hydrocast::io::SampleBatch& batch);
  void onLinkChanged(bool up, const QString& reason);
  /// The rig was put into its safe state (emergency stop or alarm): pause, no auto-resume.
  void onEmergencyStop(const QString& why);

 private:
  void enter(Phase p);
  void act(const rig::Setpoints& u, const QString& what);
  void beginCondition();
  void nextCondition();
  void abortStroke(const QString& why);
  void finishStroke();
  void log(const QString& kind, const QString& message);
  void safeState();

  CampaignStore& store_;
  rig::RigConfig rig_;
  rig::Protocol proto_;
  IoSource& src_;
  std::vector<Condition> matrix_;
  std::vector<int> todo_;
  size_t pos_ = 0;
  int done_ = 0;
  Phase phase_ = Phase::idle;
  Phase resume_phase_ = Phase::idle;
  bool awaiting_ = false;
  bool link_paused_ = false;
  QString pause_reason_, last_result_;
  Watch watch_;
  double t_now_ = 0.0, t_phase_ = -1.0, still_since_ = -1.0;
  StrokeDetector detector_;  ///< the protocol runner's and the acquisition's rule
  double t_command_ = kNaN;  ///< device time of the stroke's extend command (its phases start there)
  bool moving_ = false;
  std::optional<int64_t> stroke_id_;
  std::optional<int64_t> last_stroke_id_;
  int last_index_ = -1;
  std::vector<Sample> rec_;
  QElapsedTimer wall_;
  double wall_spent_ = 0.0;
};

}  // namespace hydrocast::ui
