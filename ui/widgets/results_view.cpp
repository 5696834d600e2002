// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/results_view.hpp"

#include <QComboBox>
#include <QFileDialog>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>

#include "plot/chart_view.hpp"
#include "report/exports.hpp"

namespace hydrocast::ui {

namespace {
constexpr int kKeyRole = Qt::UserRole;
constexpr int kValueRole = Qt::UserRole + 1;
constexpr int kSourceRole = Qt::UserRole + 2;
}  // namespace

namespace {
// the exports, on paths captured on the GUI thread (they run off it)
std::vector<QString> export_weights_to(const QString& model, const QString& dir, const QString& format) {
  std::vector<QString> out;
  for (const auto& p : report::export_weights(
           model.toStdString(), report::weight_format_from_string(format.toStdString()), dir.toStdString()))
    out.push_back(QString::fromStdString(p.string()));
  return out;
}
QString export_data_to(const QString& campaign, const QString& csv) {
  const std::size_t rows = report::export_data_csv(campaign.toStdString(), csv.toStdString());
  return ResultsView::tr("%1 rows to %2").arg(rows).arg(csv);
}
QString export_report_to(const QString& campaign, const QString& model, const QString& positioning,
                         const QString& file) {
  report::ReportInputs in;
  in.campaign = campaign.toStdString();
  in.model = model.toStdString();
  if (!positioning.isEmpty()) in.positioning = positioning.toStdString();
  const report::ReportResult r = report::export_report(in, file.toStdString());
  return ResultsView::tr("%1 (%2 pages, %3 kB)")
      .arg(file)
      .arg(r.pages)
      .arg(static_cast<double>(r.bytes) / 1024.0, 0, 'f', 0);
}
}  // namespace

ResultsView::ResultsView(QWidget* parent) : QWidget(parent) {
  auto* top = new QHBoxLayout();
  model_edit_ = new QLineEdit(this);
  model_edit_->setPlaceholderText(tr("model file (.json)"));
  auto* browse = new QPushButton(tr("Browse\u2026"), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Model file"), model_edit_->text(),
                                                   tr("HydroCast model (*.json)"));
    if (!f.isEmpty()) model_edit_->setText(f);
  });
  evaluate_ = new QPushButton(tr("Evaluate"), this);
  evaluate_->setObjectName(QStringLiteral("evaluate-button"));
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setEnabled(false);
  export_weights_ = new QPushButton(tr("Export weights"), this);
  auto* wmenu = new QMenu(export_weights_);
  const std::pair<QString, QString> formats[] = {{tr("JSON (model file)"), QStringLiteral("json")},
                                                 {tr("CSV (weights, scalers)"), QStringLiteral("csv")},
                                                 {tr("C99 header and source"), QStringLiteral("c")}};
  for (const auto& [label, fmt] : formats) {
    const QString f = fmt;
    wmenu->addAction(label, this, [this, f] {
      const QString dir = QFileDialog::getExistingDirectory(this, tr("Folder for the exported weights"));
      if (dir.isEmpty()) return;
      runExport(tr("weights"), [m = model(), dir, f] {
        return ResultsView::tr("%1 files in %2").arg(export_weights_to(m, dir, f).size()).arg(dir);
      });
    });
  }
  export_weights_->setMenu(wmenu);
  export_data_ = new QPushButton(tr("Export data (CSV)\u2026"), this);
  connect(export_data_, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Campaign data"), QString(), tr("CSV (*.csv)"));
    if (!f.isEmpty()) runExport(tr("data"), [c = campaign_, f] { return export_data_to(c, f); });
  });
  export_report_ = new QPushButton(tr("Export report\u2026"), this);
  connect(export_report_, &QPushButton::clicked, this, [this] {
    const QString f =
        QFileDialog::getSaveFileName(this, tr("Report"), QString(), tr("PDF (*.pdf);;HTML (*.html)"));
    if (!f.isEmpty())
      runExport(tr("report"), [c = campaign_, m = model(), pos = positioning_edit_->text(), f] {
        return export_report_to(c, m, pos, f);
      });
  });
  positioning_edit_ = new QLineEdit(this);
  positioning_edit_->setPlaceholderText(tr("positioning results (hydrocast-cli position --json), optional"));
  positioning_edit_->setToolTip(
      tr("With a positioning file the stop errors of the valve-closing strategies "
         "are shown per condition."));
  top->addWidget(new QLabel(tr("Model:"), this));
  top->addWidget(model_edit_, 1);
  top->addWidget(browse);
  top->addWidget(evaluate_);
  top->addWidget(cancel_);
  top->addSpacing(16);
  top->addWidget(export_weights_);
  top->addWidget(export_data_);
  top->addWidget(export_report_);

  bar_ = new QProgressBar(this);
  bar_->setRange(0, 1000);
  bar_->setMaximumHeight(14);
  bar_->setTextVisible(false);
  status_ = new QLabel(tr("Choose a model and press Evaluate."), this);
  status_->setWordWrap(true);

  auto* split = new QSplitter(Qt::Horizontal, this);
  sections_ = new QListWidget(split);
  sections_->setMaximumWidth(260);
  scroll_ = new QScrollArea(split);
  scroll_->setWidgetResizable(true);
  content_ = new QWidget(scroll_);
  content_layout_ = new QVBoxLayout(content_);
  content_layout_->addStretch(1);
  scroll_->setWidget(content_);
  split->addWidget(sections_);
  split->addWidget(scroll_);
  split->setStretchFactor(1, 1);
  connect(sections_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && row < static_cast<int>(section_boxes_.size()))
      scroll_->verticalScrollBar()->setValue(section_boxes_[static_cast<std::size_t>(row)]->y());
  });

  auto* prow = new QHBoxLayout();
  prow->addWidget(new QLabel(tr("Positioning:"), this));
  prow->addWidget(positioning_edit_, 1);
  auto* pbrowse = new QPushButton(tr("Browse\u2026"), this);
  connect(pbrowse, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Positioning results"), positioning_edit_->text(),
                                                   tr("JSON (*.json)"));
    if (!f.isEmpty()) positioning_edit_->setText(f);
  });
  prow->addWidget(pbrowse);
  auto* lay = new QVBoxLayout(this);
  lay->addLayout(top);
  lay->addLayout(prow);
  lay->addWidget(bar_);
  lay->addWidget(status_);
  lay->addWidget(split, 1);

  connect(evaluate_, &QPushButton::clicked, this, &ResultsView::evaluate);
  connect(cancel_, &QPushButton::clicked, this, [this] { job_.cancel(); });
  auto* t = new QTimer(this);
  t->setInterval(100);
  connect(t, &QTimer::timeout, this, [this] {
    if (job_.running()) bar_->setValue(static_cast<int>(std::lround(1000 * progress_.load())));
  });
  t->start();
}

