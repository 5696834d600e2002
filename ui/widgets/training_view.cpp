// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/training_view.hpp"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>

#include "eval/summary.hpp"
#include "plot/chart_view.hpp"

namespace hydrocast::ui {

namespace {

QString duration_text(double s) {
  if (s < 0) return QStringLiteral("\u2013");
  const int t = static_cast<int>(std::lround(s));
  if (t < 60) return TrainingView::tr("%1 s").arg(t);
  return TrainingView::tr("%1 min %2 s").arg(t / 60).arg(t % 60, 2, 10, QLatin1Char('0'));
}

std::vector<int> grid(int lo, int hi, bool quick) {
  std::vector<int> g;
  if (hi < lo) std::swap(lo, hi);
  if (quick) {
    g.push_back(lo);
    if (hi - lo >= 2) g.push_back((lo + hi) / 2);
    if (hi > lo) g.push_back(hi);
  } else {
    for (int n = lo; n <= hi; ++n) g.push_back(n);
  }
  return g;
}

QString hidden_text(const std::vector<int>& v) {
  QStringList parts;
  for (int h : v) parts << QString::number(h);
  return parts.size() == 1 ? parts.front() : QStringLiteral("(%1)").arg(parts.join(QStringLiteral(", ")));
}

}  // namespace

TrainingView::TrainingView(QWidget* parent) : QWidget(parent) {
  auto* form_box = new QWidget(this);
  auto* form = new QVBoxLayout(form_box);
  form->setContentsMargins(0, 0, 0, 0);

  auto* data = new QGroupBox(tr("Data"), form_box);
  auto* fd = new QFormLayout(data);
  campaign_label_ = new QLabel(tr("no campaign open"), data);
  campaign_label_->setWordWrap(true);
  fd->addRow(tr("Campaign:"), campaign_label_);
  auto* mrow = new QHBoxLayout();
  model_edit_ = new QLineEdit(data);
  model_edit_->setPlaceholderText(tr("model file (.json)"));
  auto* browse = new QPushButton(tr("Browse\u2026"), data);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Model file"), model_edit_->text(),
                                                   tr("HydroCast model (*.json)"));
    if (!f.isEmpty()) model_edit_->setText(f);
  });
  mrow->addWidget(model_edit_, 1);
  mrow->addWidget(browse);
  fd->addRow(tr("Model file:"), mrow);
  fd->addRow(tr("Split:"), new QLabel(tr("by stroke, 6 : 2 : 2 (training : validation : test)"), data));
  seed_ = new QSpinBox(data);
  seed_->setRange(1, 1000000);
  seed_->setValue(1);
  fd->addRow(tr("Seed:"), seed_);
  horizon_ = new QDoubleSpinBox(data);
  horizon_->setRange(10, 500);
  horizon_->setDecimals(0);
  horizon_->setSingleStep(10);
  horizon_->setValue(100);
  horizon_->setSuffix(tr(" ms"));
  fd->addRow(tr("Horizon:"), horizon_);
  form->addWidget(data);

  auto* search = new QGroupBox(tr("Node search"), form_box);
  auto* fs = new QFormLayout(search);
  search_ = new QComboBox(search);
  search_->addItem(tr("Quick: 3 node counts, 3 folds"), QStringLiteral("quick"));
  search_->addItem(tr("Full: every node count"), QStringLiteral("full"));
  fs->addRow(tr("Search:"), search_);
  folds_ = new QSpinBox(search);
  folds_->setRange(2, 20);
  folds_->setValue(10);
  fs->addRow(tr("Folds (full search):"), folds_);
  const QString stage_names[3] = {tr("Stage 1 (flow) nodes:"), tr("Stage 2 (next state) nodes, each layer:"),
                                  tr("Stage 3 (displacement) nodes:")};
  for (int i = 0; i < 3; ++i) {
    auto* row = new QHBoxLayout();
    lo_[i] = new QSpinBox(search);
    hi_[i] = new QSpinBox(search);
    lo_[i]->setRange(1, 64);
    hi_[i]->setRange(1, 64);
    lo_[i]->setValue(4);
    hi_[i]->setValue(13);
    row->addWidget(lo_[i]);
    row->addWidget(new QLabel(tr("to"), search));
    row->addWidget(hi_[i]);
    row->addStretch(1);
    fs->addRow(stage_names[i], row);
  }
  pick_ = new QComboBox(search);
  pick_->addItem(tr("Paper's rule"), QStringLiteral("paper"));
  pick_->addItem(tr("Fewest nodes within 5 %"), QStringLiteral("fewest"));
  pick_->setItemData(
      0, tr("Smallest CV error; for stage 2 the fewest nodes with every output within 10 % of its best"),
      Qt::ToolTipRole);
  pick_->setItemData(1, tr("The fewest hidden nodes whose CV RMSE is within 5 % of the best"),
                     Qt::ToolTipRole);
  fs->addRow(tr("Pick rule:"), pick_);
  preset_ = new QComboBox(search);
  preset_->addItem(tr("Levenberg\u2013Marquardt"), QStringLiteral("lm"));
  preset_->addItem(tr("Paper preset (batch BP, \u03c9(t))"), QStringLiteral("paper"));
  preset_->setItemData(0, tr("MATLAB trainlm semantics, early stopping on the validation strokes"),
                       Qt::ToolTipRole);
  preset_->setItemData(1,
                       tr("Batch backpropagation, learning rate 0.03, at most 2000 iterations, the adaptive "
                          "decreasing weight \u03c9(t)"),
                       Qt::ToolTipRole);
  fs->addRow(tr("Trainer:"), preset_);
  form->addWidget(search);

  // inputs and targets of the contest (docs/training.md "A fair contest")
  auto* contest = new QGroupBox(tr("Inputs and targets"), form_box);
  auto* fc = new QFormLayout(contest);
  history_ = new QSpinBox(contest);
  history_->setObjectName(QStringLiteral("history-samples"));
  history_->setRange(1, 200);
  history_->setValue(1);
  history_->setSpecialValueText(tr("two-point (paper)"));
  history_->setSuffix(tr(" samples"));
  history_->setToolTip(
      tr("The displacement change dx from the least-squares slope over the last N samples, as the kinematic "
         "baseline fits it; the paper uses the two-point change over the window"));
  // the minimum (1, shown as two-point) is no slope: 2 samples and up are a slope
  fc->addRow(tr("Displacement history:"), history_);
  auto combo = [&](const QString& label, std::initializer_list<std::pair<QString, QString>> items) {
    auto* b = new QComboBox(contest);
    for (const auto& [text, data] : items) b->addItem(text, data);
    fc->addRow(label, b);
    return b;
  };
  flow_target_ =
      combo(tr("Stage 1 learns:"),
            {{tr("the measured flow, shifted by the sensor's lag"), "lag"},
             {tr("the measured flow at t0"), "measured"},
             {tr("the flow from the displacement (eq. 20; no flow meter needed)"), "theoretical"}});
  flow_target_->setObjectName(QStringLiteral("flow-target"));
  stage2_target_ = combo(tr("Stage 2 learns:"), {{tr("each state's change over the horizon"), "change"},
                                                 {tr("the next state itself (version 1)"), "absolute"}});
  stage2_weights_ = combo(tr("Stage 2 loss:"), {{tr("each output weighed by its noise"), "noise"},
                                                {tr("every output alike (version 1)"), "equal"}});
  single_inputs_ =
      combo(tr("Single BP inputs:"), {{tr("the paper's (with the measured flow)"), "paper"},
                                      {tr("the cascade's (without the measured flow)"), "cascade"}});
  residual_ =
      combo(tr("Single BP and stage 3 learn:"), {{tr("the change x1 \u2212 x0 (paper)"), "x0"},
                                                 {tr("x1 over the kinematic extrapolation"), "kinematic"}});
  form->addWidget(contest);

  auto* buttons = new QHBoxLayout();
  train_ = new QPushButton(tr("Train"), form_box);
  train_->setObjectName(QStringLiteral("train-button"));
  cancel_ = new QPushButton(tr("Cancel"), form_box);
  cancel_->setObjectName(QStringLiteral("cancel-training-button"));
  cancel_->setEnabled(false);
  buttons->addWidget(train_);
  buttons->addWidget(cancel_);
  buttons->addStretch(1);
  form->addLayout(buttons);
  bar_ = new QProgressBar(form_box);
  bar_->setRange(0, 1000);
  bar_->setValue(0);
  bar_->setFormat(QStringLiteral("%p %"));
  form->addWidget(bar_);
  status_ = new QLabel(tr("Ready."), form_box);
  status_->setWordWrap(true);
  form->addWidget(status_);
  picks_ = new QLabel(form_box);
  picks_->setWordWrap(true);
  picks_->setTextFormat(Qt::RichText);
  form->addWidget(picks_);
  form->addStretch(1);

  auto* charts = new QWidget(this);
  auto* cl = new QVBoxLayout(charts);
  curve_plot_ = new ChartView(charts);
  curve_plot_->setObjectName(QStringLiteral("cv-curve-plot"));
  curve_plot_->setAspect(0.45);
  pair_plot_ = new ChartView(charts);
  pair_plot_->setObjectName(QStringLiteral("pair-map-plot"));
  pair_plot_->setAspect(0.55);
  cl->addWidget(curve_plot_, 1);
  cl->addWidget(pair_plot_, 1);

  auto* scroll = new QScrollArea(this);
  scroll->setWidget(form_box);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(470);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* lay = new QHBoxLayout(this);
  lay->addWidget(scroll, 0);
  lay->addWidget(charts, 1);

  connect(train_, &QPushButton::clicked, this, &TrainingView::startTraining);
  connect(cancel_, &QPushButton::clicked, this, [this] {
    run_.cancel();
    status_->setText(tr("Cancelling\u2026"));
  });
  connect(&run_, &TrainingRun::progress, this, [this](double f, const QString& what, double eta) {
    bar_->setValue(static_cast<int>(std::lround(1000 * f)));
    status_->setText(
        tr("%1 \u2013 %2 % \u2013 about %3 left").arg(what).arg(100 * f, 0, 'f', 1).arg(duration_text(eta)));
  });
  connect(&run_, &TrainingRun::cvTask, this, [this](const QString& st, const QList<int>& h, int k, double s) {
    curves_.add(st, h, k, s);
    charts_dirty_ = true;
  });
  // the charts follow the search at 5 Hz, however fast the folds come in
  auto* t = new QTimer(this);
  t->setInterval(200);
  connect(t, &QTimer::timeout, this, [this] {
    if (charts_dirty_) refreshCharts();
  });
  t->start();
  connect(
      &run_, &TrainingRun::finished, this, [this](const QString& path, const QString& summary, double secs) {
        setRunning(false);
        bar_->setValue(1000);
        eval::ModelSummary sum;
        try {
          sum = eval::summary_from_json(nlohmann::json::parse(summary.toStdString()));
        } catch (const std::exception&) {
          // the model is written; a summary this view cannot read only leaves the picks empty
        }
        QString text = QStringLiteral("<table><tr><th></th><th>%1</th><th>%2</th><th>%3</th></tr>")
                           .arg(tr("paper's rule"), tr("fewest nodes"), tr("the paper reports"));
        const char* st[3] = {"stage1", "stage2", "stage3"};
        for (int i = 0; i < 3; ++i) {
          const auto it = sum.picks.find(st[i]);
          const eval::StagePicks s = it == sum.picks.end() ? eval::StagePicks{} : it->second;
          const auto rep = eval::paper_reported_picks().find(st[i]);
          text += QStringLiteral(
                      "<tr><td>%1</td><td align=center>%2</td><td align=center>%3</td>"
                      "<td align=center>%4</td></tr>")
                      .arg(tr("Stage %1").arg(i + 1), hidden_text(s.paper_rule), hidden_text(s.fewest_rule),
                           rep == eval::paper_reported_picks().end() ? QString() : hidden_text(rep->second));
        }
        text += QStringLiteral("</table>");
        picks_->setText(text);
        const auto p2 = sum.picks.find("stage2");
        const std::vector<int> pick2 = p2 == sum.picks.end() ? std::vector<int>{} : p2->second.used;
        refreshCharts(pick2);
        status_->setText(tr("Model written to %1 in %2.").arg(path, duration_text(secs)));
        emit modelTrained(path);
      });
  connect(&run_, &TrainingRun::failed, this, [this](const QString& msg) {
    setRunning(false);
    status_->setText(tr("Training failed: %1").arg(msg));
  });
  connect(&run_, &TrainingRun::cancelled, this, [this] {
    setRunning(false);
    bar_->setValue(0);
    status_->setText(tr("Training cancelled; no model was written."));
  });
  refreshCharts();
}

