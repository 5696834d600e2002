// SPDX-License-Identifier: GPL-3.0-or-later
// Serial ports of this machine (QSerialPortInfo). Pseudo-terminals are not
// listed: open them by name.
#pragma once

#include <QString>
#include <vector>

namespace hydrocast::io {

struct PortInfo {
  QString name;         ///< to pass to a transport (COM3, ttyUSB0)
  QString path;         ///< system location (/dev/ttyUSB0, \\.\COM3)
  QString description;  ///< as the driver reports it
  QString manufacturer;
  QString serial_number;
};

std::vector<PortInfo> available_ports();

}  // namespace hydrocast::io
