// SPDX-License-Identifier: GPL-3.0-or-later
// The experiment run on the simulated rig, without widgets: a reduced matrix
// to recorded, validated strokes; an interrupted run resumed with nothing
// recorded twice; a cable pull that pauses and recovers; an alarm and the
// emergency stop reaching the rig. Truth: the campaign store's contents and
// the simulated rig's own state.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <map>
#include <memory>

#include "presenters/experiment_run.hpp"
#include "presenters/safety_monitor.hpp"
#include "rig/campaign_runner.hpp"
#include "rig/rig_model.hpp"
#include "sources/io_source.hpp"
#include "test_support.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

namespace {

constexpr double kLmin = 1e-3 / 60.0;

rig::Protocol reduced(std::vector<double> loads_mpa) {
  rig::Protocol p = rig::paper_protocol();
  p.loads.clear();
  for (double l : loads_mpa) p.loads.push_back(l * 1e6);
  p.flows = {{6.0 * kLmin, false}};
  p.temperatures = {24.0};
  return p;
}

// the simulated rig as the app runs it: io::SimulatedSource behind the app's IoSource
struct SimRig {
  std::unique_ptr<IoSource> src;
  io::SimulatedSource& twin() { return *simulated(src.get()); }
};

SimRig fast(const rig::RigConfig& rig, double speed = 40.0) {
  io::SimulatedOptions o;
  o.rig = rig;
  o.speed = speed;  // device seconds per wall second
  return {simulated_rig(o)};
}

// complete/rejected strokes per matrix index
std::map<int, int> final_strokes(const CampaignStore& st) {
  std::map<int, int> m;
  for (const Stroke& s : st.strokes(false))
    if (s.status == StrokeStatus::complete || s.status == StrokeStatus::rejected) ++m[s.condition.index];
  return m;
}

}  // namespace

