// SPDX-License-Identifier: GPL-3.0-or-later
#include "models/event_log_model.hpp"

#include <QBrush>
#include <QColor>
#include <QCoreApplication>
#include <cmath>
#include <cstdio>

namespace hydrocast::ui {

namespace {
/// An event kind as the main window's filter names it (translated there);
/// the stable English kind stays in Qt::UserRole and in the exports.
QString kind_label(const std::string& k) {
  const char* ctx = "hydrocast::ui::MainWindow";
  if (k == "setpoint") return QCoreApplication::translate(ctx, "setpoint");
  if (k == "command") return QCoreApplication::translate(ctx, "command");
  if (k == "confirm") return QCoreApplication::translate(ctx, "confirm");
  if (k == "alarm") return QCoreApplication::translate(ctx, "alarm");
  if (k == "link") return QCoreApplication::translate(ctx, "link");
  if (k == "info") return QCoreApplication::translate(ctx, "info");
  return QString::fromStdString(k);
}
}  // namespace

void EventLogModel::setEvents(std::vector<Event> events) {
  beginResetModel();
  rows_ = std::move(events);
  endResetModel();
}

void EventLogModel::append(const Event& e) {
  const int n = static_cast<int>(rows_.size());
  beginInsertRows({}, n, n);
  rows_.push_back(e);
  endInsertRows();
}

int EventLogModel::rowCount(const QModelIndex& p) const {
  return p.isValid() ? 0 : static_cast<int>(rows_.size());
}
int EventLogModel::columnCount(const QModelIndex& p) const { return p.isValid() ? 0 : kColumnCount; }

QVariant EventLogModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case kDeviceTime:
      return tr("Device time (s)");
    case kWallTime:
      return tr("Time (UTC)");
    case kKind:
      return tr("Kind");
    case kMessage:
      return tr("Message");
    default:
      return {};
  }
}

QVariant EventLogModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= static_cast<int>(rows_.size())) return {};
  const Event& e = rows_[static_cast<size_t>(index.row())];
  if (role == Qt::ForegroundRole && e.kind == "alarm") return QBrush(QColor(0xb0, 0x10, 0x10));
  if (role == Qt::ForegroundRole && e.kind == "link") return QBrush(QColor(0x90, 0x50, 0x00));
  if (role == Qt::UserRole) return QString::fromStdString(e.kind);
  if (role != Qt::DisplayRole) return {};
  switch (index.column()) {
    case kDeviceTime:
      return std::isfinite(e.device_time) ? QString::number(e.device_time, 'f', 2) : QString();
    case kWallTime:
      return QString::fromStdString(e.wall_time);
    case kKind:
      return kind_label(e.kind);
    case kMessage:
      return QString::fromStdString(e.message);
    default:
      return {};
  }
}

EventFilterProxy::EventFilterProxy(QObject* parent) : QSortFilterProxyModel(parent) {}

void EventFilterProxy::setKinds(const QSet<QString>& kinds) {
  kinds_ = kinds;
  invalidateFilter();
}

void EventFilterProxy::setText(const QString& text) {
  text_ = text;
  invalidateFilter();
}

bool EventFilterProxy::filterAcceptsRow(int row, const QModelIndex& parent) const {
  const auto* m = sourceModel();
  if (!m) return false;
  const QString kind = m->index(row, EventLogModel::kKind, parent).data(Qt::UserRole).toString();
  if (!kinds_.isEmpty() && !kinds_.contains(kind)) return false;
  if (text_.isEmpty()) return true;
  return m->index(row, EventLogModel::kMessage, parent)
      .data()
      .toString()
      .contains(text_, Qt::CaseInsensitive);
}

size_t write_events_csv(const std::vector<Event>& events, std::ostream& out) {
  out << "device_time_s,wall_time,kind,message\n";
  for (const Event& e : events) {
    std::string msg = e.message;
    std::string q;
    for (char c : msg) {
      if (c == '"') q += '"';
      q += c;
    }
    char t[32] = "";
    if (std::isfinite(e.device_time)) std::snprintf(t, sizeof t, "%.3f", e.device_time);
    out << t << ',' << e.wall_time << ',' << e.kind << ",\"" << q << "\"\n";
  }
  return events.size();
}

}  // namespace hydrocast::ui
