// SPDX-License-Identifier: GPL-3.0-or-later
// The acceptance test of a cylinder (docs/acceptance.md), on the simulated rig
// or on the rig behind the app's serial data source (line protocol or Modbus
// RTU): who tests which cylinder, the plan, the campaign file to write; then the
// plan's steps with their state as they run, the operator's prompts answered
// in the dialog, pause/resume before the next step, abort, and at the end each
// step's value, limit and verdict and the test certificate (PDF or HTML, in
// the app's language). A run interrupted by a crash (its campaign's .part
// file) is offered for resuming from the steps it finished.
#pragma once

#include <QDialog>

#include <vector>

#include "accept/plan.hpp"
#include "presenters/acceptance_run.hpp"
#include "rig/rig_config.hpp"

class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace hydrocast::ui {

class AcceptanceDialog : public QDialog {
  Q_OBJECT
 public:
  AcceptanceDialog(const rig::RigConfig& rig, QWidget* parent = nullptr);
  ~AcceptanceDialog() override;

  void setPlan(const accept::Plan& plan);
  /// Offers a device link beside the simulated rig (and chooses it when `choose`).
  void offerLink(const AcceptanceLink& link, bool choose = true);
  /// The link the next run uses.
  const AcceptanceLink& link() const;
  QComboBox* linkCombo() const { return link_; }
  const accept::Plan& plan() const { return plan_; }
  AcceptanceRunner* runner() const { return runner_; }
  QLineEdit* serialEdit() const { return serial_; }
  QLineEdit* operatorEdit() const { return operator_; }
  QLineEdit* campaignEdit() const { return campaign_; }
  QTableWidget* stepsTable() const { return steps_; }
  QGroupBox* promptBox() const { return prompt_box_; }
  QLineEdit* answerEdit() const { return answer_; }
  QPushButton* startButton() const { return start_; }
  QPushButton* pauseButton() const { return pause_; }
  QPushButton* confirmButton() const { return confirm_; }
  QPushButton* certificateButton() const { return certificate_; }
  QPushButton* resumeButton() const { return resume_; }
  QLabel* verdictLabel() const { return verdict_; }
  /// Writes the certificate of the finished run (HTML or PDF by the extension); false with a message on
  /// failure.
  bool writeCertificate(const QString& path);

 signals:
  /// A run over a link takes the serial port (true) and gives it back when it ends (false): whoever holds
  /// the port meanwhile (the app's live source) lets it go and takes it again.
  void portClaimed(bool held, const QString& port);

 private:
  void releasePort();
  void start(bool resume = false);
  void checkInterrupted();
  void fillSteps();
  void showResults(bool pass);
  void updateDefaultCampaign();

  rig::RigConfig rig_;
  accept::Plan plan_;
  AcceptanceRunner* runner_;
  QLineEdit* serial_;
  QLineEdit* operator_;
  QLineEdit* campaign_;
  QComboBox* link_;
  std::vector<AcceptanceLink> links_;
  QString claimed_port_;
  QLabel* plan_label_;
  QTableWidget* steps_;
  QGroupBox* prompt_box_;
  QLabel* prompt_text_;
  QLineEdit* answer_;
  QPushButton* confirm_;
  QPushButton* start_;
  QPushButton* pause_;
  QPushButton* abort_;
  QPushButton* certificate_;
  QPushButton* resume_;
  QLabel* verdict_;
  QString default_campaign_;
};

}  // namespace hydrocast::ui
