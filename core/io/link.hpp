// SPDX-License-Identifier: GPL-3.0-or-later
// One settings record for a DAQ link, and the one place a source is built
// from it: the desktop app's data source, its acceptance run and
// `hydrocast-cli acquire` all go through open_link(), so every wire (the line
// protocol, Modbus RTU and TCP with any register map, a text stream) is
// reachable from each of them alike. The last record whose link came up is
// remembered in the settings (last_working()). Qt Core only.
#pragma once

#include <QString>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "io/calibration.hpp"
#include "io/source.hpp"

class QSettings;

namespace hydrocast::io {

enum class Wire { line, modbus_rtu, modbus_tcp, text };

/// The wire's name as `acquire --wire` and `hydrocast-rig --wire` spell it: line, modbus, modbus-tcp, text.
std::string_view to_string(Wire w);
/// Throws std::invalid_argument naming the four.
Wire wire_from_string(std::string_view s);

struct LinkSettings {
  Wire wire = Wire::line;
  QString port;          ///< serial device (line, modbus, text): COM3, /dev/ttyUSB0, a pty
  qint32 baud = 0;       ///< 0: the wire's default (921600 for the line protocol, the map's, the profile's)
  QString host;          ///< modbus-tcp: the device's address
  quint16 tcp_port = 0;  ///< modbus-tcp: its TCP port
  int unit = 0;          ///< Modbus unit address (0: the map's)
  QString map = QStringLiteral("hydrocast-rig");  ///< Modbus register map: a shipped name or a file
  QString profile;                                ///< text: the device's text profile (a file)
  double poll_hz = 0;    ///< Modbus: polls per second (0: as fast as the link allows)
  uint32_t rate_hz = 0;  ///< line: the sample rate to ask for (0: keep the device's)
  Calibration calibration;
};

/// A link that cannot be built: the message names the setting (a missing port, a map or profile that
/// does not load).
struct LinkError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The source for `s`, owned by the calling thread (not started). Throws LinkError.
std::unique_ptr<Source> open_link(const LinkSettings& s);

/// Whether the device behind `s` takes the operator's set points: the line protocol, and Modbus with a
/// register map that names command registers (of the shipped ones, the simulated rig's; docs/modbus.md).
bool takes_commands(const LinkSettings& s);

/// The last working link: every field of `s` under `link/last/` in `store` (the desktop app's settings
/// file, which `hydrocast-cli acquire` shares).
void save_last_working(const LinkSettings& s, QSettings& store);
/// The record save_last_working() stored; nullopt when none was, or it is not understood.
std::optional<LinkSettings> last_working(const QSettings& store);
/// Stores `s` as the last working link whenever `source` reaches streaming (not before: a link that
/// never came up is not remembered). `store` must outlive `source`.
void remember_when_up(Source& source, const LinkSettings& s, QSettings& store);

}  // namespace hydrocast::io
