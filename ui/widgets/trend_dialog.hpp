// SPDX-License-Identifier: GPL-3.0-or-later
// Seal wear of one cylinder across campaigns (docs/acceptance.md, "Seal
// wear"): the campaigns chosen, their figures by test date in a table
// (internal leakage, starting pressures, eq. 17 K1), the leakage and eq. 17's
// K1 against the test date as a chart, and the warnings (a limit passed, a
// change above the set fraction). The figures are read off the GUI thread.
#pragma once

#include <QDialog>
#include <QStringList>

#include "accept/trend.hpp"

class QLabel;
class QListWidget;
class QDoubleSpinBox;
class QTableWidget;

namespace hydrocast::ui {

class BackgroundJob;
class ChartView;

class TrendDialog : public QDialog {
  Q_OBJECT
 public:
  explicit TrendDialog(QWidget* parent = nullptr);
  ~TrendDialog() override;
  /// Adds campaign files and reads the trend again.
  void addCampaigns(const QStringList& files);
  QTableWidget* table() const { return table_; }
  QListWidget* warnings() const { return warnings_; }
  ChartView* chart() const { return chart_; }
  QLabel* status() const { return status_; }
  const accept::Trend& trend() const { return trend_; }

 signals:
  void updated();

 private:
  void refresh();
  void show_trend();

  QStringList files_;
  accept::Trend trend_;
  BackgroundJob* job_;
  QTableWidget* table_;
  QListWidget* warnings_;
  ChartView* chart_;
  QLabel* status_;
  QDoubleSpinBox* max_change_;
};

}  // namespace hydrocast::ui
