// SPDX-License-Identifier: GPL-3.0-or-later
// The analysis chart on Qt Charts (plot/chart_view.hpp), driven by synthetic
// events: the wheel zooms about the cursor (the value under it stays put and
// the range shrinks by the notch's factor), a rubber band zooms to the values
// at its corners, a middle drag pans by the dragged distance, a double click
// and Home go back to the opening ranges, a click on a legend entry hides and
// shows its series, the crosshair reads out the data's own values (the curves
// are y = x^2 and x^2 + 1: known at every x), MPa axes follow the user's unit,
// and the PNG and SVG exports are read back (size, the series' colours).
// Screenshots of the zoomed chart are saved.
#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QFile>
#include <QGraphicsTextItem>
#include <QLegend>
#include <QMenu>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QtTest>
#include <cmath>

#include "plot/chart_view.hpp"
#include "test_support.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

namespace {

report::Chart parabolas() {
  report::Chart c;
  c.id = QStringLiteral("parabolas");
  c.title = QStringLiteral("Two parabolas");
  c.x = {QStringLiteral("time"), QStringLiteral("s"), false, {}, {}};
  c.y = {QStringLiteral("displacement"), QStringLiteral("mm"), false, {}, {}};
  report::Series a, b;
  a.name = QStringLiteral("measured");
  b.name = QStringLiteral("predicted");
  for (int i = 0; i <= 100; ++i) {
    const double x = i * 0.1;
    a.points.emplace_back(x, x * x);
    b.points.emplace_back(x, x * x + 1.0);
  }
  c.series = {a, b};
  return c;
}

/// Viewport pixel of a value.
QPoint at(const ChartView& v, double x, double y) { return v.positionOf({x, y}).toPoint(); }

void wheel(QWidget* w, QPoint pos, int notches) {
  QWheelEvent e(QPointF(pos), QPointF(w->mapToGlobal(pos)), QPoint(), QPoint(0, 120 * notches), Qt::NoButton,
                Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(w, &e);
}

/// Value units per pixel along x and y at the current ranges.
QPointF per_pixel(const ChartView& v) {
  const QRectF plot = v.qchart()->plotArea();
  const auto r = v.ranges();
  return {(r.x_hi - r.x_lo) / plot.width(), (r.y_hi - r.y_lo) / plot.height()};
}

}  // namespace

class TestChartView : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  void show(ChartView& v) {
    v.resize(820, 520);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    QTRY_VERIFY(v.qchart()->plotArea().width() > 300);
  }

 private slots:
  void initTestCase() {
    test::init_test_app();
    QVERIFY(dir_.isValid());
  }

  void opensOnTheReportsRanges() {
    ChartView v;
    v.setChart(parabolas());
    show(v);
    const auto rx = report::axis_range(parabolas(), true), ry = report::axis_range(parabolas(), false);
    QCOMPARE(v.ranges().x_lo, rx.lo);
    QCOMPARE(v.ranges().x_hi, rx.hi);
    QCOMPARE(v.ranges().y_lo, ry.lo);
    QCOMPARE(v.ranges().y_hi, ry.hi);
    auto* ax = qobject_cast<QValueAxis*>(v.qchart()->axes(Qt::Horizontal).first());
    QVERIFY(ax);
    QCOMPARE(ax->titleText(), QStringLiteral("time [s]"));
  }

  void wheelZoomsAboutTheCursor() {
    ChartView v;
    v.setChart(parabolas());
    show(v);
    const auto home = v.ranges();
    const QPoint p = at(v, 6.0, 40.0);
    const QPointF under = v.valueAt(p);
    wheel(v.chartView()->viewport(), p, 1);
    const auto r = v.ranges();
    QVERIFY2(std::abs((r.x_hi - r.x_lo) / (home.x_hi - home.x_lo) - 0.8) < 1e-9,
             qPrintable(QString::number((r.x_hi - r.x_lo) / (home.x_hi - home.x_lo))));
    QVERIFY(std::abs((r.y_hi - r.y_lo) / (home.y_hi - home.y_lo) - 0.8) < 1e-9);
    const QPointF after = v.valueAt(p);
    QVERIFY2(std::abs(after.x() - under.x()) < 1e-9 && std::abs(after.y() - under.y()) < 1e-9,
             qPrintable(QString("(%1, %2) moved to (%3, %4)")
                            .arg(under.x())
                            .arg(under.y())
                            .arg(after.x())
                            .arg(after.y())));
    wheel(v.chartView()->viewport(), p, -1);  // and back out: the span of the opening, the same point held
    QVERIFY(std::abs((v.ranges().x_hi - v.ranges().x_lo) - (home.x_hi - home.x_lo)) < 1e-9);
    QVERIFY(std::abs((v.ranges().y_hi - v.ranges().y_lo) - (home.y_hi - home.y_lo)) < 1e-9);
    QVERIFY(std::abs(v.valueAt(p).x() - under.x()) < 1e-9 && std::abs(v.valueAt(p).y() - under.y()) < 1e-9);
    wheel(v.chartView()->viewport(), p, 3);
    v.chartView()->grab().save(test::screenshot_dir() + QStringLiteral("/chart-wheel-zoom.png"));
  }

