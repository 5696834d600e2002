// The acceptance dialog driven as an operator would, headless: serial number,
// start, each prompt answered in the dialog (a reading typed in), a pause
// that holds the run before its next step and a resume, the verdict per step
// against the core judge of the stored campaign, the certificate written,
// abort at a prompt; a screenshot of the finished dialog.
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QtTest>
#include <filesystem>

#include "accept/judge.hpp"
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
};

QTEST_MAIN(TestAcceptanceDialog)
#include "test_acceptance_dialog.moc"
