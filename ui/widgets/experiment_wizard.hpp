// SPDX-License-Identifier: GPL-3.0-or-later
// The experiment wizard for the paper's protocol: checklists for steps 1-3,
// the test-matrix editor (defaults from the protocol file), then the run over
// the matrix (ExperimentRun) with the operator's instruction, the live value
// and its tolerance mark, progress and ETA, pause/resume, redo and skip.
#pragma once

#include <QWizard>
#include <memory>

#include "rig/protocol.hpp"

class QCheckBox;
class QLabel;
class QLineEdit;
class QDoubleSpinBox;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace hydrocast::ui {

class Campaign;
class ExperimentRun;
class IoSource;

class ChecklistPage : public QWizardPage {
  Q_OBJECT
 public:
  ChecklistPage(const QString& title, const QString& protocol_text, const QStringList& items,
                QWidget* parent = nullptr);
  bool isComplete() const override;
  const QList<QCheckBox*>& boxes() const { return boxes_; }

 private:
  QList<QCheckBox*> boxes_;
};

class MatrixPage : public QWizardPage {
  Q_OBJECT
 public:
  MatrixPage(const rig::Protocol& defaults, QWidget* parent = nullptr);
  bool isComplete() const override;
  /// The protocol with the edited matrix.
  rig::Protocol protocol() const;
  QLineEdit* loadsEdit() const { return loads_; }
  QLineEdit* flowsEdit() const { return flows_; }
  QLineEdit* tempsEdit() const { return temps_; }
  QLabel* countLabel() const { return count_; }
  void resetToDefaults();

 private:
  void update();
  rig::Protocol defaults_;
  QLineEdit* loads_;
  QLineEdit* flows_;
  QLineEdit* temps_;
  QDoubleSpinBox* v8_below_;
  QLabel* count_;
  QLabel* error_;
  QTableWidget* preview_;
  bool ok_ = false;
};

class RunPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit RunPage(QWidget* parent = nullptr);
  void attach(ExperimentRun* run);
  bool isComplete() const override;
  void initializePage() override;
  void refresh();
  QLabel* instructionLabel() const { return instruction_; }
  QLabel* watchLabel() const { return watch_; }
  QPushButton* pauseButton() const { return pause_; }

 private:
  ExperimentRun* run_ = nullptr;
  QLabel* header_;
  QLabel* instruction_;
  QLabel* watch_;
  QLabel* mark_;
  QLabel* status_;
  QLabel* last_;
  QProgressBar* progress_;
  QLabel* eta_;
  QPushButton* pause_;
  QPushButton* redo_;
  QPushButton* skip_;
  QPushButton* confirm_;
};

class ExperimentWizard : public QWizard {
  Q_OBJECT
 public:
  enum PageId { kStep1, kStep2, kStep3, kMatrix, kRun };
  /// resume: start at the run, with the matrix stored in the campaign.
  ExperimentWizard(Campaign& campaign, IoSource& source, bool resume, QWidget* parent = nullptr);
  ~ExperimentWizard() override;
  ExperimentRun* run() const { return run_.get(); }
  ChecklistPage* checklist(int step) const { return checks_[step - 1]; }
  MatrixPage* matrixPage() const { return matrix_; }
  RunPage* runPage() const { return runp_; }
  void done(int result) override;

 signals:
  void runCreated(hydrocast::ui::ExperimentRun* run);

 private:
  friend class RunPage;
  void startRun();
  Campaign& campaign_;
  IoSource& source_;
  bool resume_;
  ChecklistPage* checks_[3];
  MatrixPage* matrix_;
  RunPage* runp_;
  std::unique_ptr<ExperimentRun> run_;
};

}  // namespace hydrocast::ui