class TestExperimentRun : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::init_test_app(); }

  void walksReducedMatrixToValidatedStrokes() {
    QTemporaryDir dir;
    const auto path = std::filesystem::path(dir.path().toStdString()) / "c.hcdb";
    auto store = CampaignStore::create(path);
    const auto rigc = rig::default_rig();
    const auto proto = reduced({2.0, 4.5});
    SimRig sim = fast(rigc);
    IoSource& src = *sim.src;
    ExperimentRun run(store, rigc, proto, src);
    QSignalSpy stored(&run, &ExperimentRun::strokeStored);
    src.start();
    run.start();
    QCOMPARE(run.totalCount(), 2);
    QTRY_VERIFY_WITH_TIMEOUT(run.finished(), 120000);
    src.stop();

    const auto strokes = store.strokes(true);
    QCOMPARE(static_cast<int>(strokes.size()), 2);
    for (size_t i = 0; i < strokes.size(); ++i) {
      const Stroke& s = strokes[i];
      QCOMPARE(s.status, StrokeStatus::complete);
      QCOMPARE(s.condition.index, static_cast<int>(i));
      QCOMPARE(s.condition.load_pa, proto.loads[i]);
      QVERIFY(static_cast<int>(s.samples.size()) >= proto.validation.min_samples);
      // the stored part spans the recording window, measured independently here
      double xmin = 1, xmax = 0, qsum = 0;
      for (const Sample& x : s.samples) {
        xmin = std::min(xmin, x.measured.x);
        xmax = std::max(xmax, x.measured.x);
        qsum += x.measured.qs;
      }
      QVERIFY2(xmin < proto.record_from + 1e-3 && xmax > proto.record_to - 1e-3,
               qPrintable(QString("x %1..%2 mm").arg(xmin * 1e3).arg(xmax * 1e3)));
      const double qmean = qsum / static_cast<double>(s.samples.size());
      QVERIFY2(std::abs(qmean - 6.0 * kLmin) < 0.15 * 6.0 * kLmin,
               qPrintable(QString::number(qmean / kLmin)));
      QCOMPARE(rig::validate_stroke(s, proto), std::string());
      // phases from the wizard's extend command: the stored part (from 6 mm on) is past start-up or
      // at its end, and is labelled, none unknown
      int steady = 0;
      for (const Sample& x : s.samples) {
        QVERIFY(x.phase == hydrocast::Phase::startup || x.phase == hydrocast::Phase::steady);
        steady += x.phase == hydrocast::Phase::steady;
      }
      QVERIFY2(steady > 0.9 * static_cast<double>(s.samples.size()), qPrintable(QString::number(steady)));
    }
    QCOMPARE(store.meta("run_state").value_or(""), std::string("finished"));
    bool saw_extend = false, saw_relief = false;
    for (const Event& e : store.events()) {
      saw_extend |= e.kind == "command" && e.message.find("valve 7 to extend") != std::string::npos;
      saw_relief |=
          e.kind == "setpoint" && e.message.find("relief valve 25 set to 4.5 MPa") != std::string::npos;
    }
    QVERIFY(saw_extend);
    QVERIFY(saw_relief);
    QCOMPARE(stored.count(), 2);
  }

  void interruptedRunResumesWithoutDuplicates() {
    QTemporaryDir dir;
    const auto path = std::filesystem::path(dir.path().toStdString()) / "c.hcdb";
    const auto rigc = rig::default_rig();
    const auto proto = reduced({2.0, 3.0, 4.0});
    {
      auto store = CampaignStore::create(path);
      SimRig sim = fast(rigc, 10.0);
      IoSource& src = *sim.src;
      ExperimentRun run(store, rigc, proto, src);
      src.start();
      run.start();
      // closed in the middle of the second stroke
      QTRY_VERIFY_WITH_TIMEOUT(run.doneCount() == 1 && run.phase() == ExperimentRun::Phase::extend, 120000);
      QCOMPARE(store.strokes(false).back().status, StrokeStatus::recording);
      QCOMPARE(store.strokes(false).back().condition.index, 1);
    }  // run, source and store go away as when the app closes
    auto store = CampaignStore::open(path);
    const auto saved = rig::parse_protocol_json(store.protocol_json());
    QCOMPARE(ExperimentRun::resumePoint(store, saved.matrix()), 1);
    SimRig sim = fast(rigc);
    IoSource& src = *sim.src;
    ExperimentRun run(store, rigc, saved, src);
    src.start();
    run.start();
    QCOMPARE(run.current()->index, 1);
    QCOMPARE(run.totalCount(), 2);
    QTRY_VERIFY_WITH_TIMEOUT(run.finished(), 120000);
    const auto fin = final_strokes(store);
    QCOMPARE(static_cast<int>(fin.size()), 3);
    for (const auto& [idx, n] : fin)
      QVERIFY2(n == 1, qPrintable(QString("condition %1 stored %2 times").arg(idx).arg(n)));
    int aborted = 0;
    for (const Stroke& s : store.strokes(false)) {
      if (s.status == StrokeStatus::aborted) {
        ++aborted;
        QCOMPARE(s.condition.index, 1);
        QVERIFY(s.reason.find("interrupted") != std::string::npos);
      }
      QVERIFY(s.status != StrokeStatus::recording);
    }
    QCOMPARE(aborted, 1);
    // the first condition kept its stroke 1 from before the interruption
    QCOMPARE(store.strokes(false).front().condition.index, 0);
    QCOMPARE(store.strokes(false).front().status, StrokeStatus::complete);
  }

  void cablePullPausesAndRecovers() {
    QTemporaryDir dir;
    auto store = CampaignStore::create(std::filesystem::path(dir.path().toStdString()) / "c.hcdb");
    const auto rigc = rig::default_rig();
    SimRig sim = fast(rigc, 10.0);
    IoSource& src = *sim.src;
    ExperimentRun run(store, rigc, reduced({2.0, 3.0}), src);
    src.start();
    run.start();
    QTRY_VERIFY_WITH_TIMEOUT(run.phase() == ExperimentRun::Phase::extend, 60000);
    sim.twin().set_cable_plugged(false);
    QTRY_VERIFY_WITH_TIMEOUT(run.paused(), 5000);
    QVERIFY2(run.pauseReason().contains("link"), qPrintable(run.pauseReason()));
    QVERIFY(run.instruction().contains(run.pauseReason()));
    QTRY_COMPARE_WITH_TIMEOUT(sim.twin().snapshot().inputs.valve7, 0, 2000);  // the run centred valve 7
    QTest::qWait(300);
    sim.twin().set_cable_plugged(true);
    QTRY_VERIFY_WITH_TIMEOUT(!run.paused(), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(run.finished(), 120000);
    const auto fin = final_strokes(store);
    QCOMPARE(static_cast<int>(fin.size()), 2);
    for (const auto& [idx, n] : fin) QCOMPARE(n, 1);
    int aborted = 0;
    for (const Stroke& s : store.strokes(false))
      if (s.status == StrokeStatus::aborted) {
        ++aborted;
        QVERIFY(s.reason.find("link") != std::string::npos);
      }
    QCOMPARE(aborted, 1);
    const LinkHealth h = src.health();
    QCOMPARE(h.stats.reconnects, std::uint64_t{1});
    QVERIFY(h.stats.gaps >= 1 && h.stats.missing > 0);
    bool logged = false;
    for (const Event& e : store.events()) logged |= e.kind == "link";
    QVERIFY(logged);
  }

  void alarmAndEmergencyStopReachTheRig() {
    QTemporaryDir dir;
    auto store = CampaignStore::create(std::filesystem::path(dir.path().toStdString()) / "c.hcdb");
    auto rigc = rig::default_rig();
    SimRig sim = fast(rigc);
    IoSource& src = *sim.src;
    ExperimentRun run(store, rigc, reduced({4.5}), src);
    SafetyMonitor safety(rigc);
    safety.setLimits(3.0e6, rigc.max_temperature_alarm);  // below the 4.5 MPa load
    safety.setSource(&src);
    connect(&safety, &SafetyMonitor::emergencyStopped, &run, &ExperimentRun::onEmergencyStop);
    connect(&safety, &SafetyMonitor::eventLogged, [&](const Event& e) { store.log_event(e); });
    src.start();
    run.start();
    QTRY_VERIFY_WITH_TIMEOUT(safety.level() == SafetyMonitor::Level::alarm, 60000);
    QTRY_VERIFY_WITH_TIMEOUT(run.paused(), 2000);
    QVERIFY(run.pauseReason().contains("emergency stop"));
    // the rig itself: inputs centred and heater off, spools back at centre
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(sim.twin().snapshot().state[rig::kY7]) < 0.02 &&
                                 std::abs(sim.twin().snapshot().state[rig::kY17]) < 0.02,
                             5000);
    const auto snap = sim.twin().snapshot();
    QCOMPARE(snap.inputs.valve7, 0);
    QCOMPARE(snap.inputs.valve17, 0);
    QCOMPARE(snap.inputs.heater_on, false);
    QTest::qWait(500);
    QVERIFY(run.paused());  // no auto-resume after an alarm
    bool alarm_logged = false;
    for (const Event& e : store.events()) alarm_logged |= e.kind == "alarm";
    QVERIFY(alarm_logged);

    // the emergency stop by hand, with the heater on again and valves moving once the operator has
    // acknowledged the alarm's stop (the rig holds its safe state until then)
    safety.reset();
    rig::Setpoints u = src.lastCommand();
    u.heater_on = true;
    u.valve17 = 1;
    src.command(u);
    QTRY_VERIFY_WITH_TIMEOUT(sim.twin().snapshot().state[rig::kY17] > 0.5, 5000);
    safety.emergencyStop("test button");
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(sim.twin().snapshot().state[rig::kY17]) < 0.02, 5000);
    QCOMPARE(sim.twin().snapshot().inputs.heater_on, false);
  }
};

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  TestExperimentRun t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_experiment_run.moc"
