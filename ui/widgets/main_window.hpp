// SPDX-License-Identifier: GPL-3.0-or-later
// HydroCast's main window: campaigns (new, open, recent, resume an
// interrupted run), the data source and its settings, the live view, the
// stroke list, the event log, the emergency stop and the link health in the
// status bar. Logic lives in the presenters and models; this wires them.
#pragma once

#include <QMainWindow>
#include <QPointer>
#include <memory>
#include <optional>
#include <vector>

#include "models/event_log_model.hpp"
#include "models/stroke_list_model.hpp"
#include "presenters/campaign.hpp"
#include "presenters/safety_monitor.hpp"
#include "settings/app_settings.hpp"
#include "sources/io_source.hpp"

class QLabel;
class QLineEdit;
class QComboBox;
class QMenu;
class QTableView;
class QTabWidget;
class QFrame;
class QPushButton;
class QAction;

namespace hydrocast::ui {

class ImportDialog;

class LiveView;
class TrainingView;
class ResultsView;
class ExperimentWizard;
class ExperimentRun;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  bool newCampaign(const QString& path);
  bool openCampaign(const QString& path);
  /// Opens the campaign used last (the first recent one that still exists); false when there is none.
  /// The app does this at start (hydrocast --no-reopen does not).
  bool reopenLastCampaign();
  /// Campaign -> Import data...: the import dialog, into the open campaign (or one chosen there).
  ImportDialog* openImport();
  void closeCampaign();
  /// Replaces the data source according to the settings.
  void applySource(const SourceSettings& s);
  ExperimentWizard* openWizard(bool resume);
  void emergencyStop(const QString& why);
  bool exportCampaign(const QString& dir);
  /// Stores the display settings and applies units and theme at once (the
  /// language when HydroCast next starts).
  void applyDisplay(const DisplaySettings& d);
  AppSettings& settings() { return settings_; }

  Campaign* campaign() const { return campaign_.get(); }
  IoSource* source() const { return source_.get(); }
  SafetyMonitor& safety() { return safety_; }
  LiveView* liveView() const { return live_; }
  ExperimentWizard* wizard() const;
  QTabWidget* tabs() const { return tabs_; }
  /// The main views: the rig (live view, strokes, event log), training, results.
  QTabWidget* views() const { return views_; }
  TrainingView* trainingView() const { return training_; }
  ResultsView* resultsView() const { return results_; }
  /// Loads a model file for the live view's prediction overlay (false, with
  /// the reason in the status bar, if it does not load).
  bool loadLiveModel(const QString& path);
  QWidget* eventLogPage() const { return log_page_; }
  QWidget* resumeBanner() const;
  QPushButton* emergencyButton() const { return estop_; }
  StrokeListModel& strokeModel() { return strokes_; }
  EventLogModel& eventModel() { return events_; }
  EventFilterProxy& eventFilter() { return proxy_; }
  QLabel* linkLabel() const { return link_label_; }

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void buildUi();
  void refreshStrokes();
  void refreshTitle();
  void rebuildRecent();
  void logEvent(const Event& e);
  void onPortClaimed(bool held, const QString& port);
  void onHealth(const LinkHealth& h);
  void toggleManualRecording(bool on);
  void onSamplesForRecording(const io::SampleBatch& b);

  AppSettings settings_;
  std::unique_ptr<Campaign> campaign_;
  std::unique_ptr<IoSource> source_;
  SafetyMonitor safety_;
  StrokeListModel strokes_;
  EventLogModel events_;
  EventFilterProxy proxy_;
  LiveView* live_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QTabWidget* views_ = nullptr;
  TrainingView* training_ = nullptr;
  ResultsView* results_ = nullptr;
  QWidget* log_page_ = nullptr;
  QTableView* stroke_view_ = nullptr;
  QTableView* log_view_ = nullptr;
  QComboBox* kind_filter_ = nullptr;
  QLineEdit* text_filter_ = nullptr;
  QFrame* banner_ = nullptr;
  QLabel* banner_text_ = nullptr;
  QPushButton* estop_ = nullptr;
  QLabel* link_label_ = nullptr;
  bool port_held_ = false;  ///< an acceptance test runs over the data source's port
  QLabel* safety_label_ = nullptr;
  QLabel* campaign_label_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QAction* record_action_ = nullptr;
  QPointer<ExperimentWizard> wizard_;
  std::optional<int64_t> manual_stroke_;
  std::vector<Sample> manual_samples_;
};

}  // namespace hydrocast::ui