  void rubberBandZoomsToItsCorners() {
    ChartView v;
    v.setChart(parabolas());
    show(v);
    QWidget* vp = v.chartView()->viewport();
    const QPoint a = at(v, 2.0, 10.0), b = at(v, 4.0, 20.0);
    const QPointF px = per_pixel(v);
    QTest::mousePress(vp, Qt::LeftButton, {}, a);
    QTest::mouseMove(vp, (a + b) / 2);
    QTest::mouseMove(vp, b);
    QTest::mouseRelease(vp, Qt::LeftButton, {}, b);
    const auto r = v.ranges();
    QVERIFY2(std::abs(r.x_lo - 2.0) <= px.x() && std::abs(r.x_hi - 4.0) <= px.x(),
             qPrintable(QString("x %1 .. %2").arg(r.x_lo).arg(r.x_hi)));
    QVERIFY2(std::abs(r.y_lo - 10.0) <= px.y() && std::abs(r.y_hi - 20.0) <= px.y(),
             qPrintable(QString("y %1 .. %2").arg(r.y_lo).arg(r.y_hi)));
    v.chartView()->grab().save(test::screenshot_dir() + QStringLiteral("/chart-rubber-band-zoom.png"));
    // a click is not a zoom
    const auto before = v.ranges();
    QTest::mouseClick(vp, Qt::LeftButton, {}, at(v, 3.0, 15.0));
    QCOMPARE(v.ranges().x_lo, before.x_lo);
    QCOMPARE(v.ranges().y_hi, before.y_hi);
    // a double click, and Home, go back to the opening ranges
    QTest::mouseDClick(vp, Qt::LeftButton, {}, at(v, 3.0, 15.0));
    QCOMPARE(v.ranges().x_lo, v.homeRanges().x_lo);
    QCOMPARE(v.ranges().y_hi, v.homeRanges().y_hi);
    wheel(vp, at(v, 5.0, 30.0), 2);
    QVERIFY(v.ranges().x_hi < v.homeRanges().x_hi);
    QTest::keyClick(v.chartView(), Qt::Key_Home);
    QCOMPARE(v.ranges().x_hi, v.homeRanges().x_hi);
    QCOMPARE(v.ranges().y_lo, v.homeRanges().y_lo);
  }

  void middleDragPans() {
    ChartView v;
    v.setChart(parabolas());
    show(v);
    QWidget* vp = v.chartView()->viewport();
    const auto home = v.ranges();
    const QPointF px = per_pixel(v);
    const QPoint a = at(v, 5.0, 50.0), b = a + QPoint(120, -60);
    QTest::mousePress(vp, Qt::MiddleButton, {}, a);
    QTest::mouseMove(vp, b);
    QTest::mouseRelease(vp, Qt::MiddleButton, {}, b);
    const auto r = v.ranges();
    // the data moved with the mouse, right and up: the ranges went left and down by about the drag
    QVERIFY2(std::abs((home.x_lo - r.x_lo) / (120 * px.x()) - 1.0) < 0.05,
             qPrintable(QString("x moved %1, expected about %2").arg(home.x_lo - r.x_lo).arg(120 * px.x())));
    QVERIFY(std::abs((home.y_lo - r.y_lo) / (60 * px.y()) - 1.0) < 0.05);
    QVERIFY(std::abs((r.x_hi - r.x_lo) - (home.x_hi - home.x_lo)) < 1e-9);  // a pan keeps the span
    // the value grabbed is under the mouse where it was let go (the point at `a` was (5, 50) within a pixel)
    const QPointF grabbed = v.valueAt(b);
    QVERIFY2(std::abs(grabbed.x() - 5.0) < px.x() && std::abs(grabbed.y() - 50.0) < px.y(),
             qPrintable(QString("(%1, %2)").arg(grabbed.x()).arg(grabbed.y())));
  }

