// SPDX-License-Identifier: GPL-3.0-or-later
// Campaign -> Import data...: files in the manner of real exports (a German
// spreadsheet behind a preamble, raw ADC counts with a sample index and no flow
// meter, a microcontroller log with junk lines, date-times) through the dialog:
// what it guesses, the mapping, two-point calibration, typed set points,
// detected strokes, the saved profile offered again for the same header and
// read by `hydrocast-cli import-csv --profile` to the same samples, a refusal
// naming the line, cancel, and the main window's menu entry.
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QProgressBar>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "data/campaign_store.hpp"
#include "test_support.hpp"
#include "widgets/import_dialog.hpp"
#include "widgets/main_window.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

namespace {

void write(const QString& path, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(text);
}

/// A German spreadsheet export of a whole stroke: rest, extension at 20 mm/s, rest; 100 Hz.
QByteArray german(double p1_bar) {
  QByteArray s =
      "Messprotokoll;Prüfstand 3\nDatum;20.12.2026\n\n"
      "Zeit [s];P1 [bar];P2 [bar];Q [l/min];T [°C];Weg [mm]\n";
  double x = 0;
  for (int k = 0; k < 400; ++k) {
    if (k >= 100 && k < 300) x += 0.2;
    s += QByteArray::number(k * 0.01, 'f', 2).replace('.', ',') + ';' +
         QByteArray::number(p1_bar + 0.001 * k, 'f', 3).replace('.', ',') + ";3,1;5,0;40,2;" +
         QByteArray::number(x, 'f', 2).replace('.', ',') + '\n';
  }
  return s;
}

int row_of(const ImportDialog& d, const QString& column) {
  return static_cast<int>(d.header().indexOf(column));
}

bool wait_import(ImportDialog& d, QSignalSpy& done) {
  return QTest::qWaitFor([&] { return !d.importing(); }, 60000) && (done.count() > 0 || done.wait(5000));
}

}  // namespace

