// SPDX-License-Identifier: GPL-3.0-or-later
// Training off the GUI thread (docs/gui.md, "Training view"): loads the
// campaign, runs eval::train_model with its progress and per-fold CV
// callbacks, and writes the model file only when training completed (to a
// temporary file renamed into place), so a cancelled or failed run leaves
// no partial model. Signals arrive on the owner's thread, throttled.
#pragma once

#include <QList>
#include <QObject>
#include <QString>

#include "eval/pipeline.hpp"
#include "presenters/background_job.hpp"

namespace hydrocast::ui {

struct TrainingRequest {
  QString campaign;  ///< campaign file (.hcdb)
  QString model;     ///< model file to write (.json)
  eval::TrainOptions options;
};

class TrainingRun : public QObject {
  Q_OBJECT
 public:
  explicit TrainingRun(QObject* parent = nullptr);
  /// Cancels a running training and waits for its thread (BackgroundJob).
  ~TrainingRun() override = default;
  /// Starts training; false (and failed()) if one is running already.
  bool start(const TrainingRequest& request);
  /// Asks the running training to stop at its next progress point.
  void cancel() { job_.cancel(); }
  bool running() const { return job_.running(); }

 signals:
  /// fraction 0..1 of the whole run, what it is doing, and the estimated
  /// seconds left (negative while unknown).
  void progress(double fraction, const QString& what, double eta_s);
  /// One (candidate, fold) task of a node search finished.
  void cvTask(const QString& stage, const QList<int>& hidden, int fold, double score);
  /// The model file is written; `summary` is the training summary (JSON text).
  void finished(const QString& model, const QString& summary, double seconds);
  void failed(const QString& message);
  void cancelled();

 private:
  BackgroundJob job_;
};

}  // namespace hydrocast::ui
