// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/trend_dialog.hpp"

#include <QDate>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "plot/chart_view.hpp"
#include "presenters/background_job.hpp"

namespace hydrocast::ui {

namespace {
QString num(double v, char f, int prec) {
  return std::isfinite(v) ? QLocale().toString(v, f, prec) : QStringLiteral("–");
}

/// Days of an ISO date after the first point's (the chart's x); the point's index when a date is missing.
double days_after(const std::string& date, const std::string& first, int index) {
  const QDate d = QDate::fromString(QString::fromStdString(date), Qt::ISODate);
  const QDate f = QDate::fromString(QString::fromStdString(first), Qt::ISODate);
  return d.isValid() && f.isValid() ? static_cast<double>(f.daysTo(d)) : static_cast<double>(index);
}
}  // namespace

TrendDialog::TrendDialog(QWidget* parent) : QDialog(parent), job_(new BackgroundJob(this)) {
  setWindowTitle(tr("Seal wear"));
  auto* v = new QVBoxLayout(this);
  auto* top = new QHBoxLayout;
  auto* add = new QPushButton(tr("Add campaigns\u2026"), this);
  auto* clear = new QPushButton(tr("Clear"), this);
  max_change_ = new QDoubleSpinBox(this);
  max_change_->setRange(1.0, 500.0);
  max_change_->setValue(25.0);
  max_change_->setSuffix(QStringLiteral(" %"));
  top->addWidget(add);
  top->addWidget(clear);
  top->addStretch(1);
  top->addWidget(new QLabel(tr("Warn at a change above"), this));
  top->addWidget(max_change_);
  v->addLayout(top);
  status_ =
      new QLabel(tr("Add the campaigns of one cylinder (acceptance runs or prediction campaigns)."), this);
  v->addWidget(status_);
  table_ = new QTableWidget(0, 6, this);
  table_->setObjectName(QStringLiteral("trend-table"));
  table_->setHorizontalHeaderLabels({tr("Date"), tr("Campaign"), tr("Internal leakage [mL/min]"),
                                     tr("Starting pressure, extending [MPa]"),
                                     tr("Starting pressure, retracting [MPa]"), tr("eq. 17 K1 [m³/(s·Pa)]")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  v->addWidget(table_);
  chart_ = new ChartView(this);
  chart_->setAspect(0.35);
  v->addWidget(chart_, 1);
  warnings_ = new QListWidget(this);
  warnings_->setObjectName(QStringLiteral("trend-warnings"));
  warnings_->setMaximumHeight(110);
  v->addWidget(warnings_);
  auto* close = new QPushButton(tr("Close"), this);
  auto* bottom = new QHBoxLayout;
  bottom->addStretch(1);
  bottom->addWidget(close);
  v->addLayout(bottom);
  resize(900, 640);

  connect(add, &QPushButton::clicked, this, [this] {
    addCampaigns(
        QFileDialog::getOpenFileNames(this, tr("Campaigns of one cylinder"), {}, tr("Campaigns (*.hcdb)")));
  });
  connect(clear, &QPushButton::clicked, this, [this] {
    files_.clear();
    refresh();
  });
  connect(max_change_, &QDoubleSpinBox::valueChanged, this, &TrendDialog::refresh);
  connect(close, &QPushButton::clicked, this, &QDialog::accept);
}

TrendDialog::~TrendDialog() = default;

void TrendDialog::addCampaigns(const QStringList& files) {
  for (const auto& f : files)
    if (!files_.contains(f)) files_ << f;
  refresh();
}

void TrendDialog::refresh() {
  if (job_->running()) {
    connect(job_, &BackgroundJob::idle, this, &TrendDialog::refresh, Qt::SingleShotConnection);
    return;
  }
  const QStringList files = files_;
  const double max_change = max_change_->value() / 100.0;
  status_->setText(tr("Reading %1 campaigns\u2026").arg(files.size()));
  job_->start<accept::Trend>(
      [files, max_change] {
        std::vector<accept::TrendPoint> pts;
        for (const auto& f : files) pts.push_back(accept::trend_point(f.toStdString()));
        accept::TrendOptions o;
        o.max_change = max_change;
        return accept::seal_trend(pts, o);
      },
      [this](std::shared_ptr<accept::Trend> t) {
        trend_ = std::move(*t);
        show_trend();
      },
      [this](const QString& msg) {
        status_->setText(msg);
        emit updated();
      });
}

void TrendDialog::show_trend() {
  const auto& pts = trend_.points;
  table_->setRowCount(static_cast<int>(pts.size()));
  for (int r = 0; r < table_->rowCount(); ++r) {
    const auto& p = pts[static_cast<size_t>(r)];
    const QString cells[] = {QString::fromStdString(p.date), QString::fromStdString(p.campaign),
                             num(p.leakage, 'f', 1),         num(p.start_extend, 'f', 3),
                             num(p.start_retract, 'f', 3),   num(p.eq17_k1, 'e', 3)};
    for (int c = 0; c < 6; ++c) {
      auto* it = new QTableWidgetItem(cells[c]);
      if (c >= 2) it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, it);
    }
  }
  warnings_->clear();
  for (const auto& w : trend_.warnings)
    warnings_->addItem(QStringLiteral("%1 · %2: %3")
                           .arg(QString::fromStdString(w.campaign), QString::fromStdString(w.figure),
                                QString::fromStdString(w.message)));
  report::Chart c;
  c.id = QStringLiteral("seal-wear");
  c.title = tr("Internal leakage over time");
  c.x = {tr("days after the first test"), QStringLiteral("d"), false, {}, {}};
  c.y = {tr("internal leakage"), QStringLiteral("mL/min"), false, 0.0, {}};
  report::Series leak, k1;
  leak.name = tr("acceptance run");
  leak.style = report::Series::Style::line_points;
  k1.name = tr("eq. 17 K1 × 10 MPa (ordinary strokes)");
  k1.style = report::Series::Style::line_points;
  const std::string first = pts.empty() ? std::string() : pts.front().date;
  constexpr double rated_dp = 10e6;  // K1 as a leakage at 10 MPa, beside the measured one
  for (size_t i = 0; i < pts.size(); ++i) {
    const double x = days_after(pts[i].date, first, static_cast<int>(i));
    if (std::isfinite(pts[i].leakage)) leak.points.emplace_back(x, pts[i].leakage);
    if (std::isfinite(pts[i].eq17_k1)) k1.points.emplace_back(x, pts[i].eq17_k1 * rated_dp * 60e6);
  }
  c.series = {leak, k1};
  chart_->setChart(c);
  status_->setText(
      trend_.serial.empty()
          ? tr("No campaign with a cylinder serial number.")
          : tr("Cylinder %1: %2 campaigns").arg(QString::fromStdString(trend_.serial)).arg(pts.size()));
  emit updated();
}

}  // namespace hydrocast::ui
