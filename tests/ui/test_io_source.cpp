// SPDX-License-Identifier: GPL-3.0-or-later
// The app on a real serial link: IoSource over io::SerialLineSource to
// hydrocast-rig on a pseudo-terminal. The operator's settings reach the rig
// as protocol commands (the piston moves at the speed the flow gives), the
// emergency stop reaches it (the rig's own log records its safe state and
// the piston stops), a pulled cable is reported and recovered, and the
// throttle conversion inverts rig::throttle_area_for.
#include <QApplication>
#include <QFile>
#include <QHostAddress>
#include <QLabel>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "../support/source_dir.hpp"
#include "io/modbus_map.hpp"
#include "io/modbus_rtu_source.hpp"
#include "io/serial_line_source.hpp"
#include "io/text_profile.hpp"
#include "rig/campaign_runner.hpp"
#include "rig/rig_config.hpp"
#include "rig_process.hpp"
#include "settings/app_settings.hpp"
#include "sources/io_source.hpp"
#include "test_support.hpp"
#include "widgets/live_view.hpp"
#include "widgets/main_window.hpp"
#include "widgets/source_dialog.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

namespace {

using test::rig_binary;
using test::RigProcess;
using test::wait_for_file;

std::unique_ptr<IoSource> serial_source(const QString& link) {
  io::SerialLineOptions o;
  o.port = link;
  o.baud = 921600;
  return std::make_unique<IoSource>(std::make_unique<io::SerialLineSource>(o), QStringLiteral("test"),
                                    true);
}

}  // namespace

