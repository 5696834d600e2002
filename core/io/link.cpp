// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/link.hpp"

#include <array>
#include <string>
#include <utility>

#include "io/modbus_map.hpp"
#include "io/modbus_rtu_source.hpp"
#include "io/serial_line_transport.hpp"
#include "io/text_profile.hpp"
#include "io/text_stream_source.hpp"

namespace hydrocast::io {
namespace {

constexpr std::array<std::pair<Wire, std::string_view>, 4> kWires{{{Wire::line, "line"},
                                                                   {Wire::modbus_rtu, "modbus"},
                                                                   {Wire::modbus_tcp, "modbus-tcp"},
                                                                   {Wire::text, "text"}}};

ModbusMap load_map(const QString& m) {
  try {
    return ModbusMap::load(m.toStdString());
  } catch (const std::exception& e) {
    throw LinkError("register map '" + m.toStdString() + "': " + e.what());
  }
}

}  // namespace

std::string_view to_string(Wire w) {
  for (const auto& [k, n] : kWires)
    if (k == w) return n;
  return "line";
}

Wire wire_from_string(std::string_view s) {
  for (const auto& [k, n] : kWires)
    if (n == s) return k;
  throw std::invalid_argument("unknown wire '" + std::string(s) + "' (line, modbus, modbus-tcp, text)");
}

std::unique_ptr<Source> open_link(const LinkSettings& s) {
  if (s.wire == Wire::modbus_tcp) {
    if (s.host.isEmpty() || s.tcp_port == 0)
      throw LinkError("Modbus TCP needs the device's address and port");
  } else if (s.port.isEmpty()) {
    throw LinkError("no serial port chosen for the " + std::string(to_string(s.wire)) + " link");
  }
  switch (s.wire) {
    case Wire::line: {
      SerialLineOptions o;
      o.port = s.port;
      if (s.baud > 0) o.baud = s.baud;
      o.rate_hz = s.rate_hz;
      o.calibration = s.calibration;
      return std::make_unique<SerialLineTransport>(std::move(o));
    }
    case Wire::modbus_rtu:
    case Wire::modbus_tcp: {
      ModbusOptions o;
      o.port = s.port;
      if (s.wire == Wire::modbus_tcp) {
        o.host = s.host;
        o.tcp_port = s.tcp_port;
      }
      o.map = load_map(s.map);
      o.baud = s.baud;
      o.slave_id = s.unit;
      o.poll_hz = s.poll_hz;
      o.calibration = s.calibration;
      return std::make_unique<ModbusRtuSource>(std::move(o));
    }
    case Wire::text: {
      TextStreamOptions o;
      o.port = s.port;
      try {
        o.profile = load_text_profile(s.profile.toStdString());
      } catch (const std::exception& e) {
        throw LinkError("text profile '" + s.profile.toStdString() + "': " + e.what());
      }
      o.baud = s.baud;
      o.calibration = s.calibration;
      return std::make_unique<TextStreamSource>(std::move(o));
    }
  }
  throw LinkError("unknown wire");
}

bool takes_commands(const LinkSettings& s) {
  if (s.wire == Wire::line) return true;
  if (s.wire == Wire::text) return false;
  try {
    return !load_map(s.map).commands.empty();  // a map that names command registers
  } catch (const LinkError&) {
    return false;
  }
}

}  // namespace hydrocast::io
