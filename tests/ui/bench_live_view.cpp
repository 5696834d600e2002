// Live-view benchmark (label bench): the simulated rig sampled at 1 kHz, the
// cylinder stroking back and forth, the live view shown. Prints redraws per
// second (repaints of the plots) and GUI-thread stalls (gaps of a 2 ms
// heartbeat timer), and fails below 30 redraws/s or at a p99 stall >= 16 ms.
#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <QtTest>
#include <algorithm>
#include <vector>

#include "sources/sim_rig_source.hpp"
#include "test_support.hpp"
#include "widgets/live_view.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

class BenchLiveView : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::init_test_app(); }
  void oneKilohertz() {
    SimRigSource::Options o;
    o.sample_rate = 1000.0;
    o.speed = 1.0;
    SimRigSource src(o);
    LiveView view;
    view.resize(1400, 800);
    view.setSource(&src);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    src.start();
    QTimer stroke;
    int dir = 1;
    connect(&stroke, &QTimer::timeout, [&] {
      rig::RigInputs u = src.lastCommand();
      u.valve7 = dir;
      u.throttle9_area = 4e-6;
      dir = -dir;
      src.command(u);
    });
    stroke.start(2500);
    QTest::qWait(1000);  // warm-up
    std::vector<double> gaps;
    QElapsedTimer clock;
    clock.start();
    qint64 last = clock.nsecsElapsed();
    QTimer beat;
    beat.setTimerType(Qt::PreciseTimer);
    connect(&beat, &QTimer::timeout, [&] {
      const qint64 now = clock.nsecsElapsed();
      gaps.push_back(static_cast<double>(now - last) / 1e6);
      last = now;
    });
    const qint64 p0 = view.repaints();
    const qint64 f0 = src.health().frames;
    beat.start(2);
    const int seconds = 6;
    QTest::qWait(seconds * 1000);
    beat.stop();
    const double secs = static_cast<double>(clock.elapsed()) / 1000.0;
    const double redraws = static_cast<double>(view.repaints() - p0) / secs;
    const double rate = static_cast<double>(src.health().frames - f0) / secs;
    std::sort(gaps.begin(), gaps.end());
    const double p99 =
        gaps.empty() ? 0.0 : gaps[static_cast<size_t>(0.99 * static_cast<double>(gaps.size() - 1))];
    const double mx = gaps.empty() ? 0.0 : gaps.back();
    std::printf(
        "live view: input %.0f samples/s, %.1f redraws/s, GUI stall p99 %.2f ms (max %.2f ms, %zu beats)\n",
        rate, redraws, p99, mx, gaps.size());
    std::fflush(stdout);
    src.stop();
    QVERIFY2(rate > 900, "input below 1 kHz");
    QVERIFY(redraws >= 30.0);
    QVERIFY(p99 < 16.0);
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  BenchLiveView b;
  return QTest::qExec(&b, argc, argv);
}

#include "bench_live_view.moc"
