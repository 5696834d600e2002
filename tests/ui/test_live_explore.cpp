// SPDX-License-Identifier: GPL-3.0-or-later
// Exploring the live view (widgets/live_view.hpp) with synthetic samples whose
// every value is known (pn = 1 + t/100 MPa, x = t mm): a pause (Space) keeps
// every sample while the picture stands (the axis does not move, the ring's
// count equals what was sent), resume jumps to the newest; the scroll bar,
// arrow keys and Home scroll back over the ring; the wheel zooms the time axis
// about the cursor; the crosshair reads out the sample under the mouse; M drops
// a mark into the plots and, in the main window, the event log; the ring keeps
// ten minutes at 1 kHz. A screenshot of the paused, zoomed view is saved.
#include <QApplication>
#include <QLabel>
#include <QScrollBar>
#include <QSettings>
#include <QtTest>
#include <cmath>

#include "models/event_log_model.hpp"
#include "plot/plot_panel.hpp"
#include "settings/app_settings.hpp"
#include "test_support.hpp"
#include "widgets/live_view.hpp"
#include "widgets/main_window.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

namespace {

/// n samples at 1 kHz from device time t0 on: pn = 1 + t/100 MPa, x = t mm.
SampleBatch batch(double t0, int n) {
  SampleBatch b;
  b.samples.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Sample s;
    s.t = t0 + i * 1e-3;
    s.seq = static_cast<uint32_t>(std::lround(s.t * 1000));
    s.measured.pn = (1.0 + s.t / 100.0) * 1e6;
    s.measured.pr = 0.5e6;
    s.measured.qs = 5.0 / 60000.0;
    s.measured.temp = 40.0;
    s.measured.x = s.t * 1e-3;
    b.samples.push_back(s);
  }
  return b;
}

void wheel(QWidget* w, QPoint pos, int notches, Qt::KeyboardModifiers mods = Qt::NoModifier) {
  QWheelEvent e(QPointF(pos), QPointF(w->mapToGlobal(pos)), QPoint(), QPoint(0, 120 * notches), Qt::NoButton,
                mods, Qt::NoScrollPhase, false);
  QApplication::sendEvent(w, &e);
}

}  // namespace

class TestLiveExplore : public QObject {
  Q_OBJECT

  /// Feeds `seconds` of samples from t0 in 100 ms batches; returns the next t0.
  static double feed(LiveView& v, double t0, double seconds) {
    const int n = static_cast<int>(std::lround(seconds * 10));
    for (int k = 0; k < n; ++k) v.onSamples(batch(t0 + k * 0.1, 100));
    return t0 + n * 0.1;
  }

  static void show(LiveView& v) {
    v.resize(1100, 700);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
  }

 private slots:
  void initTestCase() { test::init_test_app(); }

  void pauseKeepsEverySampleAndThePictureStands() {
    LiveView v;
    show(v);
    double t = feed(v, 0.0, 20.0);
    PlotPanel* p = v.panels()[0];
    QTRY_VERIFY(std::abs(p->xMax() - v.ring().back().t) < 1e-9);
    const std::size_t before = v.ring().pushed();
    QCOMPARE(before, std::size_t(20000));
    v.setFocus();
    QTest::keyClick(&v, Qt::Key_Space);
    QVERIFY(v.paused());
    QVERIFY(v.pauseAction()->isChecked());
    const double x0 = p->xMin(), x1 = p->xMax();
    const qint64 redraws = v.redraws();
    t = feed(v, t, 5.0);
    QTest::qWait(200);  // some redraw ticks pass: the picture must not move
    QCOMPARE(p->xMin(), x0);
    QCOMPARE(p->xMax(), x1);
    QCOMPARE(v.redraws(), redraws);
    // every sample kept, none dropped or doubled
    QCOMPARE(v.ring().pushed(), before + 5000);
    QCOMPARE(v.ring().size(), std::size_t(25000));
    QCOMPARE(v.ring().back().seq, uint32_t(24999));
    // the readings still follow the acquisition
    QTRY_VERIFY(v.readout(Channel::x)->text().contains(QLatin1String("25.0")));
    QTest::keyClick(&v, Qt::Key_Space);
    QVERIFY(!v.paused());
    QTRY_VERIFY(std::abs(p->xMax() - v.ring().back().t) < 1e-9);
  }

