// SPDX-License-Identifier: GPL-3.0-or-later
// The training view on a small simulated campaign (hydrocast-cli simulate):
// cancel leaves no model file (nor a partial one); the quick search
// completes, fills the CV curves and the stage-2 pair map while it runs, and
// writes a model file that loads; the plots hold drawn series.
#include <QApplication>
#include <QChartView>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <nlohmann/json.hpp>

#include "../support/source_dir.hpp"
#include "plot/chart_view.hpp"
#include "plot/plot_panel.hpp"
#include "predict/model_file.hpp"
#include "predict/realtime.hpp"
#include "report/chart.hpp"
#include "test_support.hpp"
#include "widgets/live_view.hpp"
#include "widgets/results_view.hpp"
#include "widgets/training_view.hpp"

using namespace hydrocast;
using namespace hydrocast::ui;

class TestTrainingView : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString campaign_;
  QString model_;

  /// hydrocast-cli's standard output for args (empty, with a warning, when it fails).
  static QByteArray cli(const QStringList& args) {
    QProcess p;
    p.start(qEnvironmentVariable("HC_BIN_DIR") + "/hydrocast-cli", args);
    if (!p.waitForFinished(300000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
      qWarning("hydrocast-cli %s: %s", qPrintable(args.join(' ')), p.readAllStandardError().constData());
      return {};
    }
    return p.readAllStandardOutput();
  }
  /// The numbers of v's tables taken from `source` ("evaluate", "position"):
  /// (JSON pointer into that command's --json output, value).
  static std::vector<std::pair<QString, double>> numbersFrom(ResultsView& v, const QString& source) {
    std::vector<std::pair<QString, double>> out;
    for (QTableWidget* t : v.tables())
      for (int r = 0; r < t->rowCount(); ++r)
        for (int c = 0; c < t->columnCount(); ++c) {
          const QTableWidgetItem* it = t->item(r, c);
          if (!it || it->data(Qt::UserRole + 2).toString() != source) continue;
          const QString key = it->data(Qt::UserRole).toString();
          const QVariant val = it->data(Qt::UserRole + 1);
          if (!key.isEmpty() && val.isValid()) out.emplace_back(key, val.toDouble());
        }
    return out;
  }
  /// Shows v with the test's campaign and model (and a positioning file) and
  /// waits for its evaluation; false if it did not come.
  bool evaluateIn(ResultsView& v, const QString& positioning = {}) {
    v.resize(1400, 900);
    v.show();
    if (!QTest::qWaitForWindowExposed(&v)) return false;
    v.setCampaign(campaign_);
    v.setModel(model_);
    if (!positioning.isEmpty()) v.setPositioning(positioning);
    QSignalSpy shown(&v, &ResultsView::shownChanged);
    v.evaluate();
    return QTest::qWaitFor([&] { return shown.count() == 1; }, 300000) && v.shown() != nullptr;
  }

 private slots:
  void initTestCase() {
    test::init_test_app();
    QVERIFY(dir_.isValid());
    campaign_ = dir_.filePath("small.hcdb");
    QProcess p;
    p.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    p.start(qEnvironmentVariable("HC_BIN_DIR") + "/hydrocast-cli",
            {"simulate", "--strokes", "60", "--campaign", campaign_});
    QVERIFY(p.waitForFinished(240000));
    QCOMPARE(p.exitCode(), 0);
  }

  void cancelLeavesNoModel() {
    TrainingView v;
    v.setCampaign(campaign_);
    const QString model = dir_.filePath("cancelled.json");
    v.setModelPath(model);
    QSignalSpy cancelled(&v.run(), &TrainingRun::cancelled);
    QSignalSpy finished(&v.run(), &TrainingRun::finished);
    v.trainButton()->click();
    QVERIFY(v.run().running());
    QVERIFY(v.cancelButton()->isEnabled());
    // cancel once the node search is under way
    QTRY_VERIFY_WITH_TIMEOUT(v.curves().tasks() > 0, 120000);
    v.cancelButton()->click();
    QTRY_COMPARE_WITH_TIMEOUT(cancelled.count(), 1, 60000);
    QCOMPARE(finished.count(), 0);
    QVERIFY(!QFile::exists(model));
    QVERIFY(!QFile::exists(model + ".part"));
    QVERIFY(v.trainButton()->isEnabled());
    QVERIFY(v.statusLabel()->text().contains("cancel", Qt::CaseInsensitive));
  }

  void contestOptionsReachTheRequest() {
    // the fair-contest options of docs/training.md are in the form and in the request, paper's by default
    TrainingView v;
    auto* history = v.findChild<QSpinBox*>(QStringLiteral("history-samples"));
    QVERIFY(history);
    QCOMPARE(v.request().options.history_samples, 0);  // two-point, the paper's
    QCOMPARE(v.request().options.stage2_target, std::string("change"));
    QCOMPARE(v.request().options.stage2_weights, std::string("noise"));
    QCOMPARE(v.request().options.single_inputs, std::string("paper"));
    QCOMPARE(v.request().options.residual, std::string("x0"));
    QCOMPARE(v.request().options.rows.flow_target, eval::FlowTarget::LagShifted);
    history->setValue(20);
    QCOMPARE(v.request().options.history_samples, 20);
    for (QComboBox* b : v.findChildren<QComboBox*>()) {
      for (const char* want : {"absolute", "equal", "cascade", "kinematic", "theoretical"}) {
        const int i = b->findData(QString::fromLatin1(want));
        if (i >= 0) b->setCurrentIndex(i);
      }
    }
    const eval::TrainOptions o = v.request().options;
    QCOMPARE(o.stage2_target, std::string("absolute"));
    QCOMPARE(o.stage2_weights, std::string("equal"));
    QCOMPARE(o.single_inputs, std::string("cascade"));
    QCOMPARE(o.residual, std::string("kinematic"));
    QCOMPARE(o.rows.flow_target, eval::FlowTarget::Theoretical);
    QCOMPARE(o.search, std::string("quick"));  // the other boxes keep their choice
  }

  void quickSearchFillsCurvesAndWritesModel() {
    TrainingView v;
    v.resize(1400, 900);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    v.setCampaign(campaign_);
    const QString model = dir_.filePath("quick.json");
    v.setModelPath(model);
    QCOMPARE(v.searchBox()->currentData().toString(), QString("quick"));
    QCOMPARE(v.presetBox()->currentData().toString(), QString("lm"));
    QSignalSpy finished(&v.run(), &TrainingRun::finished);
    QSignalSpy failed(&v.run(), &TrainingRun::failed);
    v.trainButton()->click();
    // the curves fill in while the search runs (before the model is written)
    QTRY_VERIFY_WITH_TIMEOUT(
        !v.curvePlot()->chart().series.empty() && !v.curvePlot()->chart().series[0].points.empty(), 120000);
    QVERIFY(finished.isEmpty());
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() + failed.count() > 0, 600000);
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.front().front().toString()));
    QVERIFY(QFile::exists(model));
    const predict::Model m = predict::load_model(model.toStdString());
    QCOMPARE(m.horizon, 0.1);
    // quick grid over 4..13: 4, 8, 13 per stage; stage 2 their 3 x 3 pairs, 3 folds each
    for (int n : {4, 8, 13}) {
      QCOMPARE(v.curves().folds("stage1", {n}), 3);
      QCOMPARE(v.curves().folds("stage3", {n}), 3);
      for (int k : {4, 8, 13}) QCOMPARE(v.curves().folds("stage2", {n, k}), 3);
    }
    const report::Chart& pm = v.pairPlot()->chart();
    QCOMPARE(pm.cells.size(), std::size_t(3));
    QVERIFY(pm.marked.has_value());  // the pair used is outlined
    QTest::qWait(300);
    const QImage curves = v.curvePlot()->grab().toImage();
    QVERIFY2(test::colour_pixels(curves, report::series_palette()[0], 40) > 30, "no stage-1 curve drawn");
    QVERIFY2(test::colour_pixels(curves, report::series_palette()[1], 40) > 30, "no stage-3 curve drawn");
    v.grab().save(test::screenshot_dir() + "/training-view.png");
    model_ = model;
  }

  void liveViewOverlaysThePrediction() {
    QVERIFY(!model_.isEmpty());
    auto m = std::make_shared<predict::Model>(predict::load_model(model_.toStdString()));
    LiveView v;
    v.resize(1400, 800);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    v.setModel(m);
    // a steady extension at 40 mm/s, 1 kHz, with readings in the middle of the training envelope
    const auto mid = [&](int i) {
      return 0.5 *
             (m->envelope.lo[static_cast<std::size_t>(i)] + m->envelope.hi[static_cast<std::size_t>(i)]);
    };
    const double speed = 0.04;
    SampleBatch b;
    for (int k = 0; k < 3000; ++k) {
      Sample s;
      s.t = k * 1e-3;
      s.measured = {mid(0), mid(1), mid(2), mid(3), 0.02 + speed * s.t};
      b.samples.push_back(s);
      if (b.samples.size() == 50) {
        v.onSamples(b);
        b.samples.clear();
      }
    }
    QCOMPARE(v.predictions().size(), std::size_t(3000 - 50));  // every sample past the dx window
    // the overlay is the real-time predictor on the same readings (exact mode beside the app's fast one)
    const predict::RealtimePredictor exact(*m, predict::ExpMode::Exact);
    const double x1 = exact.predict(v.lastFeatures()).x1;
    QVERIFY(std::abs(v.lastPrediction().x1 - x1) <= 1e-6 * std::abs(x1));
    QCOMPARE(v.lastFeatures().dx, speed * m->window);
    QTest::qWait(200);
    const QImage img = v.panels()[3]->grab(v.panels()[3]->plotArea()).toImage();
    QVERIFY2(test::colour_pixels(img, QColor(0xe3, 0x77, 0xc2), 40) > 50, "no prediction drawn");
    QVERIFY(v.envelopeLabel()->text().contains("inside"));
    // the close-now indicator: on once the prediction passes the target, not before
    const double x = v.lastFeatures().x, xp = v.lastPrediction().x1;
    QVERIFY2(xp > x, "the model predicts no advance on a steady extension");
    v.setTarget(0.5 * (x + xp));
    QVERIFY(v.closeNow());
    QCOMPARE(v.closeNowLabel()->text(), QString("CLOSE NOW"));
    v.setTarget(xp + 0.01);
    QVERIFY(!v.closeNow());
    // with a stopping-delay map of twice the horizon (constant coefficient only), the indicator
    // compares the target with x0 + 2 (x1 - x0): on between x1 and that, where it was off
    {
      const double h = m->horizon * 1e3;
      QFile mf(dir_.filePath("map.json"));
      QVERIFY(mf.open(QIODevice::WriteOnly));
      mf.write(QString(R"({"calibration": {"delay_map": {"fitted": true, "constant_ms": %1,
        "features": ["1", "P [MPa]", "Q [L/min]", "T/10 [degC]", "P^2", "Q^2", "P*Q", "1/Q"],
        "coefficients_ms": [%2, 0, 0, 0, 0, 0, 0, 0], "clamp_ms": [0, 1000]}}})")
                   .arg(h)
                   .arg(2 * h)
                   .toUtf8());
      mf.close();
      QSignalSpy changed(&v, &LiveView::delayMapChanged);
      QCOMPARE(v.loadDelayMap(mf.fileName()), QString());
      QCOMPARE(changed.count(), 1);
      QVERIFY(v.hasDelayMap());
      const double x2 = x + 2 * (xp - x);
      v.setTarget(0.5 * (xp + x2));
      QVERIFY(v.closeNow());
      QVERIFY(std::abs(v.closingPrediction() - x2) <= 1e-9);
      QVERIFY2(v.delayLabel()->text().contains(QString::number(2 * h, 'f', 1)),
               qPrintable(v.delayLabel()->text()));
      v.setTarget(x2 + 0.001);
      QVERIFY(!v.closeNow());
      // a file that is no map is refused with its reason, and the map is kept
      QFile bad(dir_.filePath("bad-map.json"));
      QVERIFY(bad.open(QIODevice::WriteOnly));
      bad.write(R"({"strategies": {}})");
      bad.close();
      QVERIFY(v.loadDelayMap(bad.fileName()).contains("no stopping-delay map"));
      QVERIFY(v.hasDelayMap());
      v.setDelayMap(std::nullopt);
      v.setTarget(0.5 * (xp + x2));
      QVERIFY(!v.closeNow());  // back to the horizon: x1 is short of the target
    }
    v.setTarget(std::nullopt);
    QVERIFY(!v.closeNow());
    // a reading far outside the training range is flagged, by input
    Sample s = b.samples.empty() ? Sample{} : b.samples.back();
    s.t = 3.0;
    s.measured = {m->envelope.hi[0] + 5e6, mid(1), mid(2), mid(3), 0.02 + speed * 3.0};
    v.onSamples({{s}});
    QVERIFY(v.lastPrediction().out_of_envelope & 1u);
    QTest::qWait(200);
    QVERIFY2(v.envelopeLabel()->text().contains("outside") && v.envelopeLabel()->text().contains("pn"),
             qPrintable(v.envelopeLabel()->text()));
    v.grab().save(test::screenshot_dir() + "/live-view-model.png");
  }

  void resultsViewShowsPositioning() {
    QVERIFY(!model_.isEmpty());
    // `hydrocast-cli position --json` on the same model: the delay map needs 24
    // training conditions (the 60-stroke campaign has 36)
    const QByteArray out = cli({"position", "--json", "--campaign", campaign_, "--model", model_,
                                "--conditions", "4", "--targets", "80,160", "--calibrate-conditions", "24"});
    QVERIFY(!out.isEmpty());
    const nlohmann::json pj = nlohmann::json::parse(out.toStdString());
    QCOMPARE(QString::fromStdString(pj.value("delay_mode", "")), QStringLiteral("map"));
    const QString file = dir_.filePath("position.json");
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(out);
    f.close();

    ResultsView v;
    QVERIFY(evaluateIn(v, file));
    // the stop-error tables: every number is the file's
    const auto cells = numbersFrom(v, "position");
    for (const auto& [key, value] : cells) {
      const nlohmann::json::json_pointer ptr(key.toStdString());
      QVERIFY(pj.contains(ptr));
      QCOMPARE(value, pj.at(ptr).get<double>());
    }
    QCOMPARE(cells.size(),
             std::size_t(2 * 3 * 4));  // measured and true x 3 strategies x (runs, mean, p95, max)
    // stop error against load and flow: the mean over the file's conditions at each set point
    int charts = 0;
    for (ChartView* c : v.charts()) {
      const report::Chart& ch = c->chart();
      if (ch.id != "positioning-load" && ch.id != "positioning-flow") continue;
      ++charts;
      const std::string key = ch.id == "positioning-load" ? "load_mpa" : "flow_lmin";
      QCOMPARE(ch.series.size(), std::size_t(3));
      for (const auto& se : ch.series)
        for (const QPointF& pt : se.points) {
          double sum = 0;
          int n = 0;
          for (const auto& cj : pj["conditions"])
            if (cj[key].get<double>() == pt.x())
              sum += cj[se.name.toStdString() + "_mean_mm"].get<double>(), ++n;
          QVERIFY(n > 0);
          QCOMPARE(pt.y(), sum / n);
        }
    }
    QCOMPARE(charts, 2);
  }

  void resultsViewShowsEvaluateNumbers() {
    QVERIFY(!model_.isEmpty());
    // the numbers of `hydrocast-cli evaluate --json` on the same model and campaign
    const QByteArray evaluated = cli({"evaluate", "--json", "--campaign", campaign_, "--model", model_});
    QVERIFY(!evaluated.isEmpty());
    const nlohmann::json ev = nlohmann::json::parse(evaluated.toStdString());
    ResultsView v;
    QVERIFY(evaluateIn(v));
    int compared = 0;
    for (const auto& [key, value] : numbersFrom(v, "evaluate")) {
      if (key.contains("latency") || key.contains("runtime")) continue;  // measured afresh
      const nlohmann::json::json_pointer ptr(key.toStdString());
      QVERIFY2(ev.contains(ptr), qPrintable(key));
      const double want = ev.at(ptr).get<double>();
      QVERIFY2(std::abs(value - want) <= 1e-9 * std::max(1.0, std::abs(want)),
               qPrintable(QString("%1: view %2, evaluate %3").arg(key).arg(value).arg(want)));
      ++compared;
    }
    QVERIFY2(compared >= 20, qPrintable(QString("only %1 numbers compared").arg(compared)));
    std::printf("results view: %d table numbers equal evaluate --json\n", compared);
    // every chart holds drawn data
    QVERIFY(v.charts().size() >= 4);
    QTest::qWait(200);
    int drawn = 0;
    for (ChartView* c : v.charts()) {
      const report::Chart& ch = c->chart();
      bool has = !ch.cells.empty();
      for (const auto& s : ch.series) has = has || !s.points.empty();
      QVERIFY2(has, qPrintable(ch.id));
      if (ch.kind == report::Chart::Kind::xy && !ch.series.empty() &&
          test::colour_pixels(c->grab().toImage(), report::series_palette()[0], 40) > 20)
        ++drawn;
    }
    QVERIFY(drawn >= 2);
    v.grab().save(test::screenshot_dir() + "/results-view.png");
    // the stroke picker: every test stroke, in the order chosen; the chosen one's curves are drawn
    const auto& all = v.shown()->stroke_curves;
    QVERIFY(all.size() >= 3);
    QVERIFY(v.strokePicker());
    QCOMPARE(v.strokePicker()->count(), static_cast<int>(all.size()));
    auto curves_of = [&](int id) -> const report::StrokeCurves& {
      for (const auto& c : all)
        if (c.id == id) return c;
      return all.front();
    };
    for (int order = 0; order < 3; ++order) {
      v.strokeOrder()->setCurrentIndex(order);
      for (int i = 1; i < v.strokePicker()->count(); ++i) {
        const auto& a = curves_of(v.strokePicker()->itemData(i - 1).toInt());
        const auto& b = curves_of(v.strokePicker()->itemData(i).toInt());
        const double ka = order == 0 ? a.load_pa : order == 1 ? a.flow_m3s : a.temp_c;
        const double kb = order == 0 ? b.load_pa : order == 1 ? b.flow_m3s : b.temp_c;
        QVERIFY2(ka <= kb, qPrintable(v.strokePicker()->itemText(i)));
      }
    }
    v.strokeOrder()->setCurrentIndex(0);
    v.strokePicker()->setCurrentIndex(v.strokePicker()->count() - 1);  // the highest load
    const int picked = v.strokePicker()->currentData().toInt();
    QCOMPARE(v.pickedCurve()->chart().id, QString("curve-%1").arg(picked));
    QCOMPARE(v.pickedError()->chart().id, QString("error-%1").arg(picked));
    // the same stroke among the report's pages draws the same points
    for (ChartView* c : v.charts())
      if (c->chart().id == v.pickedCurve()->chart().id)
        QVERIFY(c->chart().series[0].points == v.pickedCurve()->chart().series[0].points);
    // zoomed in on the chosen stroke's curves (the chart takes the wheel once it has focus)
    v.resize(1400, 900);
    v.pickedCurve()->chartView()->setFocus();
    const QPoint mid = v.pickedCurve()->chartView()->viewport()->rect().center();
    QWheelEvent wheel(QPointF(mid), QPointF(v.pickedCurve()->mapToGlobal(mid)), QPoint(), QPoint(0, 360),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(v.pickedCurve()->chartView()->viewport(), &wheel);
    QVERIFY(v.pickedCurve()->ranges().x_hi - v.pickedCurve()->ranges().x_lo <
            0.6 * (v.pickedCurve()->homeRanges().x_hi - v.pickedCurve()->homeRanges().x_lo));
    v.pickedCurve()->grab().save(test::screenshot_dir() + "/results-stroke-zoom.png");
    // this campaign's strokes are their steady middle: one phase, the whole stroke's span
    QCOMPARE(v.strokePhase()->count(), static_cast<int>(curves_of(picked).phases.size()) + 1);
    // the characteristics against the flow balance: a steady stroke moves at about
    // Qs / S0 (leakage a few per cent), and the unaccounted flow is a small part of Qs
    const double s0 = M_PI / 4 * 0.05 * 0.05;
    int checked = 0;
    for (ChartView* c : v.charts()) {
      const report::Chart& ch = c->chart();
      if (ch.id != "speed-load" && ch.id != "leakage-dp") continue;
      for (const auto& series : ch.series) {
        const double lpm = series.name.section(' ', 0, 0).toDouble();  // "4.0 L/min, 25 degC"
        QVERIFY2(lpm > 0, qPrintable(series.name));
        for (const QPointF& pt : series.points) {
          if (ch.id == "speed-load") {
            const double v_expected = lpm / 60000.0 / s0 * 1e3;  // mm/s
            QVERIFY2(pt.y() > 0.85 * v_expected && pt.y() < 1.05 * v_expected,
                     qPrintable(
                         QString("%1: %2 mm/s, Q/S0 %3 mm/s").arg(series.name).arg(pt.y()).arg(v_expected)));
          } else {
            QVERIFY2(std::abs(pt.y()) < 0.15 * lpm,
                     qPrintable(QString("%1: %2 L/min").arg(series.name).arg(pt.y())));
          }
          ++checked;
        }
      }
    }
    QVERIFY(checked >= 40);

    // exports, read back
    const QString out = dir_.filePath("exports");
    QDir().mkpath(out);
    const auto json = v.exportWeights(out + "/json", "json");
    QCOMPARE(json.size(), std::size_t(1));
    const predict::Model a = predict::load_model(model_.toStdString());
    const predict::Model b = predict::load_model(json.front().toStdString());
    QVERIFY(b.cascade.stage3.net == a.cascade.stage3.net);
    const auto csv = v.exportWeights(out + "/csv", "csv");
    QVERIFY(csv.size() >= 1);
    QFile wf(csv.front());
    QVERIFY(wf.open(QIODevice::ReadOnly));
    QVERIFY(wf.readLine().contains(","));
    const auto c99 = v.exportWeights(out + "/c", "c");
    QCOMPARE(c99.size(), std::size_t(2));
    v.exportData(out + "/data.csv");
    QFile df(out + "/data.csv");
    QVERIFY(df.open(QIODevice::ReadOnly));
    QVERIFY(df.readLine().contains("seq"));
    QVERIFY(df.size() > 1000);
    v.exportReport(out + "/report.pdf");
    QFile pf(out + "/report.pdf");
    QVERIFY(pf.open(QIODevice::ReadOnly));
    QCOMPARE(pf.read(5), QByteArray("%PDF-"));
  }
  void resultsPhasePickerZoomsToAPhase() {
    // whole strokes with a disturbance each: start-up, steady, disturbed and stopping phases
    QVERIFY(!model_.isEmpty());
    const QString disturbed = dir_.filePath("disturbed.hcdb");
    QProcess p;
    p.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    p.start(qEnvironmentVariable("HC_BIN_DIR") + "/hydrocast-cli",
            {"simulate", "--strokes", "10", "--protocol",
             QString::fromStdString(hctest::source_dir()) + "/resources/protocols/disturbed.json",
             "--campaign", disturbed});
    QVERIFY(p.waitForFinished(240000));
    QCOMPARE(p.exitCode(), 0);
    ResultsView v;
    v.resize(1400, 900);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    v.setCampaign(disturbed);
    v.setModel(model_);
    QSignalSpy shown(&v, &ResultsView::shownChanged);
    v.evaluate();
    QVERIFY(QTest::qWaitFor([&] { return shown.count() == 1; }, 300000) && v.shown());
    // the test stroke with the most phases
    const report::StrokeCurves* most = nullptr;
    for (const auto& c : v.shown()->stroke_curves)
      if (!most || c.phases.size() > most->phases.size()) most = &c;
    QVERIFY(most);
    v.strokePicker()->setCurrentIndex(v.strokePicker()->findData(most->id));
    QCOMPARE(v.pickedCurve()->chart().id, QString("curve-%1").arg(most->id));
    // the phase picker: the stroke's labelled phases, in time order; one zooms both curves to its span,
    // y fitted to the points there
    const auto& spans = most->phases;
    QVERIFY2(spans.size() >= 3, "start-up, steady and stopping at least");
    QCOMPARE(v.strokePhase()->count(), static_cast<int>(spans.size()) + 1);
    for (std::size_t k = 1; k < spans.size(); ++k) QVERIFY(spans[k].t0 > spans[k - 1].t1);
    std::size_t steady = spans.size();
    for (std::size_t k = 0; k < spans.size(); ++k)
      if (spans[k].phase == Phase::steady) steady = k;
    QVERIFY(steady < spans.size());
    v.strokePhase()->setCurrentIndex(static_cast<int>(steady) + 1);
    const auto& sp = spans[steady];
    for (ChartView* c : {v.pickedCurve(), v.pickedError()}) {
      const auto r = c->ranges();
      QVERIFY2(r.x_lo < sp.t0 && r.x_lo > sp.t0 - 0.1 * (sp.t1 - sp.t0) - 0.011 && r.x_hi > sp.t1 &&
                   r.x_hi < sp.t1 + 0.1 * (sp.t1 - sp.t0) + 0.011,
               qPrintable(QString("x %1..%2 for %3..%4").arg(r.x_lo).arg(r.x_hi).arg(sp.t0).arg(sp.t1)));
      // every point inside the span is inside the y range, and the range is no wider than 1.2 x theirs
      double lo = INFINITY, hi = -INFINITY;
      for (const auto& s : c->chart().series)
        for (const QPointF& p : s.points)
          if (p.x() >= r.x_lo && p.x() <= r.x_hi) lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
      QVERIFY(lo >= r.y_lo && hi <= r.y_hi && (r.y_hi - r.y_lo) <= 1.2 * (hi - lo) + 1e-9);
    }
    v.pickedCurve()->grab().save(test::screenshot_dir() + "/results-stroke-phase-zoom.png");
    v.strokePhase()->setCurrentIndex(0);  // the whole stroke again
    QCOMPARE(v.pickedCurve()->ranges().x_lo, v.pickedCurve()->homeRanges().x_lo);
    QCOMPARE(v.pickedCurve()->ranges().x_hi, v.pickedCurve()->homeRanges().x_hi);
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  TestTrainingView t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_training_view.moc"