TrainingView::~TrainingView() = default;

void TrainingView::setCampaign(const QString& path) {
  campaign_ = path;
  campaign_label_->setText(path.isEmpty() ? tr("no campaign open") : path);
  if (model_edit_->text().isEmpty() && !path.isEmpty()) {
    const QFileInfo fi(path);
    model_edit_->setText(fi.dir().filePath(fi.completeBaseName() + QStringLiteral("-model.json")));
  }
  train_->setEnabled(!path.isEmpty() && !run_.running());
}

void TrainingView::setModelPath(const QString& path) { model_edit_->setText(path); }
QString TrainingView::modelPath() const { return model_edit_->text(); }

TrainingRequest TrainingView::request() const {
  TrainingRequest r;
  r.campaign = campaign_;
  r.model = model_edit_->text();
  eval::TrainOptions& o = r.options;
  o.search = search_->currentData().toString().toStdString();
  o.preset = preset_->currentData().toString().toStdString();
  o.pick = pick_->currentData().toString().toStdString();
  o.folds = folds_->value();
  o.seed = static_cast<std::uint64_t>(seed_->value());
  o.rows.horizon = horizon_->value() / 1000.0;
  o.history_samples = history_->value() >= 2 ? history_->value() : 0;
  o.stage2_target = stage2_target_->currentData().toString().toStdString();
  o.stage2_weights = stage2_weights_->currentData().toString().toStdString();
  o.single_inputs = single_inputs_->currentData().toString().toStdString();
  o.rows.flow_target = eval::flow_target_from_string(flow_target_->currentData().toString().toStdString());
  o.residual = residual_->currentData().toString().toStdString();
  const bool quick = o.search == "quick";
  const char* names[3] = {"stage1", "stage2", "stage3"};
  for (int i = 0; i < 3; ++i) o.stage_grids[names[i]] = grid(lo_[i]->value(), hi_[i]->value(), quick);
  o.stage_grids["single_bp"] = grid(lo_[2]->value(), hi_[2]->value(), quick);
  return r;
}

void TrainingView::startTraining() {
  curves_.clear();
  refreshCharts();
  picks_->clear();
  bar_->setValue(0);
  if (run_.start(request())) {
    setRunning(true);
    status_->setText(tr("Loading the campaign\u2026"));
  }
}

void TrainingView::setRunning(bool running) {
  train_->setEnabled(!running && !campaign_.isEmpty());
  cancel_->setEnabled(running);
}

void TrainingView::refreshCharts(const std::vector<int>& pick2) {
  charts_dirty_ = false;
  report::Chart c =
      curves_.curves(tr("CV error over hidden nodes (paper Figs. 8, 9, 13)"),
                     {QStringLiteral("stage1"), QStringLiteral("stage3"), QStringLiteral("single_bp")});
  const QString labels[3] = {tr("stage 1 (flow)"), tr("stage 3 (displacement)"), tr("single BP, one layer")};
  for (std::size_t i = 0; i < c.series.size() && i < 3; ++i) c.series[i].name = labels[i];
  curve_plot_->setChart(std::move(c));
  pair_plot_->setChart(curves_.pairMap(pick2));
}

}  // namespace hydrocast::ui
