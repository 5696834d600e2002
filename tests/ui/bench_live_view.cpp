// SPDX-License-Identifier: GPL-3.0-or-later
// GUI-thread benchmark (label bench): the main window with the simulated rig
// sampled at 1 kHz, the cylinder stroking back and forth, the live view
// shown. Prints redraws per second (repaints of the plots) and GUI-thread
// stalls (gaps of a 2 ms heartbeat timer) in three phases: the live view
// alone, while a quick training runs (training view), and while a PDF
// report is written (results view). Fails below 30 redraws/s or at a p99
// stall >= 16 ms in any phase.
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QProcess>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <algorithm>
#include <vector>

#include "report/exports.hpp"
#include "sources/io_source.hpp"
#include "test_support.hpp"
#include "widgets/live_view.hpp"
#include "widgets/results_view.hpp"
#include "widgets/training_view.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

namespace {
// A plain event loop for the measured time. QTest::qWait would not do: it
// sleeps 10 ms between its rounds of event processing, which the heartbeat
// would count as stalls of the GUI thread.
void run_loop(int ms) {
  QEventLoop loop;
  QTimer::singleShot(ms, Qt::PreciseTimer, &loop, &QEventLoop::quit);
  loop.exec();
}

struct Figures {
  double rate = 0, redraws = 0, p99 = 0, max = 0;
  std::size_t beats = 0;
};

/// Heartbeat gaps and repaints over `ms` (or until `done` turns true, at least 1 s).
Figures measure(LiveView& view, IoSource& src, int ms, const std::function<bool()>& done = {}) {
  std::vector<double> gaps;
  QElapsedTimer clock;
  clock.start();
  qint64 last = clock.nsecsElapsed();
  QTimer beat;
  beat.setTimerType(Qt::PreciseTimer);
  QObject::connect(&beat, &QTimer::timeout, [&] {
    const qint64 now = clock.nsecsElapsed();
    gaps.push_back(static_cast<double>(now - last) / 1e6);
    last = now;
  });
  const qint64 p0 = view.repaints();
  const auto f0 = src.health().stats.frames;
  beat.start(2);
  if (done) {
    run_loop(1000);
    while (!done() && clock.elapsed() < ms) run_loop(100);
  } else {
    run_loop(ms);
  }
  beat.stop();
  Figures f;
  const double secs = static_cast<double>(clock.elapsed()) / 1000.0;
  f.redraws = static_cast<double>(view.repaints() - p0) / secs;
  f.rate = static_cast<double>(src.health().stats.frames - f0) / secs;
  std::sort(gaps.begin(), gaps.end());
  f.p99 = gaps.empty() ? 0.0 : gaps[static_cast<size_t>(0.99 * static_cast<double>(gaps.size() - 1))];
  f.max = gaps.empty() ? 0.0 : gaps.back();
  f.beats = gaps.size();
  return f;
}

void print(const char* phase, const Figures& f) {
  std::printf(
      "GUI thread, %s: input %.0f samples/s, %.1f redraws/s, stall p99 %.2f ms (max %.2f ms, %zu beats)\n",
      phase, f.rate, f.redraws, f.p99, f.max, f.beats);
  std::fflush(stdout);
}

}  // namespace

class BenchLiveView : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::init_test_app(); }
  void oneKilohertz() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString campaign = dir.filePath("bench.hcdb");
    {
      QProcess p;
      p.start(qEnvironmentVariable("HC_BIN_DIR") + "/hydrocast-cli",
              {"simulate", "--strokes", "60", "--campaign", campaign});
      QVERIFY(p.waitForFinished(240000));
      QCOMPARE(p.exitCode(), 0);
    }
    io::SimulatedOptions o;
    o.sample_rate = 1000.0;
    o.speed = 1.0;
    const std::unique_ptr<IoSource> rig = simulated_rig(o);
    IoSource& src = *rig;
    LiveView view;
    view.resize(1400, 800);
    view.setSource(&src);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    TrainingView training;  // not shown: its work, not its painting, is what runs beside the live view
    training.setCampaign(campaign);
    training.setModelPath(dir.filePath("bench-model.json"));
    ResultsView results;
    results.setCampaign(campaign);
    src.start();
    QTimer stroke;
    int dir_sign = 1;
    connect(&stroke, &QTimer::timeout, [&] {
      rig::Setpoints u = src.lastCommand();
      u.valve7 = dir_sign;
      u.throttle9 = 6.0 / 60000.0;  // 6 L/min
      dir_sign = -dir_sign;
      src.command(u);
    });
    stroke.start(2500);
    run_loop(1000);  // warm-up

    const Figures alone = measure(view, src, 6000);
    print("live view alone", alone);

    training.trainButton()->click();
    QVERIFY(training.run().running());
    const Figures train = measure(view, src, 300000, [&] { return !training.run().running(); });
    print("live view during a quick training", train);
    QTRY_VERIFY_WITH_TIMEOUT(!training.run().running(), 300000);

    results.setModel(training.modelPath());
    bool written = false;
    QString msg;
    QVERIFY(results.job().start<QString>(
        [c = campaign, m = training.modelPath(), out = dir.filePath("bench-report.pdf")] {
          report::ReportInputs in;
          in.campaign = c.toStdString();
          in.model = m.toStdString();
          const auto r = report::export_report(in, out.toStdString());
          return QString::number(r.pages);
        },
        [&](std::shared_ptr<QString>) { written = true; }, [&](const QString& m) { msg = m; }));
    const Figures report = measure(view, src, 120000, [&] { return !results.job().running(); });
    print("live view during a PDF report export", report);
    QTRY_VERIFY_WITH_TIMEOUT(!results.job().running(), 120000);
    QVERIFY2(written, qPrintable(msg));
    src.stop();
    for (const Figures* f : {&alone, &train, &report}) {
      QVERIFY2(f->rate > 900, "input below 1 kHz");
      QVERIFY(f->redraws >= 30.0);
      QVERIFY(f->p99 < 16.0);
    }
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  BenchLiveView b;
  return QTest::qExec(&b, argc, argv);
}

#include "bench_live_view.moc"
