// SPDX-License-Identifier: GPL-3.0-or-later
// The campaign's strokes as a table: condition (matrix position, load,
// flow, temperature) and status with its reason, display units.
#pragma once

#include <QAbstractTableModel>
#include <vector>

#include "data/sample.hpp"

namespace hydrocast::ui {

class StrokeListModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { kId, kCondition, kLoad, kFlow, kTemp, kStatus, kReason, kColumnCount };
  using QAbstractTableModel::QAbstractTableModel;
  void setStrokes(std::vector<Stroke> strokes);  ///< without samples
  const std::vector<Stroke>& strokes() const { return rows_; }
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation o, int role) const override;

 private:
  std::vector<Stroke> rows_;
};

}  // namespace hydrocast::ui
