// SPDX-License-Identifier: GPL-3.0-or-later
// The acceptance dialog driven as an operator would, headless: serial number,
// start, each prompt answered in the dialog (a reading typed in), a pause
// that holds the run before its next step and a resume, the verdict per step
// against the core judge of the stored campaign, the certificate written,
// abort at a prompt, a run interrupted after two steps resumed from there; a screenshot of the finished
// dialog.
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QtTest>
#include <filesystem>

#include "accept/judge.hpp"
#include "accept/twin_runner.hpp"
#include "presenters/acceptance_run.hpp"
#include "report/certificate.hpp"
#include "test_support.hpp"
#include "widgets/acceptance_dialog.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

namespace {
accept::Plan quick_plan() {
  const accept::Plan full = accept::default_plan();
  accept::Plan p = full;
  p.steps.clear();
  for (auto id : {accept::StepId::trial_run, accept::StepId::starting_pressure_extend,
                  accept::StepId::proof_pressure, accept::StepId::stroke})
    p.steps.push_back(*full.find(id));
  return p;
}
}  // namespace

class TestAcceptanceDialog : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::init_test_app(); }

  void runsThePlanWithTheOperatorsAnswers() {
    QTemporaryDir dir;
    AcceptanceDialog d(rig::default_rig());
    d.setPlan(quick_plan());
    d.show();
    QCOMPARE(d.stepsTable()->rowCount(), 4);
    // no serial number: refused, nothing runs
    d.startButton()->click();
    QVERIFY(!d.runner()->running());
    QVERIFY(!d.verdictLabel()->text().isEmpty());

    d.serialEdit()->setText(QStringLiteral("HC-50-0042"));
    const QString campaign = dir.filePath(QStringLiteral("a.hcdb"));
    d.campaignEdit()->setText(campaign);
    QSignalSpy started(d.runner(), &AcceptanceRunner::stepStarted);
    QSignalSpy finished(d.runner(), &AcceptanceRunner::finished);
    d.startButton()->click();
    QVERIFY(d.runner()->running());
    // the trial run asks to connect the cylinder first: a confirmation, no reading
    QTRY_VERIFY_WITH_TIMEOUT(d.promptBox()->isVisible(), 20000);
    QVERIFY(!d.answerEdit()->isVisible());
    // pause before answering: the run holds before the next step once the trial run is done
    d.pauseButton()->click();
    QVERIFY(d.runner()->paused());
    d.confirmButton()->click();
    QTRY_VERIFY_WITH_TIMEOUT(started.count() >= 2,
                             30000);  // trial run, then the starting-pressure step announced
    const int held = started.count();
    QTest::qWait(300);  // (a paused run announces nothing: the count must stay)
    QCOMPARE(started.count(), held);
    QCOMPARE(d.stepsTable()->item(1, 1)->text(), QStringLiteral("running"));
    d.pauseButton()->click();
    QVERIFY(!d.runner()->paused());
    // the proof step asks for the external leakage seen: a reading, typed in
    QTRY_VERIFY_WITH_TIMEOUT(d.promptBox()->isVisible() && d.answerEdit()->isVisible(), 60000);
    QCOMPARE(d.answerEdit()->text(), QStringLiteral("0"));
    d.answerEdit()->setText(QStringLiteral("2"));
    d.confirmButton()->click();
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
    QCOMPARE(finished.at(0).at(0).toBool(), false);  // two drops of external leakage fail the proof step

    // the table shows the core judge's verdict of the stored campaign
    QVERIFY(std::filesystem::exists(campaign.toStdString()));
    const auto store = CampaignStore::open(campaign.toStdString());
    const auto run = accept::load_run(store);
    QVERIFY(run.has_value());
    QCOMPARE(QString::fromStdString(run->info.serial), QStringLiteral("HC-50-0042"));
    QCOMPARE(QString::fromStdString(run->answers.at("proof_pressure.external_leakage")), QStringLiteral("2"));
    const accept::Verdict v = accept::judge(*run, rig::default_rig());
    for (int r = 0; r < 4; ++r) {
      const auto& s = v.steps[static_cast<size_t>(r)];
      QCOMPARE(d.stepsTable()->item(r, 1)->text(), s.pass ? QStringLiteral("pass") : QStringLiteral("FAIL"));
      QVERIFY(!d.stepsTable()->item(r, 2)->text().isEmpty());
    }
    QVERIFY(v.find(accept::StepId::trial_run)->pass);
    QVERIFY(!v.find(accept::StepId::proof_pressure)->pass);
    QVERIFY(d.certificateButton()->isEnabled());
    const QString cert = dir.filePath(QStringLiteral("c.html"));
    QVERIFY(d.writeCertificate(cert));
    QFile f(cert);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.readAll().contains("HC-50-0042"));
    d.grab().save(test::screenshot_dir() + QStringLiteral("/acceptance-dialog.png"));

    // the same campaign file again is refused before anything runs
    QSignalSpy failed(d.runner(), &AcceptanceRunner::failed);
    d.startButton()->click();
    QCOMPARE(failed.count(), 1);
    QVERIFY(!d.runner()->running());
  }

  void abortStoresWhatRan() {
    QTemporaryDir dir;
    AcceptanceDialog d(rig::default_rig());
    d.setPlan(quick_plan());
    d.serialEdit()->setText(QStringLiteral("HC-50-0043"));
    d.campaignEdit()->setText(dir.filePath(QStringLiteral("b.hcdb")));
    d.show();
    QSignalSpy finished(d.runner(), &AcceptanceRunner::finished);
    d.startButton()->click();
    QTRY_VERIFY_WITH_TIMEOUT(d.promptBox()->isVisible(), 20000);
    d.runner()->cancel();  // the Abort button's action, while a prompt waits
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
    const auto* r = d.runner()->result();
    QVERIFY(r);
    QVERIFY(!r->verdict.pass);
    // cancelled at the first step's prompt: no step ran, every step is marked cancelled
    QCOMPARE(QString::fromStdString(r->run.aborted.at("trial_run")), QStringLiteral("cancelled"));
    QCOMPARE(QString::fromStdString(r->run.aborted.at("stroke")), QStringLiteral("cancelled"));
    QVERIFY(r->run.records.empty());
  }

  void resumesAnInterruptedRun() {
    // a run that stopped after its first two steps, as a crash leaves it: the .part file written step by step
    QTemporaryDir dir;
    const QString campaign = dir.filePath(QStringLiteral("r.hcdb"));
    const std::string part = campaign.toStdString() + ".part";
    accept::RunInfo info;
    info.serial = "HC-50-0044";
    size_t first_records = 0;
    {
      auto store = CampaignStore::create(part);
      store.set_rig_json(rig::rig_to_json(rig::default_rig()));
      accept::RunWriter writer(store);
      accept::TwinRunOptions o;
      o.progress = [](int i, int, accept::StepId) { return i < 2; };
      o.step_done = [&](const accept::Run& r) {
        writer.write(r);
        first_records = r.records.size();
      };
      accept::run_plan_on_twin(rig::default_rig(), quick_plan(), info, o);
    }
    AcceptanceDialog d(rig::default_rig());
    d.show();
    QVERIFY(!d.resumeButton()->isEnabled());
    d.campaignEdit()->setText(campaign);
    QVERIFY(d.resumeButton()->isEnabled());
    QVERIFY(d.verdictLabel()->text().contains(QStringLiteral("HC-50-0044")));
    QSignalSpy started(d.runner(), &AcceptanceRunner::stepStarted);
    QSignalSpy finished(d.runner(), &AcceptanceRunner::finished);
    d.resumeButton()->click();
    QCOMPARE(d.serialEdit()->text(), QStringLiteral("HC-50-0044"));
    // the proof step's reading prompt: answered with its default
    QTRY_VERIFY_WITH_TIMEOUT(d.promptBox()->isVisible() || finished.count() == 1, 30000);
    if (d.promptBox()->isVisible()) d.confirmButton()->click();
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
    QCOMPARE(started.count(), 2);  // only the proof pressure and the stroke check ran
    QCOMPARE(started.at(0).at(2).toString(), QStringLiteral("proof_pressure"));
    QVERIFY(finished.at(0).at(0).toBool());
    QVERIFY(!std::filesystem::exists(part));
    const auto store = CampaignStore::open(campaign.toStdString());
    const auto run = accept::load_run(store);
    QVERIFY(run.has_value());
    QVERIFY(run->records.size() > first_records);
    QVERIFY(run->aborted.empty());
    QVERIFY(accept::judge(*run, rig::default_rig()).pass);
  }
};

QTEST_MAIN(TestAcceptanceDialog)
#include "test_acceptance_dialog.moc"