class TestImportDialog : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    test::init_test_app();
    QVERIFY(dir_.isValid());
  }

  void germanSpreadsheetMappedSavedAndOfferedAgain() {
    const QString file = dir_.filePath("messung.csv"), camp = dir_.filePath("german.hcdb");
    write(file, german(12.5));
    ImportDialog d(camp);
    d.show();
    QVERIFY(QTest::qWaitForWindowExposed(&d));
    QVERIFY(d.setFile(file));
    // the guesses
    QCOMPARE(d.delimiterBox()->currentData().toChar(), QChar(';'));
    QCOMPARE(d.decimalBox()->currentIndex(), 1);
    QCOMPARE(d.headerLineBox()->value(), 4);
    QCOMPARE(d.header(),
             QStringList({"Zeit [s]", "P1 [bar]", "P2 [bar]", "Q [l/min]", "T [°C]", "Weg [mm]"}));
    QCOMPARE(d.previewTable()->columnCount(), 6);
    QCOMPARE(d.previewTable()->item(0, 1)->text(), QString("12,500"));
    // the mapping, a typed set point, detected strokes
    d.setMapping(row_of(d, "Zeit [s]"), "t", "s");
    d.setMapping(row_of(d, "P1 [bar]"), "pn", "bar");
    d.setMapping(row_of(d, "P2 [bar]"), "pr", "bar");
    d.setMapping(row_of(d, "Q [l/min]"), "qs", "Lmin");
    d.setMapping(row_of(d, "T [°C]"), "T", "C");
    d.setMapping(row_of(d, "Weg [mm]"), "x", "mm");
    d.setSetPoints(2.5, 5.0, 40.0);
    d.setDetectStrokes(true);
    QVERIFY(d.saveProfile("Prüfstand 3"));
    QCoreApplication::processEvents();  // the table places its cell widgets
    d.grab().save(test::screenshot_dir() + "/import-dialog.png");
    QSignalSpy done(&d, &ImportDialog::imported);
    QVERIFY(d.startImport());
    QVERIFY(wait_import(d, done));
    QVERIFY2(d.status()->text().contains("1 strokes"), qPrintable(d.status()->text()));
    {
      auto store = CampaignStore::open(camp.toStdString());
      const auto strokes = store.strokes(true);
      QCOMPARE(strokes.size(), std::size_t(1));
      const Stroke& k = strokes[0];
      // the piston moves 0.2 mm per row from row 100 on: the first more than 0.2 mm above rest is row 101
      // (t = 1.01 s, 12.5 bar + 0.001 bar per row)
      QCOMPARE(k.t_start, 1.01);
      QVERIFY(std::abs(k.samples.front().measured.pn - (12.5 + 0.101) * 1e5) < 1e-6);
      QCOMPARE(k.condition.load_pa, 2.5e6);
      QCOMPARE(k.condition.temp_c, 40.0);
      QVERIFY(store.unassigned_samples().size() + k.samples.size() == 400);
    }

    // the next file with the same header: the profile is chosen and its mapping filled in
    const QString file2 = dir_.filePath("messung2.csv");
    write(file2, german(20.0));
    ImportDialog d2(dir_.filePath("german2.hcdb"));
    QVERIFY(d2.setFile(file2));
    QCOMPARE(d2.profileBox()->currentText(), QString("Prüfstand 3"));
    QCOMPARE(d2.channelOf(row_of(d2, "P1 [bar]")), QString("pn"));
    QCOMPARE(d2.unitOf(row_of(d2, "P1 [bar]")), QString("bar"));
    QCOMPARE(d2.options().detect_strokes, true);
    QCOMPARE(d2.options().set_load_pa, 2.5e6);

    // the saved profile is the CLI's: import-csv --profile gives the same samples as the dialog
    QDir pd(ImportDialog::profileDir());
    const QStringList saved = pd.entryList({"*.json"});
    QCOMPARE(saved.size(), 1);
    const QString cli_camp = dir_.filePath("german-cli.hcdb");
    QProcess p;
    p.start(qEnvironmentVariable("HC_BIN_DIR") + "/hydrocast-cli",
            {"import-csv", "--create", "--campaign", cli_camp, "--csv", file, "--profile",
             pd.filePath(saved[0])});
    QVERIFY(p.waitForFinished(60000));
    QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    auto a = CampaignStore::open(camp.toStdString()), b = CampaignStore::open(cli_camp.toStdString());
    const auto sa = a.strokes(true), sb = b.strokes(true);
    QCOMPARE(sa.size(), sb.size());
    QCOMPARE(sa[0].samples.size(), sb[0].samples.size());
    for (std::size_t i = 0; i < sa[0].samples.size(); ++i) {
      QCOMPARE(sa[0].samples[i].t, sb[0].samples[i].t);
      QCOMPARE(sa[0].samples[i].measured.pn, sb[0].samples[i].measured.pn);
      QCOMPARE(sa[0].samples[i].measured.x, sb[0].samples[i].measured.x);
    }
  }

  void rawCountsWithTwoPointCalibrationAndNoFlowMeter() {
    const QString file = dir_.filePath("counts.tsv"), camp = dir_.filePath("counts.hcdb");
    QByteArray s = "index\tADC0\tADC1\tADC2\tADC3\n";
    for (int k = 0; k < 50; ++k)
      s += QByteArray::number(k) + '\t' + QByteArray::number(2048 + k) + "\t400\t1800\t" +
           QByteArray::number(10 * k) + '\n';
    write(file, s);
    ImportDialog d(camp);
    QVERIFY(d.setFile(file));
    QCOMPARE(d.delimiterBox()->currentData().toChar(), QChar('\t'));
    QCOMPARE(d.headerLineBox()->value(), 1);
    d.setMapping(row_of(d, "index"), "");
    d.setMapping(row_of(d, "ADC0"), "pn", "MPa");
    d.setMapping(row_of(d, "ADC1"), "pr", "MPa");
    d.setMapping(row_of(d, "ADC2"), "T", "C");
    d.setMapping(row_of(d, "ADC3"), "x", "mm");
    // 0 counts is 0 MPa, 4095 counts 25 MPa; the temperature 0 counts -50 °C, 4000 counts 150 °C
    QVERIFY(d.setTwoPoint(row_of(d, "ADC0"), 0, 0, 4095, 25));
    QVERIFY(d.setTwoPoint(row_of(d, "ADC1"), 0, 0, 4095, 25));
    QVERIFY(d.setTwoPoint(row_of(d, "ADC2"), 0, -50, 4000, 150));
    QVERIFY(!d.setTwoPoint(row_of(d, "ADC3"), 5, 0, 5, 1));  // one raw value twice: no line
    QCOMPARE(d.scaleOf(row_of(d, "ADC2")).first, 0.05);
    d.setScale(row_of(d, "ADC3"), 0.01, 0.0);  // 0.01 mm per count
    d.setRate(1000.0);
    QSignalSpy done(&d, &ImportDialog::imported);
    QVERIFY(d.startImport());
    QVERIFY(wait_import(d, done));
    QVERIFY2(d.status()->text().contains("no flow column"), qPrintable(d.status()->text()));
    QVERIFY2(d.status()->text().contains("index"), qPrintable(d.status()->text()));
    auto store = CampaignStore::open(camp.toStdString());
    const auto strokes = store.strokes(true);
    QCOMPARE(strokes.size(), std::size_t(1));
    const auto& k = strokes[0].samples;
    QCOMPARE(k.size(), std::size_t(50));
    QVERIFY(std::abs(k[10].measured.pn - 2058.0 * 25.0 / 4095.0 * 1e6) < 1e-3);
    QVERIFY(std::abs(k[10].measured.temp - (1800 * 0.05 - 50)) < 1e-9);
    QVERIFY(std::abs(k[10].measured.x - 1e-3) < 1e-12);
    QCOMPARE(k[10].t, 0.01);
    QVERIFY(std::isnan(k[10].measured.qs));
  }

  void junkLineRefusedNamingItsLineAndNothingStored() {
    const QString file = dir_.filePath("board.log"), camp = dir_.filePath("board.hcdb");
    write(file,
          "HydroDAQ v0.3 booting\nADC ready\nt,p1,p2,q,T,x\n0.000,1.20,0.31,5.00,40.1,0.00\n"
          "0.010,1.21,0.31,5.00,40.1,0.50\nbrown-out reset\n0.020,1.22,0.32,5.01,40.1,1.00\n");
    ImportDialog d(camp);
    QVERIFY(d.setFile(file));
    QCOMPARE(d.headerLineBox()->value(), 3);
    for (const auto& [col, ch, unit] : {std::tuple{"t", "t", "s"},
                                        {"p1", "pn", "MPa"},
                                        {"p2", "pr", "MPa"},
                                        {"q", "qs", "Lmin"},
                                        {"T", "T", "C"},
                                        {"x", "x", "mm"}})
      d.setMapping(row_of(d, col), ch, unit);
    QSignalSpy failed(&d, &ImportDialog::importFailed);
    QVERIFY(d.startImport());
    QVERIFY(QTest::qWaitFor([&] { return !d.importing(); }, 60000));
    QVERIFY(failed.count() == 1 || failed.wait(5000));
    QVERIFY2(d.status()->text().contains("row 6"), qPrintable(d.status()->text()));
    QVERIFY(!QFile::exists(camp));  // all or nothing: not even an empty campaign
  }

  void dateTimesAndCancel() {
    // ISO date-times across midnight; then a large file whose import is cancelled
    const QString file = dir_.filePath("iso.csv");
    QByteArray s = "when;pn;pr;T;x\n";
    for (int k = 0; k < 200000; ++k) {
      const int ms = 86399000 + 10 * k;  // from 23:59:59.000 on the 20th
      const int day = 20 + ms / 86400000, in_day = ms % 86400000;
      s += QString("2026-12-%1T%2:%3:%4.%5Z;1,0;0,3;40;%6\n")
               .arg(day)
               .arg(in_day / 3600000, 2, 10, QChar('0'))
               .arg(in_day / 60000 % 60, 2, 10, QChar('0'))
               .arg(in_day / 1000 % 60, 2, 10, QChar('0'))
               .arg(in_day % 1000, 3, 10, QChar('0'))
               .arg(QString::number(k * 0.001, 'f', 3).replace('.', ','))
               .toUtf8();
    }
    write(file, s);
    const QString camp = dir_.filePath("iso.hcdb");
    ImportDialog d(camp);
    QVERIFY(d.setFile(file));
    QCOMPARE(d.decimalBox()->currentIndex(), 1);
    d.setMapping(0, "t", "iso");
    d.setMapping(1, "pn", "MPa");
    d.setMapping(2, "pr", "MPa");
    d.setMapping(3, "T", "C");
    d.setMapping(4, "x", "mm");
    QVERIFY(d.options().iso_time);
    QSignalSpy failed(&d, &ImportDialog::importFailed);
    QVERIFY(d.startImport());
    d.cancelImport();
    QVERIFY(QTest::qWaitFor([&] { return !d.importing(); }, 60000));
    QVERIFY(failed.count() == 1 || failed.wait(5000));
    QVERIFY2(d.status()->text().contains("cancelled"), qPrintable(d.status()->text()));
    QVERIFY(!QFile::exists(camp));
    // the same import let run: t counts on across midnight
    QSignalSpy done(&d, &ImportDialog::imported);
    QVERIFY(d.startImport());
    QVERIFY(wait_import(d, done));
    QCOMPARE(d.progressBar()->value(), 1000);
    auto store = CampaignStore::open(camp.toStdString());
    const auto k = store.strokes(true).at(0).samples;
    QCOMPARE(k.size(), std::size_t(200000));
    QVERIFY(std::abs(k[100].t - 1.0) < 1e-9);  // 00:00:00.000 on the 21st
    QVERIFY(std::abs(k.back().t - 1999.99) < 1e-6);
  }

  void labviewFileReadAsItsHeaderSays() {
    // a LabVIEW measurement file: tab-separated, decimal comma, one x column, a comment column
    QByteArray f =
        "LabVIEW Measurement\t\nWriter_Version\t2\nReader_Version\t2\nSeparator\tTab\n"
        "Decimal_Separator\t,\nX_Columns\tOne\n***End_of_Header***\t\n\n"
        "Channels\t5\nDelta_X\t0,010000\t0,010000\t0,010000\t0,010000\t0,010000\n"
        "***End_of_Header***\t\nX_Value\tp_A\tp_B\tq\ttemp\tpos\tComment\n";
    for (int k = 0; k < 30; ++k)
      f += QByteArray::number(k * 0.01, 'f', 6).replace('.', ',') +
           "\t1,500000\t0,300000\t5,000000\t40,000000\t" +
           QByteArray::number(k * 0.5, 'f', 6).replace('.', ',') + "\n";
    const QString file = dir_.filePath("rig.lvm"), camp = dir_.filePath("lvm.hcdb");
    write(file, f);
    ImportDialog d(camp);
    QVERIFY(d.setFile(file));
    QVERIFY2(d.status()->text().contains("LabVIEW"), qPrintable(d.status()->text()));
    QCOMPARE(d.delimiterBox()->currentData().toChar(), QChar('\t'));
    QCOMPARE(d.decimalBox()->currentIndex(), 1);
    QCOMPARE(d.headerLineBox()->value(), 12);
    QCOMPARE(d.channelOf(0), QString("t"));  // X_Value is the time
    for (const auto& [col, ch, unit] : {std::tuple{"p_A", "pn", "MPa"},
                                        {"p_B", "pr", "MPa"},
                                        {"q", "qs", "Lmin"},
                                        {"temp", "T", "C"},
                                        {"pos", "x", "mm"}})
      d.setMapping(row_of(d, col), ch, unit);
    QSignalSpy done(&d, &ImportDialog::imported);
    QVERIFY(d.startImport());
    QVERIFY(wait_import(d, done));
    auto store = CampaignStore::open(camp.toStdString());
    const auto k = store.strokes(true).at(0).samples;
    QCOMPARE(k.size(), std::size_t(30));
    QVERIFY(std::abs(k[29].t - 0.29) < 1e-12);
    QVERIFY(std::abs(k[29].measured.x - 14.5e-3) < 1e-12);
    QVERIFY(std::abs(k[0].measured.pn - 1.5e6) < 1e-6);
  }

  void theMenuOpensItOnTheOpenCampaign() {
    MainWindow w;
    const QString camp = dir_.filePath("window.hcdb");
    QVERIFY(w.newCampaign(camp));
    ImportDialog* d = w.openImport();
    QVERIFY(d);
    QCOMPARE(QFileInfo(d->campaign()), QFileInfo(camp));
    QVERIFY(d->setFile(dir_.filePath("messung.csv")));  // the profile saved above is chosen
    QCOMPARE(d->profileBox()->currentText(), QString("Prüfstand 3"));
    QSignalSpy done(d, &ImportDialog::imported);
    QVERIFY(d->startImport());
    QVERIFY(wait_import(*d, done));
    // the window logged the import in the campaign's event log
    auto store = CampaignStore::open(camp.toStdString());
    bool logged = false;
    for (const auto& e : store.events()) logged = logged || e.kind == "import";
    QVERIFY(logged);
    d->close();
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  TestImportDialog t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_import_dialog.moc"
