// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFrame>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QShortcut>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>
#include <fstream>
#include <utility>

#include "data/csv.hpp"
#include "io/replay_source.hpp"
#include "io/source.hpp"
#include "io/text_stream_source.hpp"
#include "plot/chart_view.hpp"
#include "predict/model_file.hpp"
#include "presenters/experiment_run.hpp"
#include "settings/theme.hpp"
#include "sources/io_source.hpp"
#include "widgets/acceptance_dialog.hpp"
#include "widgets/experiment_wizard.hpp"
#include "widgets/help.hpp"
#include "widgets/import_dialog.hpp"
#include "widgets/live_view.hpp"
#include "widgets/preferences_dialog.hpp"
#include "widgets/resources.hpp"
#include "widgets/results_view.hpp"
#include "widgets/source_dialog.hpp"
#include "widgets/training_view.hpp"
#include "widgets/trend_dialog.hpp"

namespace hydrocast::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), safety_(rig::default_rig()) {
  init_resources();
  setWindowTitle(tr("HydroCast"));
  setWindowIcon(QIcon(QStringLiteral(":/icons/hydrocast.svg")));
  proxy_.setSourceModel(&events_);
  buildUi();
  connect(&safety_, &SafetyMonitor::eventLogged, this, &MainWindow::logEvent);
  connect(&safety_, &SafetyMonitor::levelChanged, this, [this](SafetyMonitor::Level l, const QString& m) {
    if (l == SafetyMonitor::Level::normal) {
      safety_label_->setText(tr("Limits OK"));
      safety_label_->setStyleSheet(tone_style(Tone::ok));
    } else {
      safety_label_->setText((l == SafetyMonitor::Level::alarm ? tr("ALARM: %1") : tr("Warning: %1")).arg(m));
      safety_label_->setStyleSheet(
          l == SafetyMonitor::Level::alarm
              ? QStringLiteral("color: white; background: #b01010; font-weight: bold;")
              : tone_style(Tone::warning) + QStringLiteral(" font-weight: bold;"));
    }
  });
  applySource(settings_.source());
  live_->setUnits(settings_.display().units());
  results_->setUnits(settings_.display().units());
  const QByteArray g = settings_.windowGeometry();
  if (!g.isEmpty())
    restoreGeometry(g);
  else
    resize(1400, 900);
  restoreState(settings_.windowState());
  if (auto* split = findChild<QSplitter*>(QStringLiteral("main-splitter")))
    split->restoreState(settings_.splitterState());
  refreshTitle();
}

MainWindow::~MainWindow() {
  if (wizard_) delete wizard_.data();
  // an acceptance dialog still open ends its run (and gives its port back) while this window is whole
  for (auto* d : findChildren<AcceptanceDialog*>()) delete d;
  if (source_) source_->stop();
}

