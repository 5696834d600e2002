// SPDX-License-Identifier: GPL-3.0-or-later
// The results view (docs/gui.md, "Results view"): a model judged on its
// campaign's test strokes, shown as the report's sections (report/report.hpp,
// the same numbers as `hydrocast-cli evaluate`): predicted against measured
// displacement, error scatter, regimes, the metrics of every model and
// baseline, robustness, runtime and lead time, the rig engineer's
// characteristic plots; and the exports (weights, data, report).
#pragma once

#include "settings/units.hpp"

#include <QWidget>
#include <memory>

#include "presenters/background_job.hpp"
#include "report/report.hpp"

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QProgressBar;
class QPushButton;
class QScrollArea;
class QTableWidget;
class QVBoxLayout;

namespace hydrocast::ui {

class ChartView;

class ResultsView : public QWidget {
  Q_OBJECT
 public:
  explicit ResultsView(QWidget* parent = nullptr);
  ~ResultsView() override;
  void setCampaign(const QString& path);
  void setModel(const QString& path);
  QString model() const;
  /// Optional `hydrocast-cli position --json` results shown with the report.
  void setPositioning(const QString& path);
  QString campaign() const { return campaign_; }
  /// The units the charts' pressure axes are shown in.
  void setUnits(const Units& u);
  /// Evaluates the model on the campaign off the GUI thread.
  void evaluate();
  /// The report last shown (null before the first evaluation).
  const report::Report* shown() const { return report_.get(); }
  const std::vector<QTableWidget*>& tables() const { return tables_; }
  const std::vector<ChartView*>& charts() const { return charts_; }
  /// The curves section's stroke picker: every test stroke, ordered by load, flow, temperature or
  /// scenario; the chosen one's curves are drawn in pickedCurve() and pickedError().
  QComboBox* strokePicker() const { return stroke_pick_; }
  QComboBox* strokeOrder() const { return stroke_order_; }
  /// The chosen stroke's phases (item 0: the whole stroke); a phase zooms both curves to its time span.
  QComboBox* strokePhase() const { return stroke_phase_; }
  ChartView* pickedCurve() const { return picked_curve_; }
  ChartView* pickedError() const { return picked_error_; }
  QPushButton* evaluateButton() const { return evaluate_; }
  QLabel* statusLabel() const { return status_; }
  BackgroundJob& job() { return job_; }

  /// The exports, blocking until written (the GUI uses them through the
  /// buttons, which run them off the GUI thread). Each returns the files written.
  std::vector<QString> exportWeights(const QString& dir, const QString& format);
  QString exportData(const QString& csv);
  QString exportReport(const QString& file);

 signals:
  void shownChanged();

 private:
  void showReport(std::shared_ptr<report::Report> r);
  void clearContent();
  void fillStrokePicker();
  void showPickedStroke();
  void showPickedPhase();
  void runExport(const QString& what, std::function<QString()> work);
  QString campaign_;
  QLineEdit* model_edit_ = nullptr;
  QLineEdit* positioning_edit_ = nullptr;
  QPushButton* evaluate_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* export_weights_ = nullptr;
  QPushButton* export_data_ = nullptr;
  QPushButton* export_report_ = nullptr;
  QProgressBar* bar_ = nullptr;
  QLabel* status_ = nullptr;
  QListWidget* sections_ = nullptr;
  QScrollArea* scroll_ = nullptr;
  QWidget* content_ = nullptr;
  QVBoxLayout* content_layout_ = nullptr;
  std::vector<QWidget*> section_boxes_;
  std::vector<QTableWidget*> tables_;
  std::vector<ChartView*> charts_;
  QComboBox* stroke_pick_ = nullptr;
  QComboBox* stroke_order_ = nullptr;
  QComboBox* stroke_phase_ = nullptr;
  static QString phase_name(Phase p);
  ChartView* picked_curve_ = nullptr;
  ChartView* picked_error_ = nullptr;
  Units units_;
  std::shared_ptr<report::Report> report_;
  BackgroundJob job_;
  std::atomic<double> progress_{0.0};
};

}  // namespace hydrocast::ui
