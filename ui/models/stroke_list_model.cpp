// SPDX-License-Identifier: GPL-3.0-or-later
#include "models/stroke_list_model.hpp"

#include <QBrush>
#include <QColor>
#include <cmath>

namespace hydrocast::ui {

void StrokeListModel::setStrokes(std::vector<Stroke> strokes) {
  beginResetModel();
  rows_ = std::move(strokes);
  endResetModel();
}

int StrokeListModel::rowCount(const QModelIndex& p) const {
  return p.isValid() ? 0 : static_cast<int>(rows_.size());
}
int StrokeListModel::columnCount(const QModelIndex& p) const { return p.isValid() ? 0 : kColumnCount; }

QVariant StrokeListModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case kId:
      return tr("Stroke");
    case kCondition:
      return tr("Condition");
    case kLoad:
      return tr("Load (MPa)");
    case kFlow:
      return tr("Flow (L/min)");
    case kTemp:
      return tr("Oil (°C)");
    case kStatus:
      return tr("Status");
    case kReason:
      return tr("Reason");
    default:
      return {};
  }
}

QVariant StrokeListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= static_cast<int>(rows_.size())) return {};
  const Stroke& s = rows_[static_cast<size_t>(index.row())];
  const Condition& c = s.condition;
  if (role == Qt::ForegroundRole && index.column() == kStatus) {
    switch (s.status) {
      case StrokeStatus::complete:
        return QBrush(QColor(0x1b, 0x7f, 0x2a));
      case StrokeStatus::rejected:
        return QBrush(QColor(0xb0, 0x60, 0x00));
      case StrokeStatus::aborted:
        return QBrush(QColor(0xb0, 0x10, 0x10));
      case StrokeStatus::recording:
        return QBrush(QColor(0x10, 0x50, 0xb0));
    }
  }
  if (role == Qt::TextAlignmentRole && index.column() <= kTemp) return int(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole) return {};
  auto num = [](double v, int d) {
    return std::isfinite(v) ? QString::number(v, 'f', d) : QStringLiteral("\u2013");
  };
  switch (index.column()) {
    case kId:
      return QString::number(s.id);
    case kCondition:
      return c.index < 0 ? tr("manual") : QString::number(c.index + 1);
    case kLoad:
      return num(c.load_pa / 1e6, 1);
    case kFlow:
      return num(c.flow_m3s * 6e4, 1) + (c.valve8_only ? tr(" (valve 8)") : QString());
    case kTemp:
      return num(c.temp_c, 1);
    case kStatus: {
      switch (s.status) {
        case StrokeStatus::complete:
          return tr("complete");
        case StrokeStatus::rejected:
          return tr("rejected");
        case StrokeStatus::aborted:
          return tr("aborted");
        case StrokeStatus::recording:
          return tr("recording");
      }
      return {};
    }
    case kReason:
      return QString::fromStdString(s.reason);
    default:
      return {};
  }
}

}  // namespace hydrocast::ui
