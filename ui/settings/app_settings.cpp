#include "settings/app_settings.hpp"

namespace hydrocast::ui {

AppSettings::AppSettings() {
  if (s_.value("schema_version", 0).toInt() != kSchemaVersion) s_.setValue("schema_version", kSchemaVersion);
}

QStringList AppSettings::recentCampaigns() const { return s_.value("campaigns/recent").toStringList(); }

void AppSettings::addRecentCampaign(const QString& path) {
  QStringList l = recentCampaigns();
  l.removeAll(path);
  l.prepend(path);
  while (l.size() > kMaxRecent) l.removeLast();
  s_.setValue("campaigns/recent", l);
}

QString AppSettings::lastCampaign() const {
  const auto l = recentCampaigns();
  return l.isEmpty() ? QString() : l.front();
}

SourceSettings AppSettings::source() const {
  SourceSettings d;
  SourceSettings r;
  r.kind = s_.value("source/kind", d.kind).toString();
  r.sim_speed = s_.value("source/simulated/speed", d.sim_speed).toDouble();
  r.serial_port = s_.value("source/serial/port", d.serial_port).toString();
  r.serial_baud = s_.value("source/serial/baud", d.serial_baud).toInt();
  r.modbus_port = s_.value("source/modbus-rtu/port", d.modbus_port).toString();
  r.modbus_baud = s_.value("source/modbus-rtu/baud", d.modbus_baud).toInt();
  r.modbus_unit = s_.value("source/modbus-rtu/unit", d.modbus_unit).toInt();
  r.replay_file = s_.value("source/replay/file", d.replay_file).toString();
  return r;
}

void AppSettings::setSource(const SourceSettings& r) {
  s_.setValue("source/kind", r.kind);
  s_.setValue("source/simulated/speed", r.sim_speed);
  s_.setValue("source/serial/port", r.serial_port);
  s_.setValue("source/serial/baud", r.serial_baud);
  s_.setValue("source/modbus-rtu/port", r.modbus_port);
  s_.setValue("source/modbus-rtu/baud", r.modbus_baud);
  s_.setValue("source/modbus-rtu/unit", r.modbus_unit);
  s_.setValue("source/replay/file", r.replay_file);
}

QByteArray AppSettings::windowGeometry() const { return s_.value("window/geometry").toByteArray(); }
void AppSettings::setWindowGeometry(const QByteArray& g) { s_.setValue("window/geometry", g); }

}  // namespace hydrocast::ui