ResultsView::~ResultsView() = default;

void ResultsView::setCampaign(const QString& path) { campaign_ = path; }
void ResultsView::setModel(const QString& path) { model_edit_->setText(path); }
QString ResultsView::model() const { return model_edit_->text(); }

void ResultsView::evaluate() {
  if (campaign_.isEmpty() || model().isEmpty()) {
    status_->setText(tr("Open a campaign and choose a model file first."));
    return;
  }
  report::ReportInputs in;
  in.campaign = campaign_.toStdString();
  in.model = model().toStdString();
  if (!positioning_edit_->text().isEmpty()) in.positioning = positioning_edit_->text().toStdString();
  in.all_stroke_curves = true;  // the stroke picker offers every test stroke
  progress_ = 0.0;
  in.progress = [this](double f, const std::string&) {
    progress_ = f;
    return !job_.cancelled();
  };
  const bool ok = job_.start<report::Report>([in] { return report::build_report(in); },
                                             [this](std::shared_ptr<report::Report> r) {
                                               evaluate_->setEnabled(true);
                                               cancel_->setEnabled(false);
                                               bar_->setValue(1000);
                                               showReport(std::move(r));
                                             },
                                             [this](const QString& msg) {
                                               evaluate_->setEnabled(true);
                                               cancel_->setEnabled(false);
                                               bar_->setValue(0);
                                               status_->setText(tr("Evaluation failed: %1").arg(msg));
                                             });
  if (!ok) return;
  evaluate_->setEnabled(false);
  cancel_->setEnabled(true);
  status_->setText(tr("Evaluating %1 on the test strokes of %2\u2026").arg(model(), campaign_));
}