  void scrollBackAndZoomTheTimeAxis() {
    LiveView v;
    show(v);
    double t = feed(v, 0.0, 60.0);
    PlotPanel* p = v.panels()[3];
    QTRY_VERIFY(std::abs(p->xMax() - v.ring().back().t) < 1e-9);
    const double w = v.windowSeconds(), last = v.ring().back().t;
    v.setFocus();
    QTest::keyClick(&v, Qt::Key_Left);  // a tenth of the window back, paused
    QVERIFY(v.paused());
    QTRY_VERIFY(std::abs(p->xMax() - (last - 0.1 * w)) < 1e-9);
    QCOMPARE(p->xMin(), last - 1.1 * w);
    QTest::keyClick(&v, Qt::Key_Home);  // the oldest sample's window
    QTRY_VERIFY(std::abs(p->xMin() - v.ring().front().t) < 1e-9);
    // the scroll bar moves the view
    v.scrollBar()->setValue(static_cast<int>(std::lround(30.0 / 0.01)));
    QTRY_VERIFY(std::abs(p->xMax() - 30.0) < 1e-9);
    QCOMPARE(v.viewEnd(), 30.0);
    // the wheel zooms the time axis about the time under the cursor: it stays where it was
    const QPoint at(static_cast<int>(std::lround(p->pixelOf(25.0))), p->plotArea().center().y());
    const double under = p->xAt(at.x());
    wheel(p, at, 2);
    QTRY_VERIFY(std::abs((p->xMax() - p->xMin()) - 0.64 * w) < 1e-9);
    QVERIFY2(std::abs(p->xAt(at.x()) - under) < 1e-9,
             qPrintable(QString("%1 s moved to %2 s").arg(under).arg(p->xAt(at.x()))));
    // the crosshair reads out the sample there: pn = 1 + t/100 MPa, x = t mm
    QTest::mouseMove(p, at);
    const double tc = v.ring().at(v.ring().nearest(under)).t;
    QVERIFY2(v.crosshairLabel()->text().contains(QStringLiteral("t = %1 s").arg(tc, 0, 'f', 3)),
             qPrintable(v.crosshairLabel()->text()));
    QVERIFY2(v.crosshairLabel()->text().contains(QStringLiteral("x %1 mm").arg(tc, 0, 'f', 1)),
             qPrintable(v.crosshairLabel()->text()));
    QVERIFY2(v.crosshairLabel()->text().contains(QStringLiteral("pn %1 MPa").arg(1 + tc / 100, 0, 'f', 2)),
             qPrintable(v.crosshairLabel()->text()));
    v.mark(QStringLiteral("bump"));
    t = feed(v, t, 2.0);
    QCOMPARE(v.marks().front().first, 59.999);
    v.scrollTo(v.ring().back().t);  // the mark in view
    QTRY_VERIFY(std::abs(p->xMax() - v.ring().back().t) < 1e-9);
    QTest::mouseMove(p, QPoint(static_cast<int>(std::lround(p->pixelOf(v.ring().back().t - 1.0))),
                               p->plotArea().center().y()));
    QCoreApplication::processEvents();  // the read-out's lines laid out before the picture
    v.grab().save(test::screenshot_dir() + QStringLiteral("/live-view-paused-zoom.png"));
    QTest::keyClick(&v, Qt::Key_End);  // live again
    QVERIFY(!v.paused());
  }

  void ringKeepsTenMinutesAtOneKilohertz() {
    LiveView v;
    show(v);
    feed(v, 0.0, 660.0);
    QCOMPARE(v.ring().pushed(), std::size_t(660000));
    QCOMPARE(v.ring().size(), std::size_t(600000));
    QVERIFY(std::abs((v.ring().back().t - v.ring().front().t) - (LiveView::kHistorySeconds - 1e-3)) < 1e-6);
    v.setWindowSeconds(LiveView::kHistorySeconds);
    v.scrollTo(0.0);  // kept within the ring
    PlotPanel* p = v.panels()[0];
    // the window (600 s) ends at the newest sample and reaches the oldest (599.999 s before it)
    QTRY_VERIFY(std::abs(p->xMax() - v.ring().back().t) < 1e-9);
    QVERIFY2(std::abs(p->xMin() - v.ring().front().t) <= 1.001e-3, qPrintable(QString::number(p->xMin())));
  }

  void markGoesIntoTheEventLog() {
    QSettings().clear();
    SourceSettings s;
    s.sim_speed = 20.0;
    AppSettings().setSource(s);
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY(w.liveView()->ring().size() > 100);
    const int rows = w.eventModel().rowCount();
    w.liveView()->setFocus();
    QTest::keyClick(w.liveView(), Qt::Key_M);
    QCOMPARE(w.liveView()->marks().size(), 1);
    QTRY_VERIFY(w.eventModel().rowCount() > rows);
    bool found = false;
    for (int r = 0; r < w.eventModel().rowCount(); ++r)
      for (int c = 0; c < EventLogModel::kColumnCount; ++c)
        found = found || w.eventModel().data(w.eventModel().index(r, c), Qt::DisplayRole).toString() ==
                             QLatin1String("Mark 1");
    QVERIFY(found);
    QCOMPARE(w.liveView()->marks().front().second, QStringLiteral("Mark 1"));
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  TestLiveExplore t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_live_explore.moc"
