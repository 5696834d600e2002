// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/acceptance_dialog.hpp"

#include <QComboBox>
#include <QDate>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QStandardPaths>
#include <QTableWidget>
#include <QVBoxLayout>
#include <set>

#include "report/certificate.hpp"
#include "report/report_writer.hpp"

namespace hydrocast::ui {

namespace {
enum Column { kStep = 0, kState, kValue, kLimit, kNote, kColumns };
}  // namespace

AcceptanceDialog::AcceptanceDialog(const rig::RigConfig& rig, QWidget* parent)
    : QDialog(parent), rig_(rig), plan_(accept::default_plan()), runner_(new AcceptanceRunner(this)) {
  setWindowTitle(tr("Acceptance test"));
  auto* v = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  serial_ = new QLineEdit(this);
  serial_->setObjectName(QStringLiteral("serial"));
  serial_->setPlaceholderText(tr("e.g. HC-50-0001"));
  operator_ = new QLineEdit(qEnvironmentVariable("USER"), this);
  operator_->setObjectName(QStringLiteral("operator"));
  plan_label_ = new QLabel(this);
  auto* plan_row = new QHBoxLayout;
  auto* plan_open = new QPushButton(tr("Plan file\u2026"), this);
  plan_row->addWidget(plan_label_, 1);
  plan_row->addWidget(plan_open);
  campaign_ = new QLineEdit(this);
  campaign_->setObjectName(QStringLiteral("campaign"));
  form->addRow(tr("Cylinder serial number"), serial_);
  form->addRow(tr("Operator"), operator_);
  form->addRow(tr("Test plan"), plan_row);
  form->addRow(tr("Rig"), new QLabel(QString::fromStdString(rig_.name.empty() ? rig_.id : rig_.name), this));
  link_ = new QComboBox(this);
  link_->setObjectName(QStringLiteral("link"));
  links_.push_back(AcceptanceLink{});
  link_->addItem(links_.back().describe());
  form->addRow(tr("Run on"), link_);
  form->addRow(tr("Campaign file"), campaign_);
  v->addLayout(form);

  steps_ = new QTableWidget(0, kColumns, this);
  steps_->setObjectName(QStringLiteral("steps"));
  steps_->setHorizontalHeaderLabels({tr("Step"), tr("State"), tr("Value"), tr("Limit"), tr("Note")});
  steps_->horizontalHeader()->setSectionResizeMode(kStep, QHeaderView::ResizeToContents);
  steps_->horizontalHeader()->setSectionResizeMode(kNote, QHeaderView::Stretch);
  steps_->verticalHeader()->hide();
  steps_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  v->addWidget(steps_, 1);

  prompt_box_ = new QGroupBox(tr("The operator"), this);
  prompt_box_->setObjectName(QStringLiteral("prompt"));
  auto* pl = new QHBoxLayout(prompt_box_);
  prompt_text_ = new QLabel(prompt_box_);
  prompt_text_->setWordWrap(true);
  answer_ = new QLineEdit(prompt_box_);
  answer_->setObjectName(QStringLiteral("answer"));
  confirm_ = new QPushButton(tr("Confirm"), prompt_box_);
  confirm_->setObjectName(QStringLiteral("confirm"));
  pl->addWidget(prompt_text_, 1);
  pl->addWidget(answer_);
  pl->addWidget(confirm_);
  prompt_box_->hide();
  v->addWidget(prompt_box_);

  verdict_ = new QLabel(this);
  verdict_->setObjectName(QStringLiteral("verdict"));
  v->addWidget(verdict_);
  auto* buttons = new QHBoxLayout;
  start_ = new QPushButton(tr("Start"), this);
  pause_ = new QPushButton(tr("Pause"), this);
  pause_->setCheckable(true);
  abort_ = new QPushButton(tr("Abort"), this);
  certificate_ = new QPushButton(tr("Certificate\u2026"), this);
  resume_ = new QPushButton(tr("Resume interrupted run"), this);
  resume_->setEnabled(false);
  auto* close = new QPushButton(tr("Close"), this);
  pause_->setEnabled(false);
  abort_->setEnabled(false);
  certificate_->setEnabled(false);
  for (auto* b : {start_, resume_, pause_, abort_, certificate_}) buttons->addWidget(b);
  buttons->addStretch(1);
  buttons->addWidget(close);
  v->addLayout(buttons);
  resize(760, 560);

  connect(serial_, &QLineEdit::textChanged, this, &AcceptanceDialog::updateDefaultCampaign);
  connect(plan_open, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Acceptance plan"), {}, tr("Plans (*.json)"));
    if (f.isEmpty()) return;
    try {
      setPlan(accept::load_plan_file(f.toStdString()));
    } catch (const accept::PlanError& e) {
      QMessageBox::warning(this, tr("Acceptance plan"), QString::fromUtf8(e.what()));
    }
  });
  connect(start_, &QPushButton::clicked, this, [this] { start(false); });
  connect(resume_, &QPushButton::clicked, this, [this] { start(true); });
  connect(campaign_, &QLineEdit::textChanged, this, &AcceptanceDialog::checkInterrupted);
  connect(pause_, &QPushButton::toggled, this, [this](bool on) {
    runner_->setPaused(on);
    pause_->setText(on ? tr("Resume") : tr("Pause"));
  });
  connect(abort_, &QPushButton::clicked, this, [this] { runner_->cancel(); });
  connect(close, &QPushButton::clicked, this, &QDialog::reject);
  connect(confirm_, &QPushButton::clicked, this, [this] {
    prompt_box_->hide();
    runner_->answer(answer_->text());
  });
  connect(certificate_, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getSaveFileName(
        this, tr("Test certificate"), QDir::home().filePath(serial_->text() + QStringLiteral(".pdf")),
        tr("PDF (*.pdf);;HTML (*.html)"));
    if (!f.isEmpty()) writeCertificate(f);
  });
  connect(runner_, &AcceptanceRunner::stepStarted, this, [this](int i, int, const QString&) {
    for (int r = 0; r < steps_->rowCount(); ++r)
      if (steps_->item(r, kState)->text() == tr("running")) steps_->item(r, kState)->setText(tr("done"));
    if (i < steps_->rowCount()) {
      steps_->item(i, kState)->setText(tr("running"));
      steps_->scrollToItem(steps_->item(i, kStep));
    }
  });
  connect(runner_, &AcceptanceRunner::prompt, this,
          [this](const QString&, const QString& text, bool reading, const QString& unit, const QString& def) {
            prompt_text_->setText(reading ? text + QStringLiteral(" [") + unit + ']' : text);
            answer_->setVisible(reading);
            answer_->setText(def);
            prompt_box_->show();
            (reading ? static_cast<QWidget*>(answer_) : confirm_)->setFocus();
          });
  connect(runner_, &AcceptanceRunner::finished, this, [this](bool pass) {
    releasePort();
    showResults(pass);
  });
  connect(runner_, &AcceptanceRunner::failed, this, [this](const QString& msg) {
    releasePort();
    prompt_box_->hide();
    checkInterrupted();  // a link that failed mid-run leaves the finished steps for Resume
    verdict_->setText(msg);
    link_->setEnabled(true);
    start_->setEnabled(true);
    pause_->setEnabled(false);
    abort_->setEnabled(false);
  });
  setPlan(plan_);
  updateDefaultCampaign();
}

