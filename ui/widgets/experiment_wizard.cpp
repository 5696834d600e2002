// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/experiment_wizard.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "numeric/units.hpp"
#include "presenters/campaign.hpp"
#include "presenters/experiment_run.hpp"
#include "presenters/matrix_text.hpp"
#include "settings/theme.hpp"
#include "sources/io_source.hpp"

namespace hydrocast::ui {

namespace {

QString step_text(const rig::Protocol& p, int n) {
  for (const auto& s : p.steps)
    if (s.number == n) return QString::fromStdString(s.text);
  return {};
}

QString duration(double s) {
  if (s < 0) return QObject::tr("unknown");
  const long t = std::lround(s);
  if (t >= 3600) return QObject::tr("%1 h %2 min").arg(t / 3600).arg((t / 60) % 60);
  if (t >= 60) return QObject::tr("%1 min %2 s").arg(t / 60).arg(t % 60);
  return QObject::tr("%1 s").arg(t);
}
}  // namespace

// --- checklists ---------------------------------------------------------------

ChecklistPage::ChecklistPage(const QString& title, const QString& protocol_text, const QStringList& items,
                             QWidget* parent)
    : QWizardPage(parent) {
  setTitle(title);
  setSubTitle(protocol_text);
  auto* lay = new QVBoxLayout(this);
  for (const QString& it : items) {
    auto* b = new QCheckBox(it, this);
    boxes_.append(b);
    lay->addWidget(b);
    connect(b, &QCheckBox::toggled, this, &QWizardPage::completeChanged);
  }
  lay->addStretch(1);
  auto* hint = new QLabel(tr("Tick every item when it is done on the rig."), this);
  hint->setForegroundRole(QPalette::PlaceholderText);  // grey in the light and the dark theme
  lay->addWidget(hint);
}

bool ChecklistPage::isComplete() const {
  for (const QCheckBox* b : boxes_)
    if (!b->isChecked()) return false;
  return true;
}

// --- matrix editor -----------------------------------------------------------

MatrixPage::MatrixPage(const rig::Protocol& defaults, QWidget* parent)
    : QWizardPage(parent), defaults_(defaults) {
  setTitle(tr("Test matrix"));
  setSubTitle(
      tr("Steps 4–10: relief valve 25 load pressures (inner loop), inlet flows, oil temperatures "
         "(outer loop). Lists and ranges start:step:end."));
  loads_ = new QLineEdit(this);
  flows_ = new QLineEdit(this);
  temps_ = new QLineEdit(this);
  v8_below_ = new QDoubleSpinBox(this);
  v8_below_->setRange(0.0, 20.0);
  v8_below_->setSingleStep(0.5);
  v8_below_->setSuffix(tr(" L/min"));
  v8_below_->setValue(3.0);
  count_ = new QLabel(this);
  QFont bf = count_->font();
  bf.setBold(true);
  count_->setFont(bf);
  error_ = new QLabel(this);
  error_->setStyleSheet(tone_style(Tone::error));
  preview_ = new QTableWidget(this);
  preview_->setColumnCount(5);
  preview_->setHorizontalHeaderLabels(
      {tr("#"), tr("Load (MPa)"), tr("Flow (L/min)"), tr("Set on"), tr("Oil (°C)")});
  preview_->verticalHeader()->setVisible(false);
  preview_->horizontalHeader()->setStretchLastSection(true);
  preview_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  auto* reset = new QPushButton(tr("Reset to protocol defaults"), this);
  connect(reset, &QPushButton::clicked, this, &MatrixPage::resetToDefaults);
  auto* form = new QFormLayout();
  form->addRow(tr("Load pressures (MPa):"), loads_);
  form->addRow(tr("Inlet flows (L/min):"), flows_);
  form->addRow(tr("Valve 8 alone below:"), v8_below_);
  form->addRow(tr("Oil temperatures (°C):"), temps_);
  auto* lay = new QVBoxLayout(this);
  lay->addLayout(form);
  auto* row = new QHBoxLayout();
  row->addWidget(count_, 1);
  row->addWidget(reset);
  lay->addLayout(row);
  lay->addWidget(error_);
  lay->addWidget(preview_, 1);
  for (QLineEdit* e : {loads_, flows_, temps_})
    connect(e, &QLineEdit::textChanged, this, &MatrixPage::update);
  connect(v8_below_, &QDoubleSpinBox::valueChanged, this, &MatrixPage::update);
  resetToDefaults();
}

void MatrixPage::resetToDefaults() {
  std::vector<double> l, f;
  double v8 = 0.0;
  for (double x : defaults_.loads) l.push_back(x / 1e6);
  for (const auto& s : defaults_.flows) {
    f.push_back(s.flow / kLmin);
    if (s.valve8_only) v8 = std::max(v8, s.flow / kLmin + 0.5);
  }
  v8_below_->setValue(v8);
  loads_->setText(QString::fromStdString(format_axis(l)));
  flows_->setText(QString::fromStdString(format_axis(f)));
  temps_->setText(QString::fromStdString(format_axis(defaults_.temperatures)));
  update();
}

rig::Protocol MatrixPage::protocol() const {
  rig::Protocol p = defaults_;
  const auto l = parse_axis(loads_->text().toStdString());
  const auto f = parse_axis(flows_->text().toStdString());
  const auto t = parse_axis(temps_->text().toStdString());
  if (!l || !f || !t) return p;
  p.loads.clear();
  p.flows.clear();
  for (double x : *l) p.loads.push_back(x * 1e6);
  for (double x : *f) p.flows.push_back({x * kLmin, x < v8_below_->value()});
  p.temperatures = *t;
  return p;
}

void MatrixPage::update() {
  std::string el, ef, et;
  const auto l = parse_axis(loads_->text().toStdString(), &el);
  const auto f = parse_axis(flows_->text().toStdString(), &ef);
  const auto t = parse_axis(temps_->text().toStdString(), &et);
  ok_ = l && f && t;
  QString err;
  if (!l)
    err = tr("Load pressures: %1").arg(QString::fromStdString(el));
  else if (!f)
    err = tr("Inlet flows: %1").arg(QString::fromStdString(ef));
  else if (!t)
    err = tr("Oil temperatures: %1").arg(QString::fromStdString(et));
  if (ok_) {
    for (double x : *l) ok_ = ok_ && x > 0 && x <= 25;
    for (double x : *f) ok_ = ok_ && x > 0 && x <= 20;
    if (!ok_) err = tr("Load pressures must lie in 0–25 MPa and flows in 0–20 L/min.");
  }
  error_->setText(err);
  if (ok_) {
    const auto m = protocol().matrix();
    count_->setText(tr("%1 conditions (%2 loads \u00d7 %3 flows \u00d7 %4 temperatures)")
                        .arg(m.size())
                        .arg(l->size())
                        .arg(f->size())
                        .arg(t->size()));
    const int rows = static_cast<int>(std::min<size_t>(m.size(), 500));
    preview_->setRowCount(rows);
    for (int r = 0; r < rows; ++r) {
      const Condition& c = m[static_cast<size_t>(r)];
      const QString cells[5] = {QString::number(c.index + 1), QString::number(c.load_pa / 1e6, 'f', 1),
                                QString::number(c.flow_m3s / kLmin, 'f', 1),
                                c.valve8_only ? tr("valve 8") : tr("throttle 9"),
                                QString::number(c.temp_c, 'f', 1)};
      for (int k = 0; k < 5; ++k) preview_->setItem(r, k, new QTableWidgetItem(cells[k]));
    }
  } else {
    count_->setText(tr("No valid matrix"));
    preview_->setRowCount(0);
  }
  emit completeChanged();
}

bool MatrixPage::isComplete() const { return ok_; }

// --- run ------------------------------------------------------------------------

RunPage::RunPage(QWidget* parent) : QWizardPage(parent) {
  setTitle(tr("Run"));
  setSubTitle(tr("Each condition: set, wait, extend and record, validate, retract, next."));
  header_ = new QLabel(this);
  instruction_ = new QLabel(this);
  instruction_->setWordWrap(true);
  QFont f = instruction_->font();
  f.setPointSizeF(f.pointSizeF() * 1.35);
  f.setBold(true);
  instruction_->setFont(f);
  instruction_->setMinimumHeight(60);
  watch_ = new QLabel(this);
  QFont wf = watch_->font();
  wf.setPointSizeF(wf.pointSizeF() * 1.2);
  watch_->setFont(wf);
  mark_ = new QLabel(this);
  mark_->setFont(f);
  mark_->setMinimumWidth(140);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  last_ = new QLabel(this);
  last_->setWordWrap(true);
  progress_ = new QProgressBar(this);
  progress_->setFormat(tr("%v of %m strokes"));
  eta_ = new QLabel(this);
  pause_ = new QPushButton(tr("Pause"), this);
  redo_ = new QPushButton(tr("Redo stroke"), this);
  skip_ = new QPushButton(tr("Skip condition"), this);
  confirm_ = new QPushButton(tr("Done \u2013 confirm"), this);
  auto* lay = new QVBoxLayout(this);
  lay->addWidget(header_);
  lay->addWidget(instruction_);
  auto* w = new QHBoxLayout();
  w->addWidget(watch_, 1);
  w->addWidget(mark_);
  lay->addLayout(w);
  lay->addWidget(confirm_);
  lay->addWidget(status_);
  lay->addWidget(last_);
  lay->addStretch(1);
  lay->addWidget(progress_);
  lay->addWidget(eta_);
  auto* b = new QHBoxLayout();
  b->addWidget(pause_);
  b->addWidget(redo_);
  b->addWidget(skip_);
  b->addStretch(1);
  lay->addLayout(b);
  connect(pause_, &QPushButton::clicked, this, [this] {
    if (!run_) return;
    if (run_->paused())
      run_->resume();
    else
      run_->pause(tr("paused by the operator"));
  });
  connect(redo_, &QPushButton::clicked, this, [this] {
    if (run_) run_->redo();
  });
  connect(skip_, &QPushButton::clicked, this, [this] {
    if (run_) run_->skip();
  });
  connect(confirm_, &QPushButton::clicked, this, [this] {
    if (run_) run_->confirm();
  });
}

void RunPage::attach(ExperimentRun* run) {
  run_ = run;
  connect(run_, &ExperimentRun::changed, this, &RunPage::refresh);
  connect(run_, &ExperimentRun::runFinished, this, &QWizardPage::completeChanged);
  refresh();
}

bool RunPage::isComplete() const { return run_ && run_->finished(); }

void RunPage::initializePage() {
  if (auto* w = qobject_cast<ExperimentWizard*>(wizard())) w->startRun();
}

void RunPage::refresh() {
  if (!run_) return;
  const auto c = run_->current();
  header_->setText(c ? tr("Condition %1 of %2: load %3 MPa, flow %4 L/min (%5), oil %6 °C")
                           .arg(c->index + 1)
                           .arg(run_->matrix().size())
                           .arg(c->load_pa / 1e6, 0, 'f', 1)
                           .arg(c->flow_m3s / kLmin, 0, 'f', 1)
                           .arg(c->valve8_only ? tr("valve 8") : tr("throttle 9"))
                           .arg(c->temp_c, 0, 'f', 1)
                     : QString());
  instruction_->setText(run_->instruction());
  const Watch w = run_->watch();
  const bool show = w.valid && !run_->paused() && !run_->finished();
  watch_->setText(show ? w.text() : QString());
  if (show) {
    const bool ok = w.in_tolerance();
    mark_->setText(ok ? tr("\u2714 in tolerance") : tr("\u2718 out of tolerance"));
    mark_->setStyleSheet(tone_style(ok ? Tone::ok : Tone::error));
  } else {
    mark_->clear();
  }
  confirm_->setVisible(run_->awaitingConfirmation());
  status_->setText(run_->paused() ? tr("Paused: %1").arg(run_->pauseReason()) : QString());
  status_->setStyleSheet(tone_style(Tone::error) + QStringLiteral(" font-weight: bold;"));
  last_->setText(run_->lastResult());
  progress_->setRange(0, std::max(1, run_->totalCount()));
  progress_->setValue(run_->doneCount());
  eta_->setText(run_->finished() ? tr("All conditions done.")
                                 : tr("Estimated time to the end: %1").arg(duration(run_->etaSeconds())));
  pause_->setText(run_->paused() ? tr("Resume") : tr("Pause"));
  pause_->setEnabled(!run_->finished());
  redo_->setEnabled(!run_->finished());
  skip_->setEnabled(!run_->finished());
}

// --- wizard ----------------------------------------------------------------------

ExperimentWizard::ExperimentWizard(Campaign& campaign, IoSource& source, bool resume, QWidget* parent)
    : QWizard(parent), campaign_(campaign), source_(source), resume_(resume) {
  setWindowTitle(tr("Experiment \u2013 %1").arg(campaign.title()));
  setWizardStyle(QWizard::ModernStyle);
  setOption(QWizard::NoBackButtonOnLastPage);
  setOption(QWizard::NoCancelButtonOnLastPage, false);
  const rig::Protocol& p = campaign.protocol();
  checks_[0] = new ChecklistPage(
      tr("Step 1: components"), step_text(p, 1),
      {tr("Components and connectors checked"), tr("Valves 8 and 9 open"), tr("Cylinder 12 retracted")});
  checks_[1] = new ChecklistPage(
      tr("Step 2: filling"), step_text(p, 2),
      {tr("Both relief valves released, pump 3 started"), tr("Relief valves 23 and 25 set to 12 MPa"),
       tr("Both cylinders extended and retracted several times (filled)")});
  checks_[2] = new ChecklistPage(tr("Step 3: sensors and DAQ"), step_text(p, 3),
                                 {tr("Sensors powered, DAQ connected"), tr("Relief valve 23 at 12 MPa"),
                                  tr("Every sensor answers (see the live view)")});
  matrix_ = new MatrixPage(p);
  runp_ = new RunPage();
  setPage(kStep1, checks_[0]);
  setPage(kStep2, checks_[1]);
  setPage(kStep3, checks_[2]);
  setPage(kMatrix, matrix_);
  setPage(kRun, runp_);
  if (resume) setStartId(kRun);
  resize(760, 600);
}

ExperimentWizard::~ExperimentWizard() = default;

void ExperimentWizard::startRun() {
  if (run_) return;
  if (!resume_) campaign_.setProtocol(matrix_->protocol());
  run_ = std::make_unique<ExperimentRun>(campaign_.store(), campaign_.rig(), campaign_.protocol(), source_);
  emit runCreated(run_.get());
  runp_->attach(run_.get());
  run_->start();
}

void ExperimentWizard::done(int result) {
  if (run_ && !run_->finished() && !run_->paused()) run_->pause(tr("the experiment wizard was closed"));
  QWizard::done(result);
}

}  // namespace hydrocast::ui
