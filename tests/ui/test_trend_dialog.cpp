// SPDX-License-Identifier: GPL-3.0-or-later
// The seal-wear dialog on three acceptance campaigns of one cylinder whose
// seal leaks more each time (K1 x 1, 1.5, 2.25), added out of date order:
// the table in date order with the leakage growing by the K1 ratios (within
// 10 %), the chart's points, the warnings, and a campaign of another
// cylinder refused by name; a screenshot.
#include <QLabel>
#include <QListWidget>
#include <QTableWidget>
#include <QtTest>

#include "accept/twin_runner.hpp"
#include "plot/chart_view.hpp"
#include "test_support.hpp"
#include "widgets/trend_dialog.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

namespace {
QString make_campaign(const QTemporaryDir& dir, const QString& name, double k1_factor,
                      const std::string& serial, const std::string& date) {
  rig::RigConfig rig = rig::default_rig();
  rig.cylinder.k1_ref *= k1_factor;
  const accept::Plan full = accept::default_plan();
  accept::Plan p = full;
  p.steps = {*full.find(accept::StepId::starting_pressure_extend),
             *full.find(accept::StepId::internal_leakage)};
  accept::RunInfo info;
  info.serial = serial;
  info.date = date;
  const accept::Run run = accept::run_plan_on_twin(rig, p, info);
  const QString path = dir.filePath(name);
  auto store = CampaignStore::create(path.toStdString());
  store.set_rig_json(rig::rig_to_json(rig));
  accept::save_run(store, run);
  return path;
}
}  // namespace

class TestTrendDialog : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::init_test_app(); }

  void showsTheWearInDateOrder() {
    QTemporaryDir dir;
    const QString a = make_campaign(dir, "a.hcdb", 1.0, "HC-7", "2026-01-10");
    const QString b = make_campaign(dir, "b.hcdb", 1.5, "HC-7", "2026-04-10");
    const QString c = make_campaign(dir, "c.hcdb", 2.25, "HC-7", "2026-07-10");
    TrendDialog d;
    d.show();
    QSignalSpy updated(&d, &TrendDialog::updated);
    d.addCampaigns({c, a, b});
    QTRY_VERIFY_WITH_TIMEOUT(updated.count() >= 1 && d.table()->rowCount() == 3, 20000);
    QCOMPARE(d.table()->item(0, 0)->text(), QStringLiteral("2026-01-10"));
    QCOMPARE(d.table()->item(2, 1)->text(), QStringLiteral("c.hcdb"));
    const auto& pts = d.trend().points;
    QCOMPARE(pts.size(), size_t(3));
    for (int i = 1; i < 3; ++i) QVERIFY(std::abs(pts[i].leakage / pts[i - 1].leakage / 1.5 - 1.0) < 0.10);
    QCOMPARE(d.chart()->chart().series.at(0).points.size(), size_t(3));
    QCOMPARE(d.chart()->chart().series.at(0).points.at(2).x(), 181.0);  // days from 10 January to 10 July
    QVERIFY(d.warnings()->count() >= 2);                                // +50 % twice
    QVERIFY(d.status()->text().contains(QStringLiteral("HC-7")));
    d.grab().save(test::screenshot_dir() + QStringLiteral("/seal-wear.png"));

    const QString other = make_campaign(dir, "other.hcdb", 1.0, "HC-8", "2026-08-01");
    updated.clear();
    d.addCampaigns({other});
    QTRY_VERIFY_WITH_TIMEOUT(updated.count() >= 1, 20000);
    QVERIFY(d.status()->text().contains(QStringLiteral("other.hcdb")));
  }
};

QTEST_MAIN(TestTrendDialog)
#include "test_trend_dialog.moc"
