// SPDX-License-Identifier: GPL-3.0-or-later
// Settings: a schema-1 file (written here as text, the way HydroCast 0.1
// wrote it) migrates to schema 2 keeping its values; a file of a newer
// schema is read and left untouched; bad values read as defaults; the
// units helper against hand values (1 MPa = 10 bar, 1e-4 m^3/s = 6 L/min);
// the live view's readouts and axis titles follow the units; the window
// layout survives a restart; the preferences dialog returns what was chosen;
// the source dialog offers the last working link when no source was chosen.
#include <QComboBox>
#include <QSplitter>
#include <QTemporaryDir>
#include <QtTest>

#include "io/link.hpp"
#include "io/mock_transport.hpp"
#include "plot/plot_panel.hpp"
#include "settings/app_settings.hpp"
#include "settings/units.hpp"
#include "sources/io_source.hpp"
#include "test_support.hpp"
#include "widgets/live_view.hpp"
#include "widgets/main_window.hpp"
#include "widgets/preferences_dialog.hpp"
#include "widgets/source_dialog.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

namespace {
void write_text(const QString& path, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(text);
}
QByteArray read_text(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
}  // namespace

class TestSettings : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    test::init_test_app();
    QCoreApplication::setApplicationName(QStringLiteral("hydrocast-test-settings"));
    QSettings().clear();
    SourceSettings s;
    s.sim_speed = 20.0;
    AppSettings().setSource(s);
  }

  void migratesSchema1() {
    QTemporaryDir dir;
    const QString ini = dir.filePath("v1.conf");
    write_text(ini,
               "[General]\n"
               "schema_version=1\n"
               "\n"
               "[campaigns]\n"
               "recent=/data/a.hcdb, /data/b.hcdb\n"
               "\n"
               "[source]\n"
               "kind=replay\n"
               "replay\\file=/data/a.hcdb\n"
               "serial\\baud=57600\n"
               "\n"
               "[window]\n"
               "geometry=@ByteArray(GEOMETRY-BYTES)\n");
    {
      AppSettings s(ini);
      QCOMPARE(s.loadedSchemaVersion(), 1);
      QCOMPARE(s.recentCampaigns(), (QStringList{"/data/a.hcdb", "/data/b.hcdb"}));
      QCOMPARE(s.source().kind, QStringLiteral("replay"));
      QCOMPARE(s.source().replay_file, QStringLiteral("/data/a.hcdb"));
      QCOMPARE(s.source().serial_baud, 57600);
      QCOMPARE(s.windowGeometry(), QByteArray("GEOMETRY-BYTES"));
      const DisplaySettings d = s.display();
      QCOMPARE(d.pressure, PressureUnit::mpa);
      QCOMPARE(d.theme, Theme::light);
      QCOMPARE(d.language, QStringLiteral("system"));
      s.sync();
    }
    // the file itself, read as plain INI: schema 2, the geometry moved, the units written
    QSettings raw(ini, QSettings::IniFormat);
    QCOMPARE(raw.value("schema_version").toInt(), 2);
    QVERIFY(!raw.contains("window/geometry"));
    QCOMPARE(raw.value("layout/main/geometry").toByteArray(), QByteArray("GEOMETRY-BYTES"));
    QCOMPARE(raw.value("units/pressure").toString(), QStringLiteral("MPa"));
    QCOMPARE(raw.value("units/flow").toString(), QStringLiteral("L/min"));
    QCOMPARE(raw.value("units/displacement").toString(), QStringLiteral("mm"));
    QCOMPARE(raw.value("ui/theme").toString(), QStringLiteral("light"));
    // migrating twice changes nothing
    AppSettings again(ini);
    QCOMPARE(again.loadedSchemaVersion(), 2);
    QCOMPARE(again.windowGeometry(), QByteArray("GEOMETRY-BYTES"));
  }

  void newerSchemaIsLeftAlone() {
    QTemporaryDir dir;
    const QString ini = dir.filePath("v9.conf");
    const QByteArray text = "[General]\nschema_version=9\n\n[ui]\ntheme=dark\nfuture=1\n";
    write_text(ini, text);
    {
      AppSettings s(ini);
      QVERIFY(s.newerThanThisVersion());
      QCOMPARE(s.display().theme, Theme::dark);
    }
    QCOMPARE(read_text(ini), text);
  }

  void badValuesReadAsDefaults() {
    QTemporaryDir dir;
    const QString ini = dir.filePath("bad.conf");
    write_text(ini,
               "[General]\nschema_version=2\n\n[units]\npressure=psi\n\n[ui]\ntheme=purple\nlanguage=xx\n");
    AppSettings s(ini);
    const DisplaySettings d = s.display();
    QCOMPARE(d.pressure, PressureUnit::mpa);
    QCOMPARE(d.theme, Theme::light);
    QCOMPARE(d.language, QStringLiteral("system"));
    DisplaySettings w;
    w.pressure = PressureUnit::bar;
    w.theme = Theme::dark;
    w.language = QStringLiteral("zh_CN");
    s.setDisplay(w);
    QCOMPARE(s.display().pressure, PressureUnit::bar);
    QCOMPARE(s.display().theme, Theme::dark);
    QCOMPARE(s.display().language, QStringLiteral("zh_CN"));
  }

  void unitsAgainstHandValues() {
    const Units mpa(PressureUnit::mpa), bar(PressureUnit::bar);
    QCOMPARE(mpa.format(Channel::pn, 2.5e6), QStringLiteral("2.50 MPa"));
    QCOMPARE(bar.format(Channel::pr, 2.5e6), QStringLiteral("25.0 bar"));
    QCOMPARE(bar.toDisplay(Channel::pn, 1e6), 10.0);
    QCOMPARE(mpa.format(Channel::qs, 1e-4), QStringLiteral("6.00 L/min"));
    QCOMPARE(mpa.format(Channel::x, 0.1234), QStringLiteral("123.4 mm"));
    QCOMPARE(mpa.format(Channel::temp, 40.04), QStringLiteral("40.0 \u00b0C"));
    QCOMPARE(mpa.format(Channel::x, kNaN), QStringLiteral("missing"));
    QCOMPARE(bar.axisTitle(Quantity::pressure), QStringLiteral("Pressure (bar)"));
    QCOMPARE(mpa.axisTitle(Quantity::flow), QStringLiteral("Flow (L/min)"));
    QCOMPARE(pressure_unit_from_key("bar"), std::optional<PressureUnit>(PressureUnit::bar));
    QVERIFY(!pressure_unit_from_key("psi"));
  }

  void liveViewFollowsUnits() {
    LiveView v;
    v.resize(1000, 700);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    SampleBatch b;
    for (int i = 0; i < 100; ++i) {
      Sample s;
      s.t = i * 0.01;
      s.measured.pn = 2.5e6;
      s.measured.pr = 1.0e6;
      s.measured.qs = 1e-4;
      s.measured.temp = 40.0;
      s.measured.x = 0.1234;
      b.samples.push_back(s);
    }
    v.onSamples(b);
    v.setUnits(Units(PressureUnit::bar));
    QCOMPARE(v.readout(Channel::pn)->text(), QStringLiteral("25.0 bar"));
    QCOMPARE(v.readout(Channel::pr)->text(), QStringLiteral("10.0 bar"));
    QCOMPARE(v.readout(Channel::qs)->text(), QStringLiteral("6.00 L/min"));
    QCOMPARE(v.readout(Channel::x)->text(), QStringLiteral("123.4 mm"));
    QCOMPARE(v.panels()[0]->valueTitle(), QStringLiteral("Pressure (bar)"));
    QCOMPARE(v.panels()[3]->valueTitle(), QStringLiteral("Displacement (mm)"));
    QTest::qWait(300);  // redraws: the pressure axis now spans bar
    QVERIFY2(v.panels()[0]->yMax() >= 25.0, qPrintable(QString::number(v.panels()[0]->yMax())));
    v.setUnits(Units(PressureUnit::mpa));
    QCOMPARE(v.readout(Channel::pn)->text(), QStringLiteral("2.50 MPa"));
    QCOMPARE(v.panels()[0]->valueTitle(), QStringLiteral("Pressure (MPa)"));
  }

  void mainWindowAppliesAndRemembers() {
    QList<int> sizes;
    {
      MainWindow w;
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      w.resize(1100, 760);
      auto* split = w.findChild<QSplitter*>(QStringLiteral("main-splitter"));
      QVERIFY(split);
      split->setSizes({300, 300});
      sizes = split->sizes();
      DisplaySettings d = w.settings().display();
      d.pressure = PressureUnit::bar;
      w.applyDisplay(d);
      QCOMPARE(w.liveView()->units().pressure(), PressureUnit::bar);
      w.close();
    }
    MainWindow again;
    again.show();
    QVERIFY(QTest::qWaitForWindowExposed(&again));
    QCOMPARE(again.size(), QSize(1100, 760));
    QCOMPARE(again.findChild<QSplitter*>(QStringLiteral("main-splitter"))->sizes(), sizes);
    QCOMPARE(again.liveView()->units().pressure(), PressureUnit::bar);
    QCOMPARE(again.liveView()->panels()[0]->valueTitle(), QStringLiteral("Pressure (bar)"));
  }

  void preferencesDialogReturnsChoice() {
    DisplaySettings in;
    in.language = QStringLiteral("de");
    PreferencesDialog d(in);
    QCOMPARE(d.languageBox()->currentData().toString(), QStringLiteral("de"));
    d.pressureBox()->setCurrentIndex(d.pressureBox()->findData(QStringLiteral("bar")));
    d.themeBox()->setCurrentIndex(d.themeBox()->findData(QStringLiteral("dark")));
    d.languageBox()->setCurrentIndex(d.languageBox()->findData(QStringLiteral("zh_CN")));
    const DisplaySettings out = d.settings();
    QCOMPARE(out.pressure, PressureUnit::bar);
    QCOMPARE(out.theme, Theme::dark);
    QCOMPARE(out.language, QStringLiteral("zh_CN"));
    d.show();
    QVERIFY(QTest::qWaitForWindowExposed(&d));
    QVERIFY(d.grab().save(test::screenshot_dir() + QStringLiteral("/preferences.png")));
  }

  void sourceDialogOffersTheLastWorkingLink() {
    QTemporaryDir dir;
    const QString ini = dir.filePath("last.conf");
    {
      AppSettings fresh(ini);
      QVERIFY(!fresh.hasSource());
      QVERIFY(!fresh.lastWorkingLink());
      QCOMPARE(initial_source(fresh).kind, QStringLiteral("simulated"));
    }
    {  // a Modbus RTU link came up in hydrocast-cli acquire, which writes the same file
      io::LinkSettings l;
      l.wire = io::Wire::modbus_rtu;
      l.port = QStringLiteral("/dev/ttyUSB4");
      l.baud = 38400;
      l.unit = 7;
      l.map = QStringLiteral("/maps/press.json");
      QSettings raw(ini, QSettings::IniFormat);
      io::save_last_working(l, raw);
    }
    AppSettings s(ini);
    const SourceSettings offered = initial_source(s);
    QCOMPARE(offered.kind, QStringLiteral("modbus-rtu"));
    QCOMPARE(offered.modbus_port, QStringLiteral("/dev/ttyUSB4"));
    QCOMPARE(offered.modbus_baud, 38400);
    QCOMPARE(offered.modbus_unit, 7);
    QCOMPARE(offered.modbus_map, QStringLiteral("/maps/press.json"));
    SourceDialog d(offered);
    const SourceSettings chosen = d.settings();  // the dialog opens on it
    QCOMPARE(chosen.kind, QStringLiteral("modbus-rtu"));
    QCOMPARE(chosen.modbus_port, QStringLiteral("/dev/ttyUSB4"));
    QCOMPARE(chosen.modbus_baud, 38400);
    QCOMPARE(chosen.modbus_unit, 7);
    QCOMPARE(chosen.modbus_map, QStringLiteral("/maps/press.json"));
    QCOMPARE(link_of(chosen)->map, QStringLiteral("/maps/press.json"));
    // a source chosen explicitly wins over the last working link
    SourceSettings replay;
    replay.kind = QStringLiteral("replay");
    replay.replay_file = QStringLiteral("/data/a.hcdb");
    s.setSource(replay);
    QVERIFY(s.hasSource());
    QCOMPARE(initial_source(s).kind, QStringLiteral("replay"));
    // the app's own link is remembered once it streams, not before
    io::LinkSettings line;
    line.wire = io::Wire::line;
    line.port = QStringLiteral("/dev/ttyACM1");
    io::MockTransport src;
    s.rememberWhenUp(src, line);
    src.set_state(io::LinkState::identifying, QStringLiteral("/dev/ttyACM1"));
    QCOMPARE(s.lastWorkingLink()->wire, io::Wire::modbus_rtu);
    src.set_state(io::LinkState::streaming, QStringLiteral("/dev/ttyACM1"));
    QCOMPARE(s.lastWorkingLink()->wire, io::Wire::line);
    QCOMPARE(s.lastWorkingLink()->port, QStringLiteral("/dev/ttyACM1"));
  }
};

QTEST_MAIN(TestSettings)
#include "test_settings.moc"