void ResultsView::clearContent() {
  for (QWidget* w : section_boxes_) w->deleteLater();
  section_boxes_.clear();
  tables_.clear();
  charts_.clear();
  stroke_pick_ = stroke_order_ = nullptr;  // deleted with their section
  picked_curve_ = picked_error_ = nullptr;
  sections_->clear();
}

void ResultsView::showReport(std::shared_ptr<report::Report> r) {
  clearContent();
  report_ = std::move(r);
  int at = 0;
  for (const report::Section& s : report_->sections) {
    auto* box = new QGroupBox(s.title, content_);
    box->setObjectName(s.id);
    auto* bl = new QVBoxLayout(box);
    if (s.id == QLatin1String("curves") && !report_->stroke_curves.empty()) {
      // any test stroke's curves, chosen from a list ordered by its condition
      auto* row = new QHBoxLayout;
      row->addWidget(new QLabel(tr("Stroke:"), box));
      stroke_pick_ = new QComboBox(box);
      stroke_pick_->setObjectName(QStringLiteral("stroke-picker"));
      stroke_order_ = new QComboBox(box);
      stroke_order_->setObjectName(QStringLiteral("stroke-order"));
      stroke_order_->addItems({tr("by load"), tr("by flow"), tr("by temperature"), tr("by scenario")});
      row->addWidget(stroke_pick_, 1);
      row->addWidget(new QLabel(tr("Order:"), box));
      row->addWidget(stroke_order_);
      stroke_phase_ = new QComboBox(box);
      stroke_phase_->setObjectName(QStringLiteral("stroke-phase"));
      stroke_phase_->setToolTip(tr("Zoom both curves to a phase of the stroke"));
      row->addWidget(new QLabel(tr("Phase:"), box));
      row->addWidget(stroke_phase_);
      bl->addLayout(row);
      for (ChartView** v : {&picked_curve_, &picked_error_}) {
        *v = new ChartView(box);
        (*v)->setAspect(0.34);
        (*v)->setWheelNeedsFocus(true);
        (*v)->setUnits(units_);
        (*v)->setMinimumHeight(280);
        bl->addWidget(*v);
      }
      picked_curve_->setObjectName(QStringLiteral("picked-curve"));
      picked_error_->setObjectName(QStringLiteral("picked-error"));
      connect(stroke_order_, &QComboBox::currentIndexChanged, this, &ResultsView::fillStrokePicker);
      connect(stroke_pick_, &QComboBox::currentIndexChanged, this, &ResultsView::showPickedStroke);
      connect(stroke_phase_, &QComboBox::currentIndexChanged, this, &ResultsView::showPickedPhase);
      fillStrokePicker();
    }
    for (const report::Block& b : s.blocks) {
      switch (b.kind) {
        case report::Block::Kind::paragraph: {
          auto* l = new QLabel(b.text, box);
          l->setWordWrap(true);
          l->setTextInteractionFlags(Qt::TextSelectableByMouse);
          bl->addWidget(l);
          break;
        }
        case report::Block::Kind::table: {
          const report::Table& t = b.table;
          if (!t.caption.isEmpty()) {
            auto* cap = new QLabel(QStringLiteral("<b>%1</b>").arg(t.caption.toHtmlEscaped()), box);
            cap->setWordWrap(true);
            bl->addWidget(cap);
          }
          auto* w = new QTableWidget(static_cast<int>(t.rows.size()), static_cast<int>(t.header.size()), box);
          w->setObjectName(t.id);
          QStringList header;
          for (const QString& h : t.header) header << h;
          w->setHorizontalHeaderLabels(header);
          w->verticalHeader()->setVisible(false);
          w->setEditTriggers(QAbstractItemView::NoEditTriggers);
          for (std::size_t i = 0; i < t.rows.size(); ++i)
            for (std::size_t k = 0; k < t.rows[i].size() && k < t.header.size(); ++k) {
              const report::Cell& c = t.rows[i][k];
              auto* item = new QTableWidgetItem(c.text);
              if (c.value) {
                item->setData(kValueRole, *c.value);
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
              }
              item->setData(kKeyRole, c.key);
              item->setData(kSourceRole, c.source);
              if (c.strong) {
                QFont f = item->font();
                f.setBold(true);
                item->setFont(f);
              }
              w->setItem(static_cast<int>(i), static_cast<int>(k), item);
            }
          w->resizeColumnsToContents();
          w->horizontalHeader()->setStretchLastSection(true);
          w->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
          int h = w->horizontalHeader()->height() + 4;
          for (int i = 0; i < w->rowCount(); ++i) h += w->rowHeight(i);
          w->setFixedHeight(h);
          bl->addWidget(w);
          tables_.push_back(w);
          break;
        }
        case report::Block::Kind::chart: {
          auto* c = new ChartView(box);
          c->setObjectName(b.chart.id);
          c->setAspect(b.chart_height);
          c->setWheelNeedsFocus(true);  // the wheel scrolls the page until the chart is clicked
          c->setUnits(units_);
          c->setChart(b.chart);
          c->setMinimumHeight(280);
          bl->addWidget(c);
          charts_.push_back(c);
          break;
        }
      }
    }
    content_layout_->insertWidget(at++, box);
    section_boxes_.push_back(box);
    sections_->addItem(s.title);
  }
  status_->setText(tr("%1 \u2013 %2 sections, %3 tables, %4 charts (generated %5)")
                       .arg(report_->title)
                       .arg(report_->sections.size())
                       .arg(tables_.size())
                       .arg(charts_.size())
                       .arg(report_->created_utc));
  emit shownChanged();
}