class TestIoSource : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  double last_x_ = NAN;
  qint64 samples_ = 0;

  void track(IoSource& src) {
    connect(&src, &IoSource::samplesReady, this, [this](const SampleBatch& b) {
      samples_ += static_cast<qint64>(b.samples.size());
      if (!b.samples.empty()) last_x_ = b.samples.back().measured[Channel::x];
    });
  }

 private slots:
  void initTestCase() {
    test::init_test_app();
    QVERIFY(dir_.isValid());
    QVERIFY2(QFile::exists(rig_binary()), qPrintable(rig_binary()));
  }

  void commandsAndEmergencyStopReachTheRig() {
    const QString link = dir_.filePath("rig-a"), log = dir_.filePath("rig-a.log");
    RigProcess rigp(link, log);
    QVERIFY(wait_for_file(link, 5000));
    auto src = serial_source(link);
    track(*src);
    QSignalSpy up(src.get(), &IoSource::linkChanged);
    src->start();
    QTRY_VERIFY_WITH_TIMEOUT(samples_ > 200, 5000);
    QVERIFY(src->health().up);
    // extend at 6 L/min against 3 MPa: v = q / S0 on the rig file's bore
    const rig::RigConfig rig = rig::default_rig();
    rig::Setpoints u = src->lastCommand();
    u.relief25 = 3e6;
    u.valve17 = 0;
    u.throttle9 = 6.0 / 60000.0;  // the flow set point, as the protocol's TH9 carries it
    u.valve7 = 1;
    src->command(u);
    QTRY_VERIFY_WITH_TIMEOUT(std::isfinite(last_x_) && last_x_ > 0.02, 8000);
    const double x0 = last_x_;
    QTest::qWait(1000);
    const double v = (last_x_ - x0) / 1.0;  // m/s over about one second
    const double s0 = M_PI / 4 * rig.cylinder.bore * rig.cylinder.bore;
    const double v_expected = (6.0 / 60000.0) / s0;
    QVERIFY2(v > 0.7 * v_expected && v < 1.2 * v_expected,
             qPrintable(QString("speed %1 mm/s, expected about %2 mm/s").arg(v * 1e3).arg(v_expected * 1e3)));

    src->emergencyStop();
    QTest::qWait(400);  // valve 7's spool closes in about 40 ms
    const double xs = last_x_;
    QTest::qWait(600);
    QVERIFY2(std::abs(last_x_ - xs) < 0.5e-3,
             qPrintable(QString("moved %1 mm after the emergency stop").arg((last_x_ - xs) * 1e3)));
    QCOMPARE(src->lastCommand().valve7, 0);
    QCOMPARE(src->lastCommand().heater_on, false);
    src->stop();
    QFile f(log);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    QVERIFY2(text.contains("event safe"), "the rig's log shows no safe state after the emergency stop");
  }

  void modbusCommandsAndEmergencyStopReachTheRig() {
    // the same through Modbus RTU (register writes), at a rate Modbus polling keeps up with
    const QString link = dir_.filePath("rig-m"), log = dir_.filePath("rig-m.log");
    RigProcess rigp(link, log, {"--wire", "modbus", "--rate", "40"});
    QVERIFY(wait_for_file(link, 5000));
    io::ModbusOptions o;
    o.port = link;
    o.map = io::ModbusMap::load("hydrocast-rig");
    QVERIFY(!o.map.commands.empty());
    IoSource src(std::make_unique<io::ModbusRtuSource>(std::move(o)), QStringLiteral("modbus"), true);
    samples_ = 0;
    last_x_ = NAN;
    track(src);
    src.start();
    QTRY_VERIFY_WITH_TIMEOUT(samples_ > 20, 8000);
    rig::Setpoints u = src.lastCommand();
    u.relief25 = 3e6;
    u.throttle9 = 6.0 / 60000.0;
    u.valve7 = 1;
    src.command(u);
    QTRY_VERIFY_WITH_TIMEOUT(std::isfinite(last_x_) && last_x_ > 0.02, 10000);
    src.emergencyStop();
    QTest::qWait(500);
    const double xs = last_x_;
    QTest::qWait(800);
    QVERIFY2(std::abs(last_x_ - xs) < 0.5e-3,
             qPrintable(QString("moved %1 mm after the emergency stop").arg((last_x_ - xs) * 1e3)));
    src.stop();
    QFile f(log);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY2(f.readAll().contains("event safe"),
             "the rig's log shows no safe state after the emergency stop");
  }

  void textStreamThroughTheApp() {
    // a device printing lines, read through a profile without its sequence column: the app streams it
    // and says that lost lines cannot be counted
    const QString link = dir_.filePath("rig-t"), log = dir_.filePath("rig-t.log");
    RigProcess rigp(link, log, {"--wire", "text", "--rate", "200", "--garbage-every", "0.1"});
    QVERIFY(wait_for_file(link, 5000));
    io::TextProfile prof =
        io::load_text_profile(hctest::source_dir() + "/resources/text-profiles/hydrocast-rig.json");
    prof.columns[0].channel = "skip";
    prof.columns[0].unit.clear();
    const QString pf = dir_.filePath("no-seq.json");
    {
      QFile f(pf);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(QByteArray::fromStdString(io::text_profile_to_json(prof)));
    }
    QSettings().clear();
    SourceSettings s;
    s.kind = QStringLiteral("text");
    s.text_port = link;
    s.text_profile = pf;
    AppSettings().setSource(s);
    MainWindow w;
    w.show();
    QVERIFY(w.source()->name().startsWith(QLatin1String("Text stream")));
    QTRY_VERIFY_WITH_TIMEOUT(w.liveView()->ring().size() > 300, 10000);
    QTRY_VERIFY_WITH_TIMEOUT(w.linkLabel()->text().contains(QLatin1String("lost lines not counted")), 5000);
    // the readings are the rig's: at rest the displacement is near 0 mm and the oil at 24 degC
    const Sample& last = w.liveView()->ring().back();
    QVERIFY2(std::abs(last.measured.temp - 24.0) < 1.0, qPrintable(QString::number(last.measured.temp)));
    QVERIFY(std::isnan(last.measured.qs) || last.measured.qs >= 0.0);
  }

  void modbusTcpThroughTheApp() {
    // the rig serving its register map as Modbus TCP on the loopback address; the app polls it
    int port = 0;
    {
      QTcpServer probe;  // a free port, given back at once
      QVERIFY(probe.listen(QHostAddress::LocalHost, 0));
      port = probe.serverPort();
    }
    QProcess rig;
    rig.setProcessChannelMode(QProcess::ForwardedChannels);
    rig.start(qEnvironmentVariable("HC_BIN_DIR") + "/hydrocast-rig",
              {"--wire", "modbus-tcp", "--port", QString::number(port), "--rate", "100"});
    QVERIFY(rig.waitForStarted(5000));
    QTRY_VERIFY_WITH_TIMEOUT(
        [&] {
          QTcpSocket s;
          s.connectToHost(QHostAddress::LocalHost, static_cast<quint16>(port));
          return s.waitForConnected(200);
        }(),
        5000);
    QSettings().clear();
    SourceSettings s;
    s.kind = QStringLiteral("modbus-tcp");
    s.modbus_tcp_host = QStringLiteral("127.0.0.1");
    s.modbus_tcp_port = port;
    s.modbus_tcp_map = QStringLiteral("hydrocast-rig");
    AppSettings().setSource(s);
    {
      MainWindow w;
      w.show();
      QVERIFY2(w.source()->name().startsWith(QLatin1String("Modbus TCP")), qPrintable(w.source()->name()));
      QTRY_VERIFY_WITH_TIMEOUT(w.liveView()->ring().size() > 150, 10000);
      const Sample& last = w.liveView()->ring().back();
      QVERIFY2(std::abs(last.measured.temp - 24.0) < 1.0, qPrintable(QString::number(last.measured.temp)));
    }
    // any register map reaches the link: a third-party module's is read, and takes no set points
    SourceSettings rtu;
    rtu.kind = QStringLiteral("modbus-rtu");
    rtu.modbus_port = QStringLiteral("/dev/ttyUSB0");
    rtu.modbus_map = QStringLiteral("generic-daq");
    const auto l = link_of(rtu);
    QVERIFY(l && l->wire == io::Wire::modbus_rtu && l->map == QStringLiteral("generic-daq"));
    QVERIFY(!io::takes_commands(*l));
    QVERIFY(!link_of(SourceSettings{}));  // the simulated rig is no link
    // the settings round trip through the source dialog
    SourceDialog d(AppSettings().source());
    QCOMPARE(d.settings().kind, QStringLiteral("modbus-tcp"));
    QCOMPARE(d.settings().modbus_tcp_port, port);
    QCOMPARE(d.settings().modbus_tcp_map, QStringLiteral("hydrocast-rig"));
    rig.terminate();
    QVERIFY(rig.waitForFinished(5000));
  }

  void cablePullIsReportedAndRecovered() {
    const QString link = dir_.filePath("rig-b"), log = dir_.filePath("rig-b.log");
    RigProcess rigp(link, log, {"--disconnect-after", "1.5", "--reconnect-after", "1"});
    QVERIFY(wait_for_file(link, 5000));
    auto src = serial_source(link);
    track(*src);
    QList<bool> states;
    connect(src.get(), &IoSource::linkChanged, this, [&](bool up, const QString&) { states.push_back(up); });
    samples_ = 0;
    src->start();
    QTRY_VERIFY_WITH_TIMEOUT(states.size() >= 1, 5000);
    QCOMPARE(states.front(), true);  // connecting is not a lost link
    QTRY_VERIFY_WITH_TIMEOUT(states.size() >= 2, 6000);
    QCOMPARE(states[1], false);  // the pull
    const qint64 before = samples_;
    QTRY_VERIFY_WITH_TIMEOUT(states.size() >= 3 && samples_ > before + 200, 8000);
    QCOMPARE(states[2], true);  // back, and streaming
    QTRY_VERIFY_WITH_TIMEOUT(src->health().stats.reconnects >= 1, 2000);
    src->stop();
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  TestIoSource t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_io_source.moc"