  void legendHidesAndShowsASeries() {
    ChartView v;
    v.setChart(parabolas());
    show(v);
    // the legend entry "predicted" as the user sees it: its text item in the scene
    QPoint entry;
    for (QGraphicsItem* it : v.chartView()->scene()->items())
      if (auto* t = dynamic_cast<QGraphicsTextItem*>(it); t && t->toPlainText() == QLatin1String("predicted"))
        entry = v.chartView()->mapFromScene(t->sceneBoundingRect().center());
    QVERIFY(!entry.isNull());
    QVERIFY(v.seriesNamed(QStringLiteral("predicted"))->isVisible());
    QTest::mouseClick(v.chartView()->viewport(), Qt::LeftButton, {}, entry);
    QTRY_VERIFY(!v.seriesNamed(QStringLiteral("predicted"))->isVisible());
    QVERIFY(!v.seriesVisible(QStringLiteral("predicted")));
    QVERIFY(v.seriesNamed(QStringLiteral("measured"))->isVisible());
    // the crosshair reads out only what is shown
    QTest::mouseMove(v.chartView()->viewport(), at(v, 3.0, 9.0));
    QVERIFY2(v.readout().contains(QLatin1String("measured")), qPrintable(v.readout()));
    QVERIFY2(!v.readout().contains(QLatin1String("predicted")), qPrintable(v.readout()));
    v.chartView()->grab().save(test::screenshot_dir() + QStringLiteral("/chart-legend-hidden.png"));
    QTest::mouseClick(v.chartView()->viewport(), Qt::LeftButton, {}, entry);
    QTRY_VERIFY(v.seriesNamed(QStringLiteral("predicted"))->isVisible());
  }

  void crosshairReadsTheData() {
    ChartView v;
    v.setChart(parabolas());
    show(v);
    // at a data x the values are the data's; between samples the line's interpolation
    QCOMPARE(v.readoutAt(3.0), QStringLiteral("time = 3 s\nmeasured: 9 mm\npredicted: 10 mm"));
    // 3.05 lies between 3.0 and 3.1: (9 + 9.61) / 2 = 9.305
    QVERIFY2(v.readoutAt(3.05).contains(QLatin1String("measured: 9.305 mm")), qPrintable(v.readoutAt(3.05)));
    QVERIFY(v.readoutAt(-1.0).contains(QLatin1String("time = -1 s")));
    QVERIFY(!v.readoutAt(-1.0).contains(QLatin1String("measured")));  // no value off the data
    const QPoint p = at(v, 7.0, 49.0);
    QTest::mouseMove(v.chartView()->viewport(), p);
    const double x = v.valueAt(p).x();
    QCOMPARE(v.readout(), v.readoutAt(x));
    QVERIFY(std::abs(x - 7.0) < per_pixel(v).x());
    // the value read out is the data's within what one pixel of x changes: dy/dx = 2x
    const QString line = v.readout().split('\n').value(1);
    const double y = QLocale().toDouble(line.section(QLatin1Char(' '), 1, 1));
    QVERIFY2(std::abs(y - x * x) < 1e-3 * x * x, qPrintable(line));
    v.chartView()->grab().save(test::screenshot_dir() + QStringLiteral("/chart-crosshair.png"));
    QTest::mouseMove(v.chartView()->viewport(), QPoint(2, 2));  // off the plot: no read-out
    QVERIFY(v.readout().isEmpty());
  }

  void pressureAxesFollowTheUsersUnit() {
    report::Chart c;
    c.x = {QStringLiteral("time"), QStringLiteral("s"), false, {}, {}};
    c.y = {QStringLiteral("pressure"), QStringLiteral("MPa"), false, 0.0, 10.0};
    report::Series s;
    s.name = QStringLiteral("pn");
    s.points = {{0, 2.0}, {1, 4.5}};
    c.series = {s};
    ChartView v;
    v.setChart(c);
    v.setUnits(Units(PressureUnit::bar));
    show(v);
    auto* ay = qobject_cast<QValueAxis*>(v.qchart()->axes(Qt::Vertical).first());
    QCOMPARE(ay->titleText(), QStringLiteral("pressure [bar]"));
    QCOMPARE(v.ranges().y_hi, 100.0);
    QVERIFY2(v.readoutAt(1.0).contains(QLatin1String("pn: 45 bar")), qPrintable(v.readoutAt(1.0)));
    v.setUnits(Units(PressureUnit::mpa));
    QCOMPARE(v.ranges().y_hi, 10.0);
    QVERIFY(v.readoutAt(1.0).contains(QLatin1String("pn: 4.5 MPa")));
  }