void ResultsView::setUnits(const Units& u) {
  units_ = u;
  for (ChartView* c : charts_) c->setUnits(u);
  for (ChartView* c : {picked_curve_, picked_error_})
    if (c) c->setUnits(u);
  if (stroke_pick_) fillStrokePicker();  // the conditions in the user's units
}

void ResultsView::fillStrokePicker() {
  if (!report_ || !stroke_pick_) return;
  const auto& all = report_->stroke_curves;
  std::vector<std::size_t> order(all.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const int by = stroke_order_->currentIndex();
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const report::StrokeCurves &x = all[a], &y = all[b];
    switch (by) {
      case 1:
        return std::tie(x.flow_m3s, x.load_pa, x.id) < std::tie(y.flow_m3s, y.load_pa, y.id);
      case 2:
        return std::tie(x.temp_c, x.load_pa, x.id) < std::tie(y.temp_c, y.load_pa, y.id);
      case 3:
        return std::tie(x.scenario, x.load_pa, x.id) < std::tie(y.scenario, y.load_pa, y.id);
      default:
        return std::tie(x.load_pa, x.flow_m3s, x.id) < std::tie(y.load_pa, y.flow_m3s, y.id);
    }
  });
  const int keep = stroke_pick_->currentIndex() >= 0 ? stroke_pick_->currentData().toInt() : -1;
  const QSignalBlocker b(stroke_pick_);
  stroke_pick_->clear();
  for (std::size_t i : order) {
    const report::StrokeCurves& c = all[i];
    QString text = tr("stroke %1 \u2013 %2, %3, %4")
                       .arg(c.id)
                       .arg(units_.format(Channel::pn, c.load_pa), units_.format(Channel::qs, c.flow_m3s),
                            units_.format(Channel::temp, c.temp_c));
    if (!c.scenario.isEmpty()) text += QStringLiteral(", ") + c.scenario;
    stroke_pick_->addItem(text, c.id);
  }
  const int at = stroke_pick_->findData(keep);
  stroke_pick_->setCurrentIndex(at >= 0 ? at : 0);
  showPickedStroke();
}