void MainWindow::buildUi() {
  auto* file = menuBar()->addMenu(tr("&Campaign"));
  file->addAction(tr("&New campaign\u2026"), QKeySequence::New, this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("New campaign"), QDir::homePath(),
                                                   tr("HydroCast campaigns (*.hcdb)"));
    if (!f.isEmpty()) newCampaign(f.endsWith(QLatin1String(".hcdb")) ? f : f + QStringLiteral(".hcdb"));
  });
  file->addAction(tr("&Open campaign\u2026"), QKeySequence::Open, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Open campaign"), QDir::homePath(),
                                                   tr("HydroCast campaigns (*.hcdb)"));
    if (!f.isEmpty()) openCampaign(f);
  });
  recent_menu_ = file->addMenu(tr("Open &recent"));
  file->addAction(tr("&Import data\u2026"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_I), this,
                  [this] { openImport(); });
  file->addAction(tr("&Export data and event log\u2026"), this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Export to folder"));
    if (!d.isEmpty()) exportCampaign(d);
  });
  file->addSeparator();
  file->addAction(tr("&Seal wear across campaigns\u2026"), this, [this] {
    auto* d = new TrendDialog(this);
    d->setAttribute(Qt::WA_DeleteOnClose);
    d->chart()->setUnits(settings_.display().units());
    d->show();
  });
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
  auto* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(tr("&Preferences\u2026"), QKeySequence::Preferences, this, [this] {
    PreferencesDialog d(settings_.display(), this);
    if (d.exec() == QDialog::Accepted) applyDisplay(d.settings());
  });
  auto* src = menuBar()->addMenu(tr("&Source"));
  src->addAction(tr("Data &source and settings\u2026"), this, [this] {
    SourceDialog d(initial_source(settings_), this);  // without a choice yet: the last working link
    if (d.exec() == QDialog::Accepted) {
      settings_.setSource(d.settings());
      applySource(d.settings());
    }
  });
  auto* run = menuBar()->addMenu(tr("&Run"));
  run->setObjectName(QStringLiteral("run-menu"));
  run->addAction(tr("&Experiment wizard\u2026"), this, [this] { openWizard(false); });
  run->addAction(tr("&Acceptance test\u2026"), this, [this] {
    auto* d = new AcceptanceDialog(campaign_ ? campaign_->rig() : rig::default_rig(), this);
    d->setAttribute(Qt::WA_DeleteOnClose);
    // the app's serial data source is offered (and chosen): the plan runs on the rig behind it
    const SourceSettings s = settings_.source();
    if (s.kind == QLatin1String("serial") && !s.serial_port.isEmpty())
      d->offerLink({AcceptanceLink::Kind::serial_line, s.serial_port, s.serial_baud, 0});
    else if (s.kind == QLatin1String("modbus-rtu") && !s.modbus_port.isEmpty())
      d->offerLink({AcceptanceLink::Kind::modbus_rtu, s.modbus_port, s.modbus_baud, s.modbus_unit});
    connect(d, &AcceptanceDialog::portClaimed, this, &MainWindow::onPortClaimed);
    d->show();
  });
  record_action_ = run->addAction(tr("&Manual recording"));
  record_action_->setCheckable(true);
  connect(record_action_, &QAction::toggled, this, &MainWindow::toggleManualRecording);
  auto* estop_action = run->addAction(tr("Emergency &stop"));
  estop_action->setShortcut(QKeySequence(Qt::Key_F12));
  estop_action->setShortcutContext(Qt::ApplicationShortcut);
  connect(estop_action, &QAction::triggered, this, [this] { emergencyStop(tr("emergency stop key")); });
  addAction(estop_action);

  auto* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&User guide"), QKeySequence::HelpContents, this, [this] {
    auto* d = new UserGuideDialog(this);
    d->setAttribute(Qt::WA_DeleteOnClose);
    d->show();
  });
  help->addAction(tr("&Keyboard shortcuts"), this, [this] {
    QMessageBox box(this);
    box.setWindowTitle(tr("Keyboard shortcuts"));
    box.setText(shortcut_lines(*this).join(QLatin1Char('\n')));
    box.exec();
  });
  help->addAction(tr("&Report a problem"), this, [this] {
    QGuiApplication::clipboard()->setText(problem_report(events_));
    statusBar()->showMessage(tr("Version, platform and the last event-log lines copied to the clipboard."),
                             8000);
  });
  help->addAction(tr("&About HydroCast"), this,
                  [this] { QMessageBox::about(this, tr("About HydroCast"), about_html()); });

  auto* tb = addToolBar(tr("Main"));
  tb->setObjectName(QStringLiteral("main-toolbar"));
  tb->setMovable(false);
  tb->addAction(tr("Experiment wizard"), this, [this] { openWizard(false); });
  tb->addAction(record_action_);
  estop_ = new QPushButton(tr("EMERGENCY STOP (F12)"), this);
  estop_->setStyleSheet(
      QStringLiteral("QPushButton { background: #c0141a; color: white; font-weight: bold;"
                     " padding: 6px 18px; border-radius: 4px; }"));
  connect(estop_, &QPushButton::clicked, this, [this] { emergencyStop(tr("emergency stop button")); });
  auto* spacer = new QWidget(this);
  spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  tb->addWidget(spacer);
  tb->addWidget(estop_);

  auto* central = new QWidget(this);
  auto* v = new QVBoxLayout(central);
  v->setContentsMargins(4, 4, 4, 4);
  banner_ = new QFrame(central);
  banner_->setStyleSheet(
      QStringLiteral("QFrame { background: #fff4d0; border: 1px solid #d0a000; color: #3d2e00; }"));
  auto* bl = new QHBoxLayout(banner_);
  banner_text_ = new QLabel(banner_);
  auto* resume = new QPushButton(tr("Resume run"), banner_);
  resume->setObjectName(QStringLiteral("resume-button"));
  connect(resume, &QPushButton::clicked, this, [this] { openWizard(true); });
  bl->addWidget(banner_text_, 1);
  bl->addWidget(resume);
  banner_->hide();
  v->addWidget(banner_);

  auto* split = new QSplitter(Qt::Vertical, central);
  split->setObjectName(QStringLiteral("main-splitter"));
  live_ = new LiveView(split);
  // a mark dropped in the live view goes into the event log (and the campaign's, when one is open)
  connect(live_, &LiveView::marked, this, [this](double t, const QString& label) {
    logEvent(io::make_event(t, QStringLiteral("mark"), label));
    statusBar()->showMessage(tr("%1 at %2 s").arg(label, QLocale().toString(t, 'f', 3)), 4000);
  });
  if (auto* run = findChild<QMenu*>(QStringLiteral("run-menu"))) {
    run->addSeparator();
    run->addAction(live_->pauseAction());
    run->addAction(live_->markAction());
  }
  tabs_ = new QTabWidget(split);
  stroke_view_ = new QTableView(tabs_);
  stroke_view_->setModel(&strokes_);
  // columns as wide as their titles and values (the German titles are longer)
  stroke_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  stroke_view_->horizontalHeader()->setStretchLastSection(true);
  stroke_view_->verticalHeader()->setVisible(false);
  stroke_view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  tabs_->addTab(stroke_view_, tr("Strokes"));
  log_page_ = new QWidget(tabs_);
  auto* ll = new QVBoxLayout(log_page_);
  auto* fl = new QHBoxLayout();
  kind_filter_ = new QComboBox(log_page_);
  kind_filter_->addItem(tr("All kinds"), QString());
  // the stable kind strings of the event log as data, translated names as labels
  const std::pair<const char*, QString> kinds[] = {{"setpoint", tr("setpoint")}, {"command", tr("command")},
                                                   {"confirm", tr("confirm")},   {"alarm", tr("alarm")},
                                                   {"link", tr("link")},         {"info", tr("info")}};
  for (const auto& [k, label] : kinds) kind_filter_->addItem(label, QString::fromLatin1(k));
  text_filter_ = new QLineEdit(log_page_);
  text_filter_->setPlaceholderText(tr("Filter messages\u2026"));
  text_filter_->setClearButtonEnabled(true);
  fl->addWidget(new QLabel(tr("Show:"), log_page_));
  fl->addWidget(kind_filter_);
  fl->addWidget(text_filter_, 1);
  ll->addLayout(fl);
  log_view_ = new QTableView(log_page_);
  log_view_->setModel(&proxy_);
  log_view_->horizontalHeader()->setStretchLastSection(true);
  log_view_->setColumnWidth(EventLogModel::kDeviceTime, 120);
  log_view_->setColumnWidth(EventLogModel::kWallTime, 220);
  log_view_->verticalHeader()->setDefaultSectionSize(22);
  log_view_->verticalHeader()->setVisible(false);
  ll->addWidget(log_view_);
  connect(kind_filter_, &QComboBox::currentIndexChanged, this, [this] {
    const QString k = kind_filter_->currentData().toString();
    proxy_.setKinds(k.isEmpty() ? QSet<QString>{} : QSet<QString>{k});
  });
  connect(text_filter_, &QLineEdit::textChanged, &proxy_, &EventFilterProxy::setText);
  tabs_->addTab(log_page_, tr("Event log"));
  split->addWidget(live_);
  split->addWidget(tabs_);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 1);
  views_ = new QTabWidget(central);
  views_->setObjectName(QStringLiteral("main-views"));
  views_->setDocumentMode(true);
  views_->addTab(split, tr("Rig"));
  training_ = new TrainingView(views_);
  views_->addTab(training_, tr("Training"));
  results_ = new ResultsView(views_);
  results_->setModel(settings_.lastModel());
  if (QFileInfo::exists(settings_.lastModel())) loadLiveModel(settings_.lastModel());
  if (QFileInfo::exists(settings_.lastDelayMap())) {
    const QString err = live_->loadDelayMap(settings_.lastDelayMap());
    if (!err.isEmpty()) statusBar()->showMessage(tr("Stopping-delay map not loaded: %1").arg(err), 10000);
  }
  connect(live_, &LiveView::delayMapChanged, this,
          [this](const QString& path) { settings_.setLastDelayMap(path); });
  views_->addTab(results_, tr("Results"));
  connect(training_, &TrainingView::modelTrained, this, [this](const QString& path) {
    results_->setModel(path);
    settings_.setLastModel(path);
    loadLiveModel(path);
  });
  connect(results_, &ResultsView::shownChanged, this, [this] {
    settings_.setLastModel(results_->model());
    loadLiveModel(results_->model());
  });
  v->addWidget(views_, 1);
  setCentralWidget(central);

  link_label_ = new QLabel(tr("No source"), this);
  safety_label_ = new QLabel(tr("Limits OK"), this);
  campaign_label_ = new QLabel(tr("No campaign"), this);
  statusBar()->addWidget(campaign_label_, 1);
  statusBar()->addPermanentWidget(safety_label_);
  statusBar()->addPermanentWidget(link_label_);
  rebuildRecent();
}

