// SPDX-License-Identifier: GPL-3.0-or-later
#include "settings/app_settings.hpp"

namespace hydrocast::ui {

AppSettings::AppSettings() : s_(std::make_unique<QSettings>()) { migrate(); }

AppSettings::AppSettings(const QString& ini_file)
    : s_(std::make_unique<QSettings>(ini_file, QSettings::IniFormat)) {
  migrate();
}

void AppSettings::migrate() {
  loaded_version_ = s_->value("schema_version", 0).toInt();
  if (loaded_version_ > kSchemaVersion) return;  // a newer file: read what we know, change nothing
  if (loaded_version_ == 1) {
    // v1 -> v2: the window geometry moves to layout/main/, the display
    // settings are written with the values v1 showed (MPa, L/min, mm, light)
    if (s_->contains("window/geometry")) s_->setValue("layout/main/geometry", s_->value("window/geometry"));
    s_->remove("window");
    const DisplaySettings d;
    setDisplay(d);
  }
  if (loaded_version_ != kSchemaVersion) s_->setValue("schema_version", kSchemaVersion);
}

QString AppSettings::lastModel() const { return s_->value("models/last").toString(); }
void AppSettings::setLastModel(const QString& path) { s_->setValue("models/last", path); }
QString AppSettings::lastDelayMap() const { return s_->value("positioning/delay_map").toString(); }
void AppSettings::setLastDelayMap(const QString& path) { s_->setValue("positioning/delay_map", path); }

QStringList AppSettings::recentCampaigns() const { return s_->value("campaigns/recent").toStringList(); }

void AppSettings::addRecentCampaign(const QString& path) {
  QStringList l = recentCampaigns();
  l.removeAll(path);
  l.prepend(path);
  while (l.size() > kMaxRecent) l.removeLast();
  s_->setValue("campaigns/recent", l);
}

QString AppSettings::lastCampaign() const {
  const auto l = recentCampaigns();
  return l.isEmpty() ? QString() : l.front();
}

SourceSettings AppSettings::source() const {
  SourceSettings d;
  SourceSettings r;
  r.kind = s_->value("source/kind", d.kind).toString();
  r.sim_speed = s_->value("source/simulated/speed", d.sim_speed).toDouble();
  r.serial_port = s_->value("source/serial/port", d.serial_port).toString();
  r.serial_baud = s_->value("source/serial/baud", d.serial_baud).toInt();
  r.modbus_port = s_->value("source/modbus-rtu/port", d.modbus_port).toString();
  r.modbus_baud = s_->value("source/modbus-rtu/baud", d.modbus_baud).toInt();
  r.modbus_unit = s_->value("source/modbus-rtu/unit", d.modbus_unit).toInt();
  r.modbus_map = s_->value("source/modbus-rtu/map", d.modbus_map).toString();
  r.replay_file = s_->value("source/replay/file", d.replay_file).toString();
  r.text_port = s_->value("source/text/port", d.text_port).toString();
  r.text_baud = s_->value("source/text/baud", d.text_baud).toInt();
  r.text_profile = s_->value("source/text/profile", d.text_profile).toString();
  r.modbus_tcp_host = s_->value("source/modbus-tcp/host", d.modbus_tcp_host).toString();
  r.modbus_tcp_port = s_->value("source/modbus-tcp/port", d.modbus_tcp_port).toInt();
  r.modbus_tcp_unit = s_->value("source/modbus-tcp/unit", d.modbus_tcp_unit).toInt();
  r.modbus_tcp_map = s_->value("source/modbus-tcp/map", d.modbus_tcp_map).toString();
  return r;
}

void AppSettings::setSource(const SourceSettings& r) {
  s_->setValue("source/kind", r.kind);
  s_->setValue("source/simulated/speed", r.sim_speed);
  s_->setValue("source/serial/port", r.serial_port);
  s_->setValue("source/serial/baud", r.serial_baud);
  s_->setValue("source/modbus-rtu/port", r.modbus_port);
  s_->setValue("source/modbus-rtu/baud", r.modbus_baud);
  s_->setValue("source/modbus-rtu/unit", r.modbus_unit);
  s_->setValue("source/modbus-rtu/map", r.modbus_map);
  s_->setValue("source/replay/file", r.replay_file);
  s_->setValue("source/text/port", r.text_port);
  s_->setValue("source/text/baud", r.text_baud);
  s_->setValue("source/text/profile", r.text_profile);
  s_->setValue("source/modbus-tcp/host", r.modbus_tcp_host);
  s_->setValue("source/modbus-tcp/port", r.modbus_tcp_port);
  s_->setValue("source/modbus-tcp/unit", r.modbus_tcp_unit);
  s_->setValue("source/modbus-tcp/map", r.modbus_tcp_map);
}

bool AppSettings::hasSource() const { return s_->contains("source/kind"); }

std::optional<io::LinkSettings> AppSettings::lastWorkingLink() const { return io::last_working(*s_); }

void AppSettings::rememberWhenUp(io::Source& source, const io::LinkSettings& link) {
  io::remember_when_up(source, link, *s_);
}

DisplaySettings AppSettings::display() const {
  DisplaySettings d;
  d.pressure = pressure_unit_from_key(s_->value("units/pressure").toString()).value_or(d.pressure);
  d.flow = flow_unit_from_key(s_->value("units/flow").toString()).value_or(d.flow);
  d.displacement =
      displacement_unit_from_key(s_->value("units/displacement").toString()).value_or(d.displacement);
  const QString lang = s_->value("ui/language", d.language).toString();
  if (lang == QLatin1String("system") || lang == QLatin1String("en") || lang == QLatin1String("de") ||
      lang == QLatin1String("zh_CN"))
    d.language = lang;
  d.theme = theme_from_key(s_->value("ui/theme").toString()).value_or(d.theme);
  return d;
}

void AppSettings::setDisplay(const DisplaySettings& d) {
  s_->setValue("units/pressure", unit_key(d.pressure));
  s_->setValue("units/flow", unit_key(d.flow));
  s_->setValue("units/displacement", unit_key(d.displacement));
  s_->setValue("ui/language", d.language);
  s_->setValue("ui/theme", theme_key(d.theme));
}

QByteArray AppSettings::windowGeometry() const { return s_->value("layout/main/geometry").toByteArray(); }
void AppSettings::setWindowGeometry(const QByteArray& g) { s_->setValue("layout/main/geometry", g); }
QByteArray AppSettings::windowState() const { return s_->value("layout/main/state").toByteArray(); }
void AppSettings::setWindowState(const QByteArray& st) { s_->setValue("layout/main/state", st); }
QByteArray AppSettings::splitterState() const { return s_->value("layout/main/splitter").toByteArray(); }
void AppSettings::setSplitterState(const QByteArray& st) { s_->setValue("layout/main/splitter", st); }

}  // namespace hydrocast::ui
