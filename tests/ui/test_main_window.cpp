// SPDX-License-Identifier: GPL-3.0-or-later
// The main window offscreen: start time, the wizard walked to a stored run
// on the simulated rig, the emergency-stop key reaching the rig, the event
// log filter, and screenshots of the window, the live view, each wizard page
// and the event log, with a check that every plot holds drawn series.
#include <QApplication>
#include <QCheckBox>
#include <QElapsedTimer>
#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QSplitter>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "data/campaign_store.hpp"
#include "plot/plot_panel.hpp"
#include "presenters/experiment_run.hpp"
#include "rig/rig_model.hpp"
#include "sources/io_source.hpp"
#include "test_support.hpp"
#include "widgets/experiment_wizard.hpp"
#include "widgets/live_view.hpp"
#include "widgets/main_window.hpp"
#include "widgets/results_view.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

namespace {

void save(QWidget* w, const QString& name) {
  const QString path = test::screenshot_dir() + "/" + name + ".png";
  QVERIFY2(w->grab().save(path), qPrintable(path));
}

}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    test::init_test_app();
    QSettings().clear();
    SourceSettings s;
    s.sim_speed = 20.0;
    AppSettings().setSource(s);
  }

  void appearsQuickly() {
    QElapsedTimer t;
    t.start();
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const qint64 ms = t.elapsed();
    qInfo("main window shown in %lld ms", static_cast<long long>(ms));
    QVERIFY2(ms < 1000, qPrintable(QString::number(ms)));
  }

  void wizardRunsCampaignAndScreenshots() {
    QTemporaryDir dir;
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.newCampaign(dir.filePath("campaign.hcdb")));
    ExperimentWizard* wiz = w.openWizard(false);
    QVERIFY(wiz);
    QVERIFY(QTest::qWaitForWindowExposed(wiz));
    for (int step = 1; step <= 3; ++step) {
      QCOMPARE(wiz->currentId(), step - 1);
      QVERIFY(!wiz->button(QWizard::NextButton)->isEnabled() || step == 0);
      for (QCheckBox* b : wiz->checklist(step)->boxes()) b->setChecked(true);
      QVERIFY(wiz->button(QWizard::NextButton)->isEnabled());
      save(wiz, QString("wizard-%1-step%2").arg(step).arg(step));
      wiz->next();
    }
    QCOMPARE(wiz->currentId(), int(ExperimentWizard::kMatrix));
    save(wiz, "wizard-4-matrix-defaults");
    wiz->matrixPage()->loadsEdit()->setText("2:1:4");
    wiz->matrixPage()->flowsEdit()->setText("6");
    wiz->matrixPage()->tempsEdit()->setText("24");
    QVERIFY(wiz->matrixPage()->countLabel()->text().startsWith("3 conditions"));
    save(wiz, "wizard-4-matrix-reduced");
    wiz->next();
    QCOMPARE(wiz->currentId(), int(ExperimentWizard::kRun));
    QVERIFY(wiz->run());
    QTRY_VERIFY_WITH_TIMEOUT(wiz->run()->phase() == ExperimentRun::Phase::extend, 60000);
    QTest::qWait(1500);
    save(wiz, "wizard-5-run-recording");
    save(&w, "main-window-running");
    save(w.liveView(), "live-view");
    // every plot area holds its series' colours
    const Channel in_panel[4] = {Channel::pn, Channel::qs, Channel::temp, Channel::x};
    for (int i = 0; i < 4; ++i) {
      PlotPanel* p = w.liveView()->panels()[static_cast<size_t>(i)];
      const QImage img = p->grab(p->plotArea()).toImage();
      const int n = test::colour_pixels(img, LiveView::channelColor(in_panel[i]));
      QVERIFY2(n > 30, qPrintable(QString("panel %1: %2 series pixels").arg(i).arg(n)));
    }
    QVERIFY(
        test::colour_pixels(w.liveView()->panels()[0]->grab(w.liveView()->panels()[0]->plotArea()).toImage(),
                            LiveView::channelColor(Channel::pr)) > 30);
    QTRY_VERIFY_WITH_TIMEOUT(wiz->run()->finished(), 180000);
    save(wiz, "wizard-6-run-finished");
    // the store holds the three validated strokes
    const auto strokes = w.campaign()->store().strokes(false);
    QCOMPARE(static_cast<int>(strokes.size()), 3);
    for (const Stroke& s : strokes) QCOMPARE(s.status, StrokeStatus::complete);
    QCOMPARE(w.strokeModel().rowCount(), 3);
    save(&w, "main-window-strokes");
    w.tabs()->setCurrentWidget(w.eventLogPage());
    if (auto* split = w.findChild<QSplitter*>()) split->setSizes({350, 550});
    QTest::qWait(100);
    save(&w, "event-log");
    const int all = w.eventFilter().rowCount();
    w.eventFilter().setKinds({"command"});
    const int commands = w.eventFilter().rowCount();
    QVERIFY(commands > 0 && commands < all);
    int in_store = 0;
    for (const Event& e : w.campaign()->store().events()) in_store += e.kind == "command" ? 1 : 0;
    QCOMPARE(commands, in_store);
    w.eventFilter().setKinds({});
    wiz->close();
  }

  void emergencyStopKeyReachesTheRig() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    IoSource* sim = w.source();
    io::SimulatedSource* twin = simulated(sim);
    QVERIFY(twin);
    rig::Setpoints u = sim->lastCommand();
    u.valve7 = 1;
    u.valve17 = 1;
    u.heater_on = true;
    sim->command(u);
    QTRY_VERIFY_WITH_TIMEOUT(twin->snapshot().state[rig::kY7] > 0.5, 5000);
    QTest::keyClick(&w, Qt::Key_F12);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(twin->snapshot().state[rig::kY7]) < 0.02 &&
                                 std::abs(twin->snapshot().state[rig::kY17]) < 0.02,
                             5000);
    QCOMPARE(twin->snapshot().inputs.heater_on, false);
    // and the button, once the operator has acknowledged the stop (the rig holds its safe state until then)
    w.safety().reset();
    u.heater_on = true;
    sim->command(u);
    QTRY_VERIFY_WITH_TIMEOUT(twin->snapshot().inputs.heater_on, 2000);
    QTest::mouseClick(w.emergencyButton(), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(twin->snapshot().inputs.heater_on, false, 2000);
  }

  void resumeBannerAfterInterruption() {
    QTemporaryDir dir;
    const QString path = dir.filePath("c.hcdb");
    {
      MainWindow w;
      w.show();
      QVERIFY(w.newCampaign(path));
      ExperimentWizard* wiz = w.openWizard(false);
      for (int step = 1; step <= 3; ++step) {
        for (QCheckBox* b : wiz->checklist(step)->boxes()) b->setChecked(true);
        wiz->next();
      }
      wiz->matrixPage()->loadsEdit()->setText("2, 3");
      wiz->matrixPage()->flowsEdit()->setText("6");
      wiz->matrixPage()->tempsEdit()->setText("24");
      wiz->next();
      QTRY_VERIFY_WITH_TIMEOUT(wiz->run()->doneCount() == 1, 120000);
      w.close();
    }
    MainWindow w;
    w.show();
    QVERIFY(w.openCampaign(path));
    QVERIFY(w.resumeBanner()->isVisible());
    save(&w, "main-window-resume");
    auto* resume = w.resumeBanner()->findChild<QPushButton*>("resume-button");
    QTest::mouseClick(resume, Qt::LeftButton);
    QVERIFY(w.wizard() && w.wizard()->run());
    QCOMPARE(w.wizard()->run()->current()->index, 1);
    QTRY_VERIFY_WITH_TIMEOUT(w.wizard()->run()->finished(), 120000);
    std::map<int, int> fin;
    for (const Stroke& s : w.campaign()->store().strokes(false))
      if (s.status == StrokeStatus::complete || s.status == StrokeStatus::rejected) ++fin[s.condition.index];
    QCOMPARE(static_cast<int>(fin.size()), 2);
    QCOMPARE(fin[0], 1);
    QCOMPARE(fin[1], 1);
  }

  void replaysACampaignFileOnOneClock() {
    // a campaign of one stroke of 40 samples at 100 Hz, replayed (looped) as the app's data source
    QTemporaryDir dir;
    const QString path = dir.filePath("replay.hcdb");
    {
      CampaignStore st = CampaignStore::create(path.toStdString());
      Condition c;
      c.index = 0;
      c.load_pa = 2e6;
      c.flow_m3s = 1e-4;
      c.temp_c = 30;
      const int64_t id = st.begin_stroke(c, 5.0);
      std::vector<Sample> v;
      for (int i = 0; i < 40; ++i) {
        Sample smp;
        smp.t = 5.0 + 0.01 * i;
        smp.epoch = 1;
        smp.measured.x = 1e-3 * i;
        v.push_back(smp);
      }
      st.append_samples(id, v);
      st.finish_stroke(id, StrokeStatus::complete);
    }
    MainWindow w;
    SourceSettings s;
    s.kind = QStringLiteral("replay");
    s.replay_file = path;
    w.applySource(s);
    QVERIFY(w.source());
    QCOMPARE(w.source()->name(), QStringLiteral("Replay of %1").arg(path));
    QVERIFY(!w.source()->commandable());
    double t_last = -1.0, x_max = -1.0;
    int back_steps = 0;
    qint64 n = 0;
    connect(w.source(), &IoSource::samplesReady, &w, [&](const SampleBatch& b) {
      for (const Sample& smp : b.samples) {
        if (smp.t <= t_last) ++back_steps;
        t_last = smp.t;
        x_max = std::max(x_max, smp.measured[Channel::x]);
        ++n;
      }
    });
    // past the end of the file (0.4 s) and round again, time running on
    QTRY_VERIFY_WITH_TIMEOUT(n > 60, 5000);
    QVERIFY(w.source()->health().up);
    QCOMPARE(back_steps, 0);
    QCOMPARE(x_max, 39e-3);
  }

  void reopensTheLastCampaign() {
    QTemporaryDir dir;
    const QString a = dir.filePath("a.hcdb"), b = dir.filePath("b.hcdb");
    {
      MainWindow w;
      QVERIFY(w.newCampaign(a));
      QVERIFY(w.newCampaign(b));  // b is now the last used
    }
    {
      MainWindow w;
      QVERIFY(!w.campaign());  // the window alone opens nothing; the app asks for it
      QVERIFY(w.reopenLastCampaign());
      QCOMPARE(w.campaign()->path(), b);
      QCOMPARE(w.resultsView()->campaign(), b);
    }
    QVERIFY(QFile::remove(b));  // gone: the one before it
    MainWindow w;
    QVERIFY(w.reopenLastCampaign());
    QCOMPARE(w.campaign()->path(), a);
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  TestMainWindow t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_main_window.moc"
