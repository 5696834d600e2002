// SPDX-License-Identifier: GPL-3.0-or-later
// The acceptance dialog over a real link: the app's data source is
// hydrocast-rig on a pseudo-terminal (the line protocol, then Modbus RTU);
// Run → Acceptance test offers and chooses it, the run takes the port from the
// live source and gives it back (the live source streams again), and the
// figures agree with the same plan run on the twin in process: the starting
// pressure within 5 %, the stroke within 0.2 mm, the proof pressure held above
// the rig's normal alarm at both ends. A rig that goes away mid-run leaves the
// finished steps for Resume.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include "../support/link_plan.hpp"
#include "accept/judge.hpp"
#include "accept/twin_runner.hpp"
#include "data/campaign_store.hpp"
#include "presenters/acceptance_run.hpp"
#include "rig_process.hpp"
#include "settings/app_settings.hpp"
#include "sources/io_source.hpp"
#include "test_support.hpp"
#include "widgets/acceptance_dialog.hpp"
#include "widgets/main_window.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

namespace {

accept::Plan short_plan() { return hctest::link_plan("acceptance-ui-link"); }
const accept::Verdict& in_process() { return hctest::link_plan_in_process(); }

QAction* action_named(QWidget& w, const QString& text) {
  for (auto* a : w.findChildren<QAction*>())
    if (a->text().remove('&') == text) return a;
  return nullptr;
}

}  // namespace