QWidget* MainWindow::resumeBanner() const { return banner_; }
ExperimentWizard* MainWindow::wizard() const { return wizard_.data(); }

void MainWindow::rebuildRecent() {
  recent_menu_->clear();
  for (const QString& p : settings_.recentCampaigns())
    recent_menu_->addAction(p, this, [this, p] { openCampaign(p); });
  recent_menu_->setEnabled(!recent_menu_->isEmpty());
}

void MainWindow::refreshTitle() {
  training_->setCampaign(campaign_ ? campaign_->path() : QString());
  results_->setCampaign(campaign_ ? campaign_->path() : QString());
  setWindowTitle(campaign_ ? tr("HydroCast \u2013 %1").arg(campaign_->title()) : tr("HydroCast"));
  if (!campaign_) {
    campaign_label_->setText(tr("No campaign open"));
    banner_->hide();
    return;
  }
  const int n = static_cast<int>(campaign_->protocol().matrix().size());
  int complete = 0;
  for (const Stroke& s : strokes_.strokes()) complete += s.status == StrokeStatus::complete ? 1 : 0;
  campaign_label_->setText(tr("Campaign %1: %2 strokes stored, %3 complete, matrix of %4 conditions")
                               .arg(campaign_->path())
                               .arg(strokes_.rowCount())
                               .arg(complete)
                               .arg(n));
  const bool show = campaign_->interrupted() && !(wizard_ && wizard_->run() && !wizard_->run()->paused());
  if (show)
    banner_text_->setText(tr("The run of this campaign was interrupted. It resumes at condition %1 of %2.")
                              .arg(campaign_->resumeIndex() + 1)
                              .arg(n));
  banner_->setVisible(show);
}