AcceptanceDialog::~AcceptanceDialog() {
  runner_->cancel();
  delete runner_;  // waits for the run: the port is free before it is given back
  runner_ = nullptr;
  releasePort();
}

void AcceptanceDialog::offerLink(const AcceptanceLink& link, bool choose) {
  links_.push_back(link);
  link_->addItem(link.describe());
  if (choose) link_->setCurrentIndex(link_->count() - 1);
}

const AcceptanceLink& AcceptanceDialog::link() const {
  const int i = link_->currentIndex();
  return links_.at(i < 0 ? 0 : static_cast<size_t>(i));
}

void AcceptanceDialog::releasePort() {
  if (claimed_port_.isEmpty()) return;
  const QString port = claimed_port_;
  claimed_port_.clear();
  emit portClaimed(false, port);
}

void AcceptanceDialog::setPlan(const accept::Plan& plan) {
  plan_ = plan;
  plan_label_->setText(QString::fromStdString(plan_.id) + QStringLiteral(" — ") +
                       QString::fromStdString(plan_.name));
  fillSteps();
}

void AcceptanceDialog::fillSteps() {
  steps_->setRowCount(static_cast<int>(plan_.steps.size()));
  for (int r = 0; r < steps_->rowCount(); ++r) {
    steps_->setItem(r, kStep,
                    new QTableWidgetItem(report::step_title(plan_.steps[static_cast<size_t>(r)].id)));
    steps_->setItem(r, kState, new QTableWidgetItem(tr("waiting")));
    steps_->setItem(r, kValue, new QTableWidgetItem(QString()));
    steps_->setItem(r, kLimit, new QTableWidgetItem(QString()));
    steps_->setItem(r, kNote, new QTableWidgetItem(QString()));
  }
}