void ResultsView::showPickedStroke() {
  if (!report_ || !stroke_pick_ || stroke_pick_->currentIndex() < 0) return;
  const int id = stroke_pick_->currentData().toInt();
  const QSignalBlocker b(stroke_phase_);
  stroke_phase_->clear();
  stroke_phase_->addItem(tr("whole stroke"));
  for (const report::StrokeCurves& c : report_->stroke_curves) {
    if (c.id != id) continue;
    picked_curve_->setChart(c.curve);
    picked_error_->setChart(c.error);
    for (std::size_t k = 0; k < c.phases.size(); ++k) {
      const auto& span = c.phases[k];
      stroke_phase_->addItem(
          tr("%1, %2 – %3 s")
              .arg(phase_name(span.phase))
              .arg(QLocale().toString(span.t0, 'f', 2), QLocale().toString(span.t1, 'f', 2)),
          static_cast<int>(k));
    }
  }
  stroke_phase_->setEnabled(stroke_phase_->count() > 1);
}

QString ResultsView::phase_name(Phase p) {
  switch (p) {
    case Phase::startup:
      return tr("start-up");
    case Phase::steady:
      return tr("steady");
    case Phase::disturbed:
      return tr("disturbed");
    case Phase::stopping:
      return tr("stopping");
    case Phase::unknown:
      break;
  }
  return tr("unlabelled");
}

void ResultsView::showPickedPhase() {
  if (!report_ || !stroke_pick_ || !stroke_phase_) return;
  const int id = stroke_pick_->currentData().toInt();
  const int k = stroke_phase_->currentIndex() > 0 ? stroke_phase_->currentData().toInt() : -1;
  for (const report::StrokeCurves& c : report_->stroke_curves) {
    if (c.id != id) continue;
    if (k < 0 || k >= static_cast<int>(c.phases.size())) {
      picked_curve_->resetZoom();
      picked_error_->resetZoom();
      return;
    }
    const auto& span = c.phases[static_cast<std::size_t>(k)];
    // a little either side, so that the phase's first and last samples are not on the frame
    const double pad = std::max(0.02 * (span.t1 - span.t0), 0.01);
    for (ChartView* v : {picked_curve_, picked_error_}) v->showX(span.t0 - pad, span.t1 + pad);
  }
}

std::vector<QString> ResultsView::exportWeights(const QString& dir, const QString& format) {
  return export_weights_to(model(), dir, format);
}
QString ResultsView::exportData(const QString& csv) { return export_data_to(campaign_, csv); }
QString ResultsView::exportReport(const QString& file) {
  return export_report_to(campaign_, model(), positioning_edit_->text(), file);
}
void ResultsView::setPositioning(const QString& path) { positioning_edit_->setText(path); }

void ResultsView::runExport(const QString& what, std::function<QString()> work) {
  const bool ok = job_.start<QString>(
      std::move(work),
      [this, what](std::shared_ptr<QString> msg) { status_->setText(tr("Exported %1: %2").arg(what, *msg)); },
      [this, what](const QString& msg) { status_->setText(tr("Export of %1 failed: %2").arg(what, msg)); });
  if (ok)
    status_->setText(tr("Exporting %1\u2026").arg(what));
  else
    status_->setText(tr("Wait for the running job to finish."));
}

}  // namespace hydrocast::ui