void MainWindow::refreshStrokes() {
  strokes_.setStrokes(campaign_ ? campaign_->store().strokes(false) : std::vector<Stroke>{});
  refreshTitle();
}

bool MainWindow::newCampaign(const QString& path) {
  try {
    closeCampaign();
    campaign_ = Campaign::create(path.toStdString(), rig::default_rig(), rig::paper_protocol());
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("New campaign"),
                         tr("Cannot create %1: %2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
  settings_.addRecentCampaign(path);
  rebuildRecent();
  events_.setEvents({});
  safety_.setLimits(campaign_->rig().max_pressure_alarm, campaign_->rig().max_temperature_alarm);
  refreshStrokes();
  return true;
}

ImportDialog* MainWindow::openImport() {
  auto* d = new ImportDialog(campaign_ ? campaign_->path() : QString(), this);
  d->setAttribute(Qt::WA_DeleteOnClose);
  connect(d, &ImportDialog::imported, this, [this](const QString& path, const QString& summary) {
    if (campaign_ && QFileInfo(campaign_->path()) == QFileInfo(path))
      refreshStrokes();
    else
      openCampaign(path);
    logEvent(io::make_event(kNaN, QStringLiteral("import"), summary));
  });
  d->show();
  return d;
}

bool MainWindow::openCampaign(const QString& path) {
  try {
    closeCampaign();
    campaign_ = Campaign::open(path.toStdString());
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Open campaign"),
                         tr("Cannot open %1: %2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
  settings_.addRecentCampaign(path);
  rebuildRecent();
  events_.setEvents(campaign_->store().events());
  safety_.setLimits(campaign_->rig().max_pressure_alarm, campaign_->rig().max_temperature_alarm);
  refreshStrokes();
  return true;
}

bool MainWindow::reopenLastCampaign() {
  for (const QString& p : settings_.recentCampaigns())
    if (QFileInfo::exists(p)) return openCampaign(p);
  return false;
}

void MainWindow::closeCampaign() {
  if (wizard_) {
    wizard_->close();
    delete wizard_.data();
  }
  if (record_action_->isChecked()) record_action_->setChecked(false);
  campaign_.reset();
  strokes_.setStrokes({});
  refreshTitle();
}

void MainWindow::applySource(const SourceSettings& s) {
  if (wizard_ && wizard_->run() && !wizard_->run()->finished())
    wizard_->run()->pause(tr("the data source was changed"));
  if (source_) source_->stop();
  live_->setSource(nullptr);
  safety_.setSource(nullptr);
  source_.reset();
  const rig::RigConfig rig = campaign_ ? campaign_->rig() : rig::default_rig();
  if (s.kind == QLatin1String("replay") && !s.replay_file.isEmpty()) {
    // a campaign file played on one continuous clock, looped, as a live view of it (io::ReplaySource)
    io::ReplayOptions o;
    o.loop = true;
    o.continuous_clock = true;
    source_ = std::make_unique<IoSource>(std::make_unique<io::ReplaySource>(s.replay_file.toStdString(), o),
                                         tr("Replay of %1").arg(s.replay_file), false);
  } else if (const auto link = link_of(s)) {
    // a device on a serial port or on the network, built by io::open_link from one settings record; the line
    // protocol and the simulated rig's Modbus map take the operator's set points (docs/acquisition.md)
    const QString name = source_name(s);
    try {
      auto src = std::make_unique<IoSource>(io::open_link(*link), name, io::takes_commands(*link));
      settings_.rememberWhenUp(src->source(), *link);  // offered first when no source is chosen
      source_ = std::move(src);
    } catch (const std::exception& e) {
      statusBar()->showMessage(tr("%1 not started: %2").arg(name, QString::fromUtf8(e.what())), 10000);
    }
  }
  if (!source_) {
    if (s.kind != QLatin1String("simulated") && s.kind != QLatin1String("replay"))
      statusBar()->showMessage(tr("No port chosen for the %1 source; using the simulated rig.").arg(s.kind),
                               8000);
    io::SimulatedOptions o;
    o.rig = rig;
    o.speed = s.sim_speed;
    source_ = simulated_rig(o);
  }
  live_->setSource(source_.get());
  safety_.setSource(source_.get());
  connect(source_.get(), &IoSource::healthChanged, this, &MainWindow::onHealth);
  connect(source_.get(), &IoSource::samplesReady, this, &MainWindow::onSamplesForRecording);
  connect(source_.get(), &IoSource::linkChanged, this, [this](bool up, const QString& why) {
    const Event e =
        io::make_event(kNaN, QStringLiteral("link"), up ? tr("link up") : tr("link lost: %1").arg(why));
    if (!(wizard_ && wizard_->run())) logEvent(e);  // the run logs its own link events
  });
  if (port_held_) return;  // started again when the acceptance test gives the port back
  source_->start();
  link_label_->setText(source_->name());
}

void MainWindow::onHealth(const LinkHealth& h) {
  const QString up =
      h.stats.counts_losses
          ? tr("Link up \u2013 %1 frames/s, %2 gaps (%3 lost), %4 reconnects")
                .arg(h.stats.frames_per_s, 0, 'f', 0)
                .arg(h.stats.gaps)
                .arg(h.stats.missing)
                .arg(h.stats.reconnects)
          : tr("Link up \u2013 %1 lines/s, lost lines not counted (no sequence column), %2 reconnects")
                .arg(h.stats.frames_per_s, 0, 'f', 0)
                .arg(h.stats.reconnects);
  link_label_->setText(h.up ? up : tr("LINK DOWN: %1").arg(h.reason));
  link_label_->setStyleSheet(h.up ? QString() : QStringLiteral("color: white; background: #b01010;"));
}

void MainWindow::onPortClaimed(bool held, const QString& port) {
  port_held_ = held;
  if (held) {
    if (wizard_ && wizard_->run() && !wizard_->run()->finished())
      wizard_->run()->pause(tr("the acceptance test holds the port"));
    if (source_) source_->stop();
    link_label_->setText(tr("%1: held by the acceptance test").arg(port));
    logEvent(io::make_event(kNaN, QStringLiteral("link"), tr("acceptance test on %1").arg(port)));
  } else {
    if (source_) {
      source_->start();
      link_label_->setText(source_->name());
    }
    logEvent(io::make_event(kNaN, QStringLiteral("link"), tr("acceptance test released %1").arg(port)));
  }
}

void MainWindow::logEvent(const Event& e) {
  if (campaign_) campaign_->store().log_event(e);
  events_.append(e);
}

ExperimentWizard* MainWindow::openWizard(bool resume) {
  if (!campaign_) {
    const QString def = QDir::temp().filePath(QStringLiteral("hydrocast-campaign.hcdb"));
    const QString f = QFileDialog::getSaveFileName(this, tr("New campaign for the experiment"), def,
                                                   tr("HydroCast campaigns (*.hcdb)"));
    if (f.isEmpty() || !newCampaign(f)) return nullptr;
  }
  if (wizard_) {
    wizard_->raise();
    return wizard_;
  }
  wizard_ = new ExperimentWizard(*campaign_, *source_, resume, this);
  wizard_->setAttribute(Qt::WA_DeleteOnClose);
  connect(wizard_, &ExperimentWizard::runCreated, this, [this](ExperimentRun* run) {
    connect(run, &ExperimentRun::eventLogged, this, [this](const Event& e) { events_.append(e); });
    connect(run, &ExperimentRun::strokeStored, this, [this] { refreshStrokes(); });
    connect(run, &ExperimentRun::changed, this, [this] { refreshTitle(); });
    connect(&safety_, &SafetyMonitor::emergencyStopped, run, &ExperimentRun::onEmergencyStop);
  });
  connect(wizard_, &QObject::destroyed, this, [this] { refreshStrokes(); });
  wizard_->show();
  refreshTitle();
  return wizard_;
}

void MainWindow::applyDisplay(const DisplaySettings& d) {
  const DisplaySettings before = settings_.display();
  settings_.setDisplay(d);
  if (d.theme != before.theme) apply_theme(d.theme);
  live_->setUnits(d.units());
  results_->setUnits(d.units());
  if (d.language != before.language)
    statusBar()->showMessage(tr("The new language applies when HydroCast is started again."), 8000);
}

void MainWindow::emergencyStop(const QString& why) { safety_.emergencyStop(why); }

bool MainWindow::exportCampaign(const QString& dir) {
  if (!campaign_) return false;
  const QString base = QFileInfo(campaign_->path()).completeBaseName();
  std::ofstream data(QDir(dir).filePath(base + QStringLiteral(".csv")).toStdString());
  std::ofstream log(QDir(dir).filePath(base + QStringLiteral("-events.csv")).toStdString());
  if (!data || !log) return false;
  export_csv(campaign_->store(), data);
  write_events_csv(campaign_->store().events(), log);
  statusBar()->showMessage(tr("Exported %1 and its event log to %2").arg(base, dir), 5000);
  return static_cast<bool>(data) && static_cast<bool>(log);
}

void MainWindow::toggleManualRecording(bool on) {
  if (on) {
    if (!campaign_) {
      record_action_->setChecked(false);
      statusBar()->showMessage(tr("Open or create a campaign to record."), 5000);
      return;
    }
    Condition c;  // manual: index -1
    manual_samples_.clear();
    manual_stroke_ = campaign_->store().begin_stroke(c, source_ ? 0.0 : 0.0);
    Event e;
    e.kind = "info";
    e.message = tr("manual recording started (stroke %1)").arg(*manual_stroke_).toStdString();
    logEvent(e);
  } else if (manual_stroke_ && campaign_) {
    CampaignStore::Transaction tx(campaign_->store());
    campaign_->store().append_samples(*manual_stroke_, manual_samples_);
    campaign_->store().finish_stroke(*manual_stroke_, StrokeStatus::complete, {});
    tx.commit();
    Event e;
    e.kind = "info";
    e.message = tr("manual recording stopped: %1 samples").arg(manual_samples_.size()).toStdString();
    logEvent(e);
    manual_stroke_.reset();
    manual_samples_.clear();
  }
  refreshStrokes();
}

void MainWindow::onSamplesForRecording(const io::SampleBatch& b) {
  if (manual_stroke_) manual_samples_.insert(manual_samples_.end(), b.samples.begin(), b.samples.end());
}

void MainWindow::closeEvent(QCloseEvent* e) {
  settings_.setWindowGeometry(saveGeometry());
  settings_.setWindowState(saveState());
  if (auto* split = findChild<QSplitter*>(QStringLiteral("main-splitter")))
    settings_.setSplitterState(split->saveState());
  if (wizard_ && wizard_->run() && !wizard_->run()->finished())
    wizard_->run()->pause(tr("HydroCast was closed"));
  e->accept();
}

bool MainWindow::loadLiveModel(const QString& path) {
  if (path.isEmpty()) {
    live_->setModel(nullptr);
    return false;
  }
  try {
    auto m = std::make_shared<predict::Model>(predict::load_model(path.toStdString()));
    live_->setModel(std::move(m));
    statusBar()->showMessage(tr("Live view predicts with %1").arg(path), 6000);
    return true;
  } catch (const std::exception& e) {
    live_->setModel(nullptr);
    statusBar()->showMessage(tr("Model %1 not loaded: %2").arg(path, QString::fromUtf8(e.what())), 10000);
    return false;
  }
}

}  // namespace hydrocast::ui