class TestAcceptanceLink : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  /// The app with `source` (a port on hydrocast-rig) runs the short plan through the acceptance dialog.
  void runThroughTheApp(const SourceSettings& source, AcceptanceLink::Kind kind, const QString& tag) {
    AppSettings().setSource(source);
    MainWindow w;
    w.show();
    qint64 live = 0;
    connect(w.source(), &IoSource::samplesReady, this,
            [&](const SampleBatch& b) { live += static_cast<qint64>(b.samples.size()); });
    QTRY_VERIFY_WITH_TIMEOUT(live > 100, 10000);  // the live view streams from the port

    QAction* open = action_named(w, QStringLiteral("Acceptance test\u2026"));
    QVERIFY(open);
    open->trigger();
    auto* d = w.findChild<AcceptanceDialog*>();
    QVERIFY(d);
    QCOMPARE(d->linkCombo()->count(), 2);  // the simulated rig and the app's port
    QCOMPARE(d->link().kind, kind);
    QCOMPARE(d->link().port,
             source.kind == QLatin1String("serial") ? source.serial_port : source.modbus_port);
    d->setPlan(short_plan());
    d->serialEdit()->setText(QStringLiteral("HC-UI-") + tag);
    const QString campaign = dir_.filePath(tag + QStringLiteral(".hcdb"));
    d->campaignEdit()->setText(campaign);
    connect(d->runner(), &AcceptanceRunner::prompt, d->runner(),
            [r = d->runner()] { r->answer(QString()); });  // the plan's default answers
    QElapsedTimer wall;
    wall.start();
    QTest::mouseClick(d->startButton(), Qt::LeftButton);
    QVERIFY(d->runner()->running());
    QVERIFY2(w.linkLabel()->text().contains(source.kind == QLatin1String("serial") ? source.serial_port
                                                                                   : source.modbus_port),
             qPrintable(w.linkLabel()->text()));
    QVERIFY(!d->linkCombo()->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(d->runner()->result() != nullptr, 150000);
    QVERIFY2(d->verdictLabel()->text().contains(campaign), qPrintable(d->verdictLabel()->text()));
    const double wall_s = wall.nsecsElapsed() * 1e-9;

    // the port is back with the live source, and it streams again
    const qint64 before = live;
    QTRY_VERIFY_WITH_TIMEOUT(live > before + 100, 10000);
    QVERIFY2(!w.linkLabel()->text().contains(QLatin1String("held by the acceptance test")),
             qPrintable(w.linkLabel()->text()));

    const auto store = CampaignStore::open(campaign.toStdString());
    QCOMPARE(QString::fromStdString(store.meta("source").value_or("")), QStringLiteral("acquired"));
    const auto run = accept::load_run(store);
    QVERIFY(run.has_value());
    QCOMPARE(QString::fromStdString(run->info.serial), QStringLiteral("HC-UI-") + tag);
    QString why;  // an aborted step says why (the link, a timeout)
    for (const auto& [step, reason] : run->aborted)
      why += QString::fromStdString(step + ": " + reason + "; ");
    QVERIFY2(run->aborted.empty(), qPrintable(why));
    const accept::Verdict v = accept::judge(*run, rig::default_rig());
    const double sp = v.find(accept::StepId::starting_pressure_extend)->value,
                 sp_ref = in_process().find(accept::StepId::starting_pressure_extend)->value;
    QVERIFY2(std::abs(sp / sp_ref - 1.0) < 0.05, qPrintable(QString("%1: starting pressure %2 vs %3 MPa")
                                                                .arg(tag)
                                                                .arg(sp, 0, 'f', 4)
                                                                .arg(sp_ref, 0, 'f', 4)));
    const double stroke = v.find(accept::StepId::stroke)->value,
                 stroke_ref = in_process().find(accept::StepId::stroke)->value;
    QVERIFY2(
        std::abs(stroke - stroke_ref) < 0.2,
        qPrintable(
            QString("%1: stroke %2 vs %3 mm").arg(tag).arg(stroke, 0, 'f', 3).arg(stroke_ref, 0, 'f', 3)));
    const auto* proof = v.find(accept::StepId::proof_pressure);
    QVERIFY2(
        proof->detail("extended.mean_pressure") > 14.5 && proof->detail("retracted.mean_pressure") > 14.5,
        qPrintable(tag));
    QVERIFY(v.pass);
    qInfo(
        "%s: starting pressure %.4f MPa (twin in process %.4f), stroke %.3f mm, proof %.2f/%.2f MPa, %.1f s",
        qPrintable(tag), sp, sp_ref, stroke, proof->detail("extended.mean_pressure"),
        proof->detail("retracted.mean_pressure"), wall_s);
    QVERIFY(d->certificateButton()->isEnabled());
    QVERIFY(d->writeCertificate(dir_.filePath(tag + QStringLiteral(".html"))));
    d->close();
  }

 private slots:
  void initTestCase() {
    test::init_test_app();
    QSettings().clear();
    QVERIFY(dir_.isValid());
    QVERIFY2(QFile::exists(test::rig_binary()), qPrintable(test::rig_binary()));
    (void)in_process();
  }

  void lineProtocolThroughTheApp() {
    const QString link = dir_.filePath("rig-line");
    test::RigProcess rig(link, dir_.filePath("rig-line.log"), {"--rate", "100", "--oil-temp", "40"});
    QVERIFY(test::wait_for_file(link, 5000));
    SourceSettings s;
    s.kind = QStringLiteral("serial");
    s.serial_port = link;
    s.serial_baud = 921600;
    runThroughTheApp(s, AcceptanceLink::Kind::serial_line, QStringLiteral("line"));
  }

  void modbusThroughTheApp() {
    const QString link = dir_.filePath("rig-modbus");
    test::RigProcess rig(link, dir_.filePath("rig-modbus.log"),
                         {"--rate", "100", "--oil-temp", "40", "--wire", "modbus"});
    QVERIFY(test::wait_for_file(link, 5000));
    SourceSettings s;
    s.kind = QStringLiteral("modbus-rtu");
    s.modbus_port = link;
    runThroughTheApp(s, AcceptanceLink::Kind::modbus_rtu, QStringLiteral("modbus"));
  }

  void lostRigLeavesTheFinishedStepsForResume() {
    const QString link = dir_.filePath("rig-lost"), campaign = dir_.filePath("lost.hcdb");
    AcceptanceDialog d(rig::default_rig());
    d.offerLink({AcceptanceLink::Kind::serial_line, link, 921600, 0});
    d.setPlan(short_plan());
    d.serialEdit()->setText(QStringLiteral("HC-UI-LOST"));
    d.campaignEdit()->setText(campaign);
    connect(d.runner(), &AcceptanceRunner::prompt, d.runner(), [r = d.runner()] { r->answer(QString()); });
    bool first_done = false;
    {
      test::RigProcess rig(link, dir_.filePath("rig-lost.log"), {"--rate", "100", "--oil-temp", "40"});
      QVERIFY(test::wait_for_file(link, 5000));
      // the rig goes away once the first step is done (the second has started)
      connect(d.runner(), &AcceptanceRunner::stepStarted, this,
              [&](int i) { first_done = first_done || i >= 1; });
      QTest::mouseClick(d.startButton(), Qt::LeftButton);
      QTRY_VERIFY_WITH_TIMEOUT(first_done, 60000);
    }
    QTRY_VERIFY_WITH_TIMEOUT(!d.runner()->running(), 30000);
    QVERIFY(d.runner()->result() == nullptr);
    QVERIFY(!QFile::exists(campaign));
    QVERIFY(QFile::exists(campaign + QStringLiteral(".part")));
    QVERIFY2(d.resumeButton()->isEnabled(), qPrintable(d.verdictLabel()->text()));
    const auto partial = interrupted_run(campaign);
    QVERIFY(partial.has_value());
    QVERIFY(!partial->records.empty());
    QCOMPARE(partial->records.front().step, accept::StepId::starting_pressure_extend);
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  TestAcceptanceLink t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_acceptance_link.moc"
