// SPDX-License-Identifier: GPL-3.0-or-later
// The acquisition session: takes a Source's batches, detects strokes on the
// measured displacement, and writes samples, strokes and events to the
// campaign store in batches (one transaction every `commit_ms`, WAL mode),
// keeping each sample's epoch and sequence number. A stroke cut by a lost
// link, or still open when the session ends, is marked aborted. A complete
// stroke's samples get their phases (data/phases.hpp) from the commands the
// session was told of (note_command) and the measured displacement.
#pragma once

#include <QObject>
#include <QTimer>
#include <optional>
#include <vector>

#include "daq/frame.hpp"
#include "data/campaign_store.hpp"
#include "data/stroke_detector.hpp"
#include "io/source.hpp"

namespace hydrocast::io {

struct SessionCounts {
  uint64_t received = 0;  ///< samples taken from the source
  uint64_t stored = 0;    ///< of those, committed to the store
  uint64_t strokes = 0, complete = 0, aborted = 0;
  uint64_t commits = 0;
};

class AcquisitionSession : public QObject {
  Q_OBJECT
 public:
  /// The store must outlive the session and be used from this thread only.
  AcquisitionSession(CampaignStore& store, Source& source, int commit_ms = 200, QObject* parent = nullptr);
  ~AcquisitionSession() override;
  /// Commits what is pending; an open stroke is finished as aborted with `reason`.
  void finish(const std::string& reason = "acquisition stopped");
  const SessionCounts& counts() const { return counts_; }
  /// Writes what is pending now (also done by the timer).
  void commit();
  /// A command sent to the rig, at the device time of the last sample
  /// received: valve 7 extend or retract marks the next stroke's command,
  /// valve 7 centre the open stroke's close. A stroke without a noted command
  /// gets its marks from its motion alone (marks_from_motion).
  void note_command(const daq::Frame& command);

 private:
  void on_samples(const SampleBatch& b);
  void on_state(LinkState s, const QString& detail);
  void on_event(const Event& e);

  CampaignStore& store_;
  QTimer timer_;
  StrokeDetector detector_;
  struct Run {
    std::optional<int64_t> stroke;
    std::vector<Sample> samples;
  };
  std::vector<Run> runs_;  // written at the next commit, in order
  std::vector<Event> events_;
  std::optional<int64_t> open_stroke_;
  struct Finish {
    int64_t id;
    StrokeStatus status;
    std::string reason;
  };
  std::vector<Finish> finishes_;
  double last_t_ = kNaN;     // device time of the last sample
  double command_t_ = kNaN;  // last extend/retract command not yet taken by a stroke
  struct Open {
    std::vector<Sample> samples;  // the open stroke's samples, for its phases
    double t_command = kNaN, t_close = kNaN;
  } open_;
  struct Labelled {
    int64_t id;
    std::vector<Sample> samples;
  };
  std::vector<Labelled> labelled_;  // complete strokes whose phases are written at the next commit
  SessionCounts counts_;
  bool finished_ = false;
};

}  // namespace hydrocast::io
