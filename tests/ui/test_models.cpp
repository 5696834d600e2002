// SPDX-License-Identifier: GPL-3.0-or-later
// Models and helpers without widgets: min/max decimation against a brute
// force, the matrix text parser, the event filter proxy, the settings facade.
#include <QtTest>
#include <cmath>
#include <deque>
#include <sstream>

#include "models/event_log_model.hpp"
#include "plot/sample_ring.hpp"
#include "presenters/matrix_text.hpp"
#include "settings/app_settings.hpp"
#include "test_support.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

class TestModels : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::init_test_app(); }

  void decimationKeepsExtremes() {
    SampleRing ring(5000);
    std::vector<Sample> in;
    for (int i = 0; i < 12000; ++i) {  // wraps the ring
      Sample s;
      s.t = i * 1e-3;
      s.measured.pn = std::sin(i * 0.01) * 1e6 + (i == 11000 ? 5e6 : 0.0);
      in.push_back(s);
    }
    ring.push(in);
    QCOMPARE(ring.size(), size_t(5000));
    QCOMPARE(ring.at(0).t, in[7000].t);
    std::vector<PlotPoint> out;
    ring.decimate(Channel::pn, 7.0, 11.999, 100, 1e-6, out);
    QVERIFY(out.size() <= 200);
    double mx = -1e9, mn = 1e9;
    for (const auto& p : out) {
      mx = std::max(mx, p.y);
      mn = std::min(mn, p.y);
    }
    double bmx = -1e9, bmn = 1e9;
    for (int i = 7000; i < 12000; ++i) {
      bmx = std::max(bmx, in[static_cast<size_t>(i)].measured.pn * 1e-6);
      bmn = std::min(bmn, in[static_cast<size_t>(i)].measured.pn * 1e-6);
    }
    QCOMPARE(mx, bmx);  // the spike survives
    QCOMPARE(mn, bmn);
    for (size_t i = 1; i < out.size(); ++i) QVERIFY(out[i].x >= out[i - 1].x);
  }

  void ringMatchesADeque() {
    // batches of every size, a clear on the way, wraps: the ring against a std::deque of the last 700
    SampleRing ring(700);
    std::deque<double> ref;
    std::size_t pushed = 0;
    int k = 0;
    for (int round = 0; round < 60; ++round) {
      if (round == 25) {
        ring.clear();
        ref.clear();
        pushed = 0;
      }
      std::vector<Sample> b(static_cast<std::size_t>((round * 37) % 230));
      for (auto& s : b) {
        s.t = k++ * 1e-3;
        ref.push_back(s.t);
        if (ref.size() > 700) ref.pop_front();
      }
      ring.push(b);
      pushed += b.size();
      QCOMPARE(ring.size(), ref.size());
      QCOMPARE(ring.pushed(), pushed);
      for (std::size_t i = 0; i < ref.size(); ++i) QCOMPARE(ring.at(i).t, ref[i]);
      if (!ref.empty()) QCOMPARE(ring.at(ring.nearest(ref[ref.size() / 2] + 0.0004)).t, ref[ref.size() / 2]);
    }
    QCOMPARE(ring.capacity(), std::size_t(700));
  }

  void matrixText() {
    const auto v = parse_axis("1.5:0.5:3, 5");
    QVERIFY(v);
    QCOMPARE(v->size(), size_t(5));
    QCOMPARE(v->back(), 5.0);
    QCOMPARE(format_axis(*v), std::string("1.5:0.5:3, 5"));
    std::string err;
    QVERIFY(!parse_axis("1, x", &err));
    QVERIFY(err.find("x") != std::string::npos);
    QVERIFY(!parse_axis("3:0.5:1"));
    QVERIFY(!parse_axis(""));
  }

  void eventFilterAndExport() {
    EventLogModel m;
    EventFilterProxy p;
    p.setSourceModel(&m);
    for (const char* k : {"setpoint", "command", "alarm", "command"}) {
      Event e;
      e.kind = k;
      e.message = std::string("valve \"7\" ") + k;
      e.device_time = 1.5;
      m.append(e);
    }
    QCOMPARE(p.rowCount(), 4);
    p.setKinds({"command"});
    QCOMPARE(p.rowCount(), 2);
    p.setKinds({});
    p.setText("ALARM");
    QCOMPARE(p.rowCount(), 1);
    std::ostringstream os;
    QCOMPARE(write_events_csv(m.events(), os), size_t(4));
    QVERIFY(os.str().find("1.500,,alarm,\"valve \"\"7\"\" alarm\"") != std::string::npos);
  }

  void settingsRoundTrip() {
    QSettings().clear();
    AppSettings s;
    QCOMPARE(s.source().kind, QString("simulated"));
    SourceSettings src;
    src.kind = "serial";
    src.serial_port = "/tmp/ttyV0";
    s.setSource(src);
    for (int i = 0; i < 10; ++i) s.addRecentCampaign(QString("/c%1.hcdb").arg(i));
    AppSettings t;
    QCOMPARE(t.source().kind, QString("serial"));
    QCOMPARE(t.source().serial_port, QString("/tmp/ttyV0"));
    QCOMPARE(t.recentCampaigns().size(), AppSettings::kMaxRecent);
    QCOMPARE(t.lastCampaign(), QString("/c9.hcdb"));
    QCOMPARE(QSettings().value("schema_version").toInt(), AppSettings::kSchemaVersion);
  }
};

QTEST_GUILESS_MAIN(TestModels)
#include "test_models.moc"
