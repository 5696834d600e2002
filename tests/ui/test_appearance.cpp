// SPDX-License-Identifier: GPL-3.0-or-later
// The light and dark themes: screenshots of the main window on the simulated
// rig in both, and of the other main views (training, results); run with
// QT_SCALE_FACTOR=2, the same at twice the pixel density, checked to be
// rendered at that density. Checks that the two themes differ (luminance
// statistics of the whole window) and that the plots hold drawn curves.
#include <QApplication>
#include <QTabWidget>
#include <QtTest>
#include <cmath>

#include "plot/plot_panel.hpp"
#include "settings/theme.hpp"
#include "test_support.hpp"
#include "widgets/live_view.hpp"
#include "widgets/main_window.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

namespace {
struct Stats {
  double mean_luma = 0;
  double dark_fraction = 0;  // pixels with luma < 80
};
Stats stats(const QImage& img) {
  Stats s;
  qint64 n = 0, dark = 0;
  double sum = 0;
  for (int y = 0; y < img.height(); y += 2)
    for (int x = 0; x < img.width(); x += 2) {
      const QColor c = img.pixelColor(x, y);
      const double l = 0.299 * c.red() + 0.587 * c.green() + 0.114 * c.blue();
      sum += l;
      dark += l < 80 ? 1 : 0;
      ++n;
    }
  s.mean_luma = sum / static_cast<double>(n);
  s.dark_fraction = static_cast<double>(dark) / static_cast<double>(n);
  return s;
}
// saturated pixels of about the hue of c: curves and legend swatches, never
// the grey of background, grid, frame and text
int curve_pixels(const QImage& img, const QColor& c) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QColor p = img.pixelColor(x, y);
      if (p.hsvSaturation() < 90 || p.value() < 60) continue;
      const int dh = std::abs(p.hsvHue() - c.hsvHue());
      if (std::min(dh, 360 - dh) < 20) ++n;
    }
  return n;
}
}  // namespace

class TestAppearance : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    test::init_test_app();
    QCoreApplication::setApplicationName(QStringLiteral("hydrocast-test-appearance"));
    QSettings().clear();
    SourceSettings s;
    s.sim_speed = 20.0;
    AppSettings().setSource(s);
  }

  void statusTonesContrastWithTheWindow() {
    // WCAG 2 relative luminance and contrast ratio
    const auto lum = [](const QColor& c) {
      const auto ch = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
      return 0.2126 * ch(c.redF()) + 0.7152 * ch(c.greenF()) + 0.0722 * ch(c.blueF());
    };
    for (Theme t : {Theme::light, Theme::dark}) {
      const QPalette p = theme_palette(t);
      const double lw = lum(p.color(QPalette::Window));
      for (Tone tone : {Tone::ok, Tone::warning, Tone::error}) {
        const double lt = lum(tone_color(tone, p));
        const double ratio = (std::max(lw, lt) + 0.05) / (std::min(lw, lt) + 0.05);
        QVERIFY2(ratio >= 4.5, qPrintable(QStringLiteral("%1 theme, tone %2: contrast %3")
                                              .arg(theme_key(t))
                                              .arg(static_cast<int>(tone))
                                              .arg(ratio)));
      }
    }
    // the running application's palette decides
    apply_theme(Theme::dark);
    QCOMPARE(tone_style(Tone::error), QStringLiteral("color: #ff6b6b;"));
    apply_theme(Theme::light);
    QCOMPARE(tone_style(Tone::error), QStringLiteral("color: #b01010;"));
  }

  void themesDifferAndPlotsAreDrawn() {
    const qreal scale = qEnvironmentVariableIsSet("QT_SCALE_FACTOR")
                            ? qEnvironmentVariable("QT_SCALE_FACTOR").toDouble()
                            : 1.0;
    const QString suffix = scale > 1.0 ? QStringLiteral("-%1x").arg(scale) : QString();
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTest::qWait(1500);  // the simulated rig fills the plots
    Stats st[2];
    const Theme themes[2] = {Theme::light, Theme::dark};
    for (int i = 0; i < 2; ++i) {
      apply_theme(themes[i]);
      QTest::qWait(300);
      const QPixmap shot = w.grab();
      QCOMPARE(shot.devicePixelRatio(), scale);
      QCOMPARE(shot.width(), qRound(w.width() * scale));
      const QString name = QStringLiteral("main-window-%1%2").arg(theme_key(themes[i]), suffix);
      QVERIFY(shot.save(test::screenshot_dir() + "/" + name + ".png"));
      st[i] = stats(shot.toImage());
      // every main view (rig, training, results) in this theme
      for (int v = 1; v < w.views()->count(); ++v) {
        w.views()->setCurrentIndex(v);
        QTest::qWait(100);
        const QString view = w.views()->tabText(v).remove(QLatin1Char('&')).toLower();
        QVERIFY(w.grab().save(test::screenshot_dir() +
                              QStringLiteral("/view-%1-%2%3.png").arg(view, theme_key(themes[i]), suffix)));
      }
      w.views()->setCurrentIndex(0);
      QTest::qWait(100);
      qInfo("%s: mean luma %.1f, dark pixels %.1f %%", qPrintable(name), st[i].mean_luma,
            100 * st[i].dark_fraction);
      // the plots hold curves: the cap-side pressure and temperature colours are drawn
      // (the rig at rest: pressures and temperature are lines across the plot, flow and displacement at zero)
      for (Channel c : {Channel::pn, Channel::temp}) {
        PlotPanel* p = w.liveView()->panels()[c == Channel::pn ? 0 : 2];
        const QImage plot = p->grab().toImage();
        const int n = curve_pixels(plot, LiveView::channelColor(c));
        qInfo("%s: %d px of the curve colour in plot %d", qPrintable(name), n, c == Channel::pn ? 0 : 2);
        QVERIFY2(n > 0.5 * p->plotArea().width() * scale,
                 qPrintable(QStringLiteral("%1: %2 px of the curve colour").arg(name).arg(n)));
      }
    }
    QVERIFY2(st[0].mean_luma > st[1].mean_luma + 80,
             qPrintable(QStringLiteral("light %1, dark %2").arg(st[0].mean_luma).arg(st[1].mean_luma)));
    QVERIFY(st[0].dark_fraction < 0.25);
    QVERIFY(st[1].dark_fraction > 0.6);
    apply_theme(Theme::light);
  }
};

QTEST_MAIN(TestAppearance)
#include "test_appearance.moc"
