// SPDX-License-Identifier: GPL-3.0-or-later
// The one typed facade over QSettings for the desktop app. Stable strings in
// the file (source kinds "simulated", "serial", "modbus-rtu", "replay", "text", "modbus-tcp";
// units "MPa", "bar", "L/min", "mm"; themes "light", "dark"; languages
// "system", "en", "de", "zh_CN"), never Qt enum integers; a schema version
// and the migrations from older files (docs/gui.md, "Settings").
#pragma once

#include <QByteArray>
#include <QSettings>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

#include "io/link.hpp"
#include "settings/theme.hpp"
#include "settings/units.hpp"

namespace hydrocast::ui {

struct SourceSettings {
  QString kind = QStringLiteral("simulated");
  double sim_speed = 1.0;  ///< device seconds per wall second
  QString serial_port;
  int serial_baud = 115200;
  QString modbus_port;
  int modbus_baud = 19200;
  int modbus_unit = 1;
  QString modbus_map = QStringLiteral("hydrocast-rig");  ///< a shipped map's name or a map file
  QString replay_file;
  QString text_port;  ///< a device printing one line per sample
  int text_baud = 115200;
  QString text_profile;                                   ///< its text profile (JSON, docs/text-stream.md)
  QString modbus_tcp_host = QStringLiteral("127.0.0.1");  ///< a Modbus TCP device (Ethernet I/O module)
  int modbus_tcp_port = 502;
  int modbus_tcp_unit = 0;                                 ///< 0: the map's
  QString modbus_tcp_map = QStringLiteral("ethernet-io");  ///< a shipped map's name or a map file
};

/// What the user sees: units, language, theme.
struct DisplaySettings {
  PressureUnit pressure = PressureUnit::mpa;
  FlowUnit flow = FlowUnit::l_per_min;
  DisplacementUnit displacement = DisplacementUnit::mm;
  QString language = QStringLiteral("system");  ///< "system", "en", "de", "zh_CN"
  Theme theme = Theme::light;

  Units units() const { return Units(pressure, flow, displacement); }
};

class AppSettings {
 public:
  /// 1: recent campaigns, source, window geometry under window/.
  /// 2: adds units/, ui/language, ui/theme; the window layout (geometry,
  ///    tool bar and dock state, splitter) under layout/main/.
  static constexpr int kSchemaVersion = 2;
  static constexpr int kMaxRecent = 8;
  /// The application's settings (organisation and application name).
  AppSettings();
  /// Settings in an INI file (tests, a portable set-up).
  explicit AppSettings(const QString& ini_file);

  /// The schema version the file had before it was migrated (0: new file).
  int loadedSchemaVersion() const { return loaded_version_; }
  /// A file written by a newer HydroCast is read but left as it is.
  bool newerThanThisVersion() const { return loaded_version_ > kSchemaVersion; }

  QStringList recentCampaigns() const;
  void addRecentCampaign(const QString& path);
  QString lastCampaign() const;
  /// The model file last trained or evaluated (models/last).
  QString lastModel() const;
  void setLastModel(const QString& path);
  /// The live view's stopping-delay map (a `position --json` file; empty: none).
  QString lastDelayMap() const;
  void setLastDelayMap(const QString& path);

  SourceSettings source() const;
  void setSource(const SourceSettings& s);
  /// Whether a data source was chosen (setSource); without one source() reads the defaults.
  bool hasSource() const;
  /// The last link that came up, in the app or in `hydrocast-cli acquire` (link/last/...).
  std::optional<io::LinkSettings> lastWorkingLink() const;
  /// Remembers `link` as the last working link whenever `source` reaches streaming; `source` must not
  /// outlive these settings.
  void rememberWhenUp(io::Source& source, const io::LinkSettings& link);

  /// Values that are missing or not understood read as the defaults.
  DisplaySettings display() const;
  void setDisplay(const DisplaySettings& d);

  QByteArray windowGeometry() const;
  void setWindowGeometry(const QByteArray& g);
  QByteArray windowState() const;
  void setWindowState(const QByteArray& s);
  QByteArray splitterState() const;
  void setSplitterState(const QByteArray& s);

  void sync() { s_->sync(); }
  QString fileName() const { return s_->fileName(); }

 private:
  void migrate();
  std::unique_ptr<QSettings> s_;
  int loaded_version_ = 0;
};

}  // namespace hydrocast::ui
