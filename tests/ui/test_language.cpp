// SPDX-License-Identifier: GPL-3.0-or-later
// Switching the language: after install_language() a new main window shows
// the menu and window titles, the live view's axis titles and the
// preferences dialog in that language, as the committed .ts files say
// (read directly, not through QTranslator), with the locale's digits; back
// to English shows the source texts. Screenshots of the main window in
// German and Chinese.
#include <QMenuBar>
#include <QTabWidget>
#include <QtTest>

#include "../support/source_dir.hpp"
#include "plot/plot_panel.hpp"
#include "settings/language.hpp"
#include "test_support.hpp"
#include "ts_file.hpp"
#include "widgets/live_view.hpp"
#include "widgets/main_window.hpp"
#include "widgets/preferences_dialog.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

namespace {
const char* kMain = "hydrocast::ui::MainWindow";
const QStringList kMenus = {"&Campaign", "&Edit", "&Source", "&Run", "&Help"};

QStringList menu_titles(MainWindow& w) {
  QStringList l;
  for (QAction* a : w.menuBar()->actions()) l << a->text();
  return l;
}
}  // namespace

class TestLanguage : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    test::init_test_app();
    QCoreApplication::setApplicationName(QStringLiteral("hydrocast-test-language"));
    QSettings().clear();
  }
  void cleanupTestCase() { install_language(QStringLiteral("en")); }

  void switchingShowsTranslatedTitles_data() {
    QTest::addColumn<QString>("lang");
    QTest::newRow("de") << QStringLiteral("de");
    QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
  }
  void switchingShowsTranslatedTitles() {
    QFETCH(QString, lang);
    const test::TsFile ts = test::read_ts(
        (QString::fromStdString(hctest::source_dir()) + QStringLiteral("/translations/hydrocast_%1.ts"))
            .arg(lang));
    QVERIFY2(ts.error.isEmpty(), qPrintable(ts.error));
    QVERIFY(install_language(lang));
    QCOMPARE(installed_language(), lang);
    {
      MainWindow w;
      w.resize(1400, 900);
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      const QStringList titles = menu_titles(w);
      QCOMPARE(titles.size(), kMenus.size());
      for (qsizetype i = 0; i < kMenus.size(); ++i) {
        const QString want = ts.find(kMain, kMenus[i]);
        QVERIFY2(!want.isEmpty(), qPrintable(kMenus[i]));
        QCOMPARE(titles[i], want);
        QVERIFY(titles[i] != kMenus[i]);
      }
      QCOMPARE(w.tabs()->tabText(1), ts.find(kMain, "Event log"));
      QCOMPARE(w.liveView()->panels()[0]->valueTitle(),
               ts.find("hydrocast::ui::Units", "Pressure (%1)").arg(QStringLiteral("MPa")));
      QTest::qWait(800);  // a few samples of the simulated rig in the plots
      QVERIFY(w.grab().save(test::screenshot_dir() + QStringLiteral("/main-window-%1.png").arg(lang)));
      PreferencesDialog d(DisplaySettings{}, &w);
      QCOMPARE(d.windowTitle(), ts.find("hydrocast::ui::PreferencesDialog", "Preferences"));
      d.show();
      QVERIFY(QTest::qWaitForWindowExposed(&d));
      QVERIFY(d.grab().save(test::screenshot_dir() + QStringLiteral("/preferences-%1.png").arg(lang)));
    }
    // the locale's digits: a decimal comma in German, a point in Chinese
    const QString readout = Units().format(Channel::pn, 2.5e6);
    QCOMPARE(readout, lang == QLatin1String("de") ? QStringLiteral("2,50 MPa") : QStringLiteral("2.50 MPa"));
    QCOMPARE(Units().format(Channel::x, kNaN), ts.find("hydrocast::ui::Units", "missing"));

    QVERIFY(install_language(QStringLiteral("en")));
    MainWindow en;
    QCOMPARE(menu_titles(en), kMenus);
    QCOMPARE(en.liveView()->panels()[0]->valueTitle(), QStringLiteral("Pressure (MPa)"));
  }

  void systemAndUnknownLanguagesResolve() {
    QCOMPARE(resolve_language(QStringLiteral("de")), QStringLiteral("de"));
    QCOMPARE(resolve_language(QStringLiteral("fr")), QStringLiteral("en"));
    const QString sys = resolve_language(QStringLiteral("system"));
    QVERIFY(sys == "en" || sys == "de" || sys == "zh_CN");
  }
};

QTEST_MAIN(TestLanguage)
#include "test_language.moc"
