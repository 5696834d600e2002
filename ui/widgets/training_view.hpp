// SPDX-License-Identifier: GPL-3.0-or-later
// The training view (docs/gui.md, "Training view"): data, split, folds, node
// ranges per stage, pick rule and trainer; training off the GUI thread with
// progress, ETA and cancel; the CV curves (paper Figs. 8, 9, 13) and the
// stage-2 pair map (Table 1) drawn as they fill in.
#pragma once

#include <QWidget>

#include "presenters/cv_curves.hpp"
#include "presenters/training_run.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace hydrocast::ui {

class ChartView;

class TrainingView : public QWidget {
  Q_OBJECT
 public:
  explicit TrainingView(QWidget* parent = nullptr);
  ~TrainingView() override;
  /// The campaign to train on (the main window's open campaign).
  void setCampaign(const QString& path);
  void setModelPath(const QString& path);
  QString modelPath() const;
  /// The options the form describes (what Train would run).
  TrainingRequest request() const;
  TrainingRun& run() { return run_; }
  const CvCurves& curves() const { return curves_; }
  ChartView* curvePlot() const { return curve_plot_; }
  ChartView* pairPlot() const { return pair_plot_; }
  QPushButton* trainButton() const { return train_; }
  QPushButton* cancelButton() const { return cancel_; }
  QComboBox* searchBox() const { return search_; }
  QComboBox* presetBox() const { return preset_; }
  QLabel* statusLabel() const { return status_; }

 public slots:
  void startTraining();

 signals:
  /// A model file was written by a completed training.
  void modelTrained(const QString& path);

 private:
  void refreshCharts(const std::vector<int>& pick2 = {});
  void setRunning(bool running);
  QString campaign_;
  TrainingRun run_;
  CvCurves curves_;
  QLabel* campaign_label_ = nullptr;
  QLineEdit* model_edit_ = nullptr;
  QComboBox* search_ = nullptr;
  QComboBox* preset_ = nullptr;
  QComboBox* pick_ = nullptr;
  QSpinBox* folds_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QDoubleSpinBox* horizon_ = nullptr;
  QSpinBox* history_ = nullptr;
  QComboBox* stage2_target_ = nullptr;
  QComboBox* stage2_weights_ = nullptr;
  QComboBox* single_inputs_ = nullptr;
  QComboBox* flow_target_ = nullptr;  ///< stage 1's target (eval::FlowTarget)
  QComboBox* residual_ = nullptr;
  QSpinBox* lo_[3] = {nullptr, nullptr, nullptr};
  QSpinBox* hi_[3] = {nullptr, nullptr, nullptr};
  QPushButton* train_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QProgressBar* bar_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* picks_ = nullptr;
  ChartView* curve_plot_ = nullptr;
  ChartView* pair_plot_ = nullptr;
  bool charts_dirty_ = false;
};

}  // namespace hydrocast::ui
