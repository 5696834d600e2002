// The one typed facade over QSettings for the desktop app. Stable strings in
// the file (source kinds "simulated", "serial", "modbus-rtu", "replay"),
// never Qt enum integers; a schema version for later migrations.
#pragma once

#include <QByteArray>
#include <QSettings>
#include <QString>
#include <QStringList>

namespace hydrocast::ui {

struct SourceSettings {
  QString kind = QStringLiteral("simulated");
  double sim_speed = 1.0;  ///< device seconds per wall second
  QString serial_port;
  int serial_baud = 115200;
  QString modbus_port;
  int modbus_baud = 19200;
  int modbus_unit = 1;
  QString replay_file;
};

class AppSettings {
 public:
  static constexpr int kSchemaVersion = 1;
  static constexpr int kMaxRecent = 8;
  AppSettings();

  QStringList recentCampaigns() const;
  void addRecentCampaign(const QString& path);
  QString lastCampaign() const;

  SourceSettings source() const;
  void setSource(const SourceSettings& s);

  QByteArray windowGeometry() const;
  void setWindowGeometry(const QByteArray& g);

 private:
  mutable QSettings s_;
};

}  // namespace hydrocast::ui
