// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/ports.hpp"

#include <QSerialPortInfo>

namespace hydrocast::io {

std::vector<PortInfo> available_ports() {
  std::vector<PortInfo> out;
  for (const QSerialPortInfo& p : QSerialPortInfo::availablePorts())
    out.push_back({p.portName(), p.systemLocation(), p.description(), p.manufacturer(), p.serialNumber()});
  return out;
}

}  // namespace hydrocast::io
