// The Help menu: its four entries, the About text (version, licence, Qt, every
// library with its licence), the problem report (version, platform, the last
// event-log lines, copied to the clipboard), the shortcut list of the menus and
// the user guide built into the app.
#include <QAction>
#include <QClipboard>
#include <QGuiApplication>
#include <QMenu>
#include <QMenuBar>
#include <QtTest>

#include "test_support.hpp"
#include "widgets/help.hpp"
#include "widgets/main_window.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

class TestHelp : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::init_test_app(); }

  void helpMenuAboutReportShortcutsGuide() {
    MainWindow w;
    QMenu* help = nullptr;
    for (QAction* a : w.menuBar()->actions())
      if (a->text() == QStringLiteral("&Help")) help = a->menu();
    QVERIFY(help);
    QStringList titles;
    for (QAction* a : help->actions()) titles << a->text();
    QCOMPARE(titles,
             (QStringList{"&User guide", "&Keyboard shortcuts", "&Report a problem", "&About HydroCast"}));

    const QString about = about_html();
    QVERIFY(about.contains(QStringLiteral(HC_VERSION)));
    QVERIFY(about.contains(QStringLiteral("GPL-3.0-or-later")));
    QVERIFY(about.contains(QString::fromLatin1(qVersion())));
    for (const char* lib : {"Qt 6", "Boost.Odeint", "Eigen", "SQLite", "nlohmann/json"})
      QVERIFY2(about.contains(QString::fromLatin1(lib)), lib);
    QVERIFY(about.contains(QStringLiteral("MPL-2.0")));
    QVERIFY(about.contains(QStringLiteral("BSL-1.0")));

    for (int i = 1; i <= 25; ++i) {
      Event e;
      e.device_time = i;
      e.kind = "info";
      e.message = "event number " + std::to_string(i);
      w.eventModel().append(e);
    }
    const int n = w.eventModel().rowCount();
    const QString report = problem_report(w.eventModel());
    QVERIFY(report.contains(QStringLiteral(HC_VERSION)));
    QVERIFY(report.contains(QStringLiteral("platform: ")));
    QVERIFY(report.contains(QStringLiteral("event number 25")));
    QVERIFY(report.contains(QStringLiteral("(last 20 of %1)").arg(n)));
    QVERIFY(!report.contains(QStringLiteral("event number 5\n")));  // older than the last 20
    for (QAction* a : help->actions())
      if (a->text() == QStringLiteral("&Report a problem")) a->trigger();
    QCOMPARE(QGuiApplication::clipboard()->text(), problem_report(w.eventModel()));

    const QStringList keys = shortcut_lines(w);
    const QString all = keys.join('\n');
    QVERIFY2(all.contains(QStringLiteral("F12")), qPrintable(all));
    QVERIFY2(all.contains(QStringLiteral("Double click, Home\tChart: back to the whole chart")),
             qPrintable(all));
    QVERIFY2(all.contains(QKeySequence(QKeySequence::Open).toString(QKeySequence::NativeText) +
                          QStringLiteral("\tCampaign › Open campaign")),
             qPrintable(all));

    UserGuideDialog guide;
    QVERIFY(guide.text().contains(QStringLiteral("HydroCast user guide")));
    QVERIFY(guide.text().contains(QStringLiteral("acceptance test")));
    guide.show();
    guide.grab().save(test::screenshot_dir() + QStringLiteral("/user-guide.png"));
  }
};

QTEST_MAIN(TestHelp)
#include "test_help.moc"
