// SPDX-License-Identifier: GPL-3.0-or-later
// The campaign's event log (setpoints, commands, confirmations, alarms, link
// faults, info) as a table, a filter by kind and text, and CSV export.
#pragma once

#include <QAbstractTableModel>
#include <QSet>
#include <QSortFilterProxyModel>
#include <ostream>
#include <vector>

#include "data/sample.hpp"

namespace hydrocast::ui {

class EventLogModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { kDeviceTime, kWallTime, kKind, kMessage, kColumnCount };
  using QAbstractTableModel::QAbstractTableModel;
  void setEvents(std::vector<Event> events);
  void append(const Event& e);
  const std::vector<Event>& events() const { return rows_; }
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation o, int role) const override;

 private:
  std::vector<Event> rows_;
};

/// Shows the events of the chosen kinds whose text contains the filter string.
class EventFilterProxy : public QSortFilterProxyModel {
  Q_OBJECT
 public:
  explicit EventFilterProxy(QObject* parent = nullptr);
  /// Empty set: every kind.
  void setKinds(const QSet<QString>& kinds);
  void setText(const QString& text);

 protected:
  bool filterAcceptsRow(int row, const QModelIndex& parent) const override;

 private:
  QSet<QString> kinds_;
  QString text_;
};

/// The events as CSV (device_time_s, wall_time, kind, message); returns rows written.
size_t write_events_csv(const std::vector<Event>& events, std::ostream& out);

}  // namespace hydrocast::ui