void AcceptanceDialog::updateDefaultCampaign() {
  if (!campaign_->text().isEmpty() && campaign_->text() != default_campaign_) return;  // typed by the user
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  const QString serial = serial_->text().isEmpty() ? QStringLiteral("cylinder") : serial_->text();
  default_campaign_ = QDir(dir).filePath(
      QStringLiteral("acceptance-%1-%2.hcdb").arg(serial, QDate::currentDate().toString(Qt::ISODate)));
  campaign_->setText(default_campaign_);
}

void AcceptanceDialog::checkInterrupted() {
  const auto partial = interrupted_run(campaign_->text());
  resume_->setEnabled(partial.has_value() && !runner_->running());
  if (!partial) return;
  std::set<std::string> done;
  for (const auto& r : partial->records)
    if (!partial->aborted.count(std::string(accept::to_string(r.step))))
      done.insert(std::string(accept::to_string(r.step)));
  verdict_->setText(
      tr("An interrupted run of cylinder %1 is in this campaign's file (%2 of %3 steps finished): "
         "Resume continues it, Start begins afresh.")
          .arg(QString::fromStdString(partial->info.serial))
          .arg(done.size())
          .arg(partial->plan.steps.size()));
}

void AcceptanceDialog::start(bool resume) {
  if (resume) {
    const auto partial = interrupted_run(campaign_->text());
    if (!partial) return;
    setPlan(partial->plan);
    serial_->setText(QString::fromStdString(partial->info.serial));
    operator_->setText(QString::fromStdString(partial->info.operator_name));
  }
  if (serial_->text().trimmed().isEmpty()) {
    verdict_->setText(tr("Enter the cylinder's serial number."));
    serial_->setFocus();
    return;
  }
  AcceptanceRequest req;
  req.rig = rig_;
  req.plan = plan_;
  req.info.serial = serial_->text().trimmed().toStdString();
  req.info.operator_name = operator_->text().trimmed().toStdString();
  req.info.date = QDate::currentDate().toString(Qt::ISODate).toStdString();
  req.campaign = campaign_->text();
  req.resume = resume;
  req.link = link();
  QDir().mkpath(QFileInfo(req.campaign).absolutePath());
  fillSteps();
  verdict_->clear();
  certificate_->setEnabled(false);
  // the port is let go by its holder before the run opens it
  if (req.link.kind != AcceptanceLink::Kind::twin && !req.link.port.isEmpty()) {
    claimed_port_ = req.link.port;
    emit portClaimed(true, claimed_port_);
  }
  if (!runner_->start(req)) {
    releasePort();
    return;
  }
  link_->setEnabled(false);
  start_->setEnabled(false);
  resume_->setEnabled(false);
  pause_->setEnabled(true);
  abort_->setEnabled(true);
}

void AcceptanceDialog::showResults(bool pass) {
  prompt_box_->hide();
  link_->setEnabled(true);
  pause_->setChecked(false);
  pause_->setEnabled(false);
  abort_->setEnabled(false);
  start_->setEnabled(true);
  const AcceptanceResult* r = runner_->result();
  if (!r) return;
  for (int row = 0; row < steps_->rowCount() && row < static_cast<int>(r->verdict.steps.size()); ++row) {
    const auto& s = r->verdict.steps[static_cast<size_t>(row)];
    steps_->item(row, kState)->setText(!s.run ? tr("not run") : s.pass ? tr("pass") : tr("FAIL"));
    steps_->item(row, kState)->setForeground(s.pass ? QColor(0x1a, 0x7f, 0x37) : QColor(0xc0, 0x14, 0x1a));
    steps_->item(row, kValue)->setText(report::value_text(s.value, s.unit));
    steps_->item(row, kLimit)->setText(report::limit_text(s));
    steps_->item(row, kNote)->setText(report::reason_text(s.reason));
    steps_->item(row, kNote)->setToolTip(QString::fromStdString(s.reason));
  }
  verdict_->setText((pass ? tr("The cylinder passed.") : tr("The cylinder FAILED.")) + QStringLiteral(" ") +
                    tr("Campaign: %1").arg(r->campaign));
  certificate_->setEnabled(true);
}

bool AcceptanceDialog::writeCertificate(const QString& path) {
  const AcceptanceResult* r = runner_->result();
  if (!r) return false;
  try {
    report::write_report(report::build_certificate(r->run, r->verdict, r->rig), path.toStdString());
  } catch (const std::exception& e) {
    verdict_->setText(tr("Cannot write the certificate: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
  verdict_->setText(tr("Certificate written: %1").arg(path));
  return true;
}

}  // namespace hydrocast::ui