  void barsZoomInValueOnly() {
    report::Chart c;
    c.kind = report::Chart::Kind::bars;
    c.x = {QStringLiteral("regime"), {}, false, {}, {}};
    c.y = {QStringLiteral("RMSE"), QStringLiteral("µm"), false, {}, {}};
    c.categories = {QStringLiteral("low"), QStringLiteral("mid"), QStringLiteral("high")};
    report::Series a, b;
    a.name = QStringLiteral("kinematic");
    b.name = QStringLiteral("cascade");
    a.points = {{0, 5}, {1, 6}, {2, 7}};
    b.points = {{0, 8}, {1, 9}, {2, 12}};
    c.series = {a, b};
    ChartView v;
    v.setChart(c);
    show(v);
    const auto home = v.ranges();
    wheel(v.chartView()->viewport(), at(v, 1.0, 6.0), 1);
    QCOMPARE(v.ranges().x_lo, home.x_lo);
    QCOMPARE(v.ranges().x_hi, home.x_hi);
    QVERIFY(std::abs((v.ranges().y_hi - v.ranges().y_lo) / (home.y_hi - home.y_lo) - 0.8) < 1e-9);
    QCOMPARE(v.readoutAt(2.2), QStringLiteral("high\nkinematic: 7 µm\ncascade: 12 µm"));
    v.setSeriesVisible(QStringLiteral("cascade"), false);
    QCOMPARE(v.readoutAt(2.2), QStringLiteral("high\nkinematic: 7 µm"));
  }

  void exportsReadBack() {
    ChartView v;
    v.setChart(parabolas());
    show(v);
    wheel(v.chartView()->viewport(), at(v, 5.0, 25.0), 2);
    const QString png = dir_.filePath(QStringLiteral("chart.png")),
                  svg = dir_.filePath(QStringLiteral("c.svg"));
    QString err;
    QVERIFY2(v.save(png, &err), qPrintable(err));
    QVERIFY2(v.save(svg, &err), qPrintable(err));
    QVERIFY(!v.save(dir_.filePath(QStringLiteral("c.bmp")), &err));
    QVERIFY(err.contains(QLatin1String(".svg")));
    const QImage img(png);
    QCOMPARE(img.size(), v.chartView()->viewport()->size());
    const auto& pal = report::series_palette();
    QVERIFY2(test::colour_pixels(img, pal[0]) > 100, "the first series' colour is not in the PNG");
    QVERIFY2(test::colour_pixels(img, pal[1]) > 100, "the second series' colour is not in the PNG");
    img.save(test::screenshot_dir() + QStringLiteral("/chart-export-zoom.png"));
    QSvgRenderer r(svg);
    QVERIFY(r.isValid());
    QCOMPARE(r.viewBox().size(), v.chartView()->viewport()->size());  // one user unit per pixel
    QFile f(svg);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    QVERIFY(text.contains(pal[0].name().toLatin1()));
    QVERIFY(text.contains(pal[1].name().toLatin1()));
    QVERIFY(text.contains("<text"));  // the labels stay text
    // the context menu offers the same
    std::unique_ptr<QMenu> m(v.makeMenu(nullptr));
    QStringList items;
    for (auto* a : m->actions())
      if (!a->isSeparator()) items << a->text();
    QCOMPARE(items.size(), 4);
  }

  void heatMapStaysPainted() {
    report::Chart c;
    c.kind = report::Chart::Kind::heatmap;
    c.categories = {QStringLiteral("4"), QStringLiteral("8")};
    c.rows = {QStringLiteral("4"), QStringLiteral("8")};
    c.cells = {{1.0, 2.0}, {3.0, NAN}};
    ChartView v;
    v.setChart(c);
    v.resize(400, 300);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    QVERIFY(v.chartView() == nullptr);
    QCOMPARE(v.image().size(), QSize(400, 300));
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  TestChartView t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_chart_view.moc"
