// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/link.hpp"

#include <QSettings>
#include <array>
#include <string>
#include <utility>

#include "io/modbus_map.hpp"
#include "io/modbus_rtu_source.hpp"
#include "io/serial_line_source.hpp"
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
      return std::make_unique<SerialLineSource>(std::move(o));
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

void save_last_working(const LinkSettings& s, QSettings& store) {
  store.beginGroup(QStringLiteral("link/last"));
  const std::string_view wire = to_string(s.wire);
  store.setValue("wire", QString::fromLatin1(wire.data(), static_cast<qsizetype>(wire.size())));
  store.setValue("port", s.port);
  store.setValue("baud", s.baud);
  store.setValue("host", s.host);
  store.setValue("tcp_port", s.tcp_port);
  store.setValue("unit", s.unit);
  store.setValue("map", s.map);
  store.setValue("profile", s.profile);
  store.setValue("poll_hz", s.poll_hz);
  store.setValue("rate_hz", s.rate_hz);
  store.setValue("calibration", QString::fromStdString(s.calibration.to_json()));
  store.endGroup();
}

std::optional<LinkSettings> last_working(const QSettings& store) {
  const auto v = [&](const char* key) { return store.value(QStringLiteral("link/last/") + key); };
  if (!v("wire").isValid()) return std::nullopt;
  LinkSettings s;
  try {
    s.wire = wire_from_string(v("wire").toString().toStdString());
    s.calibration = Calibration::parse(v("calibration").toString().toStdString());
  } catch (const std::exception&) {
    return std::nullopt;  // written by another version, or edited: not a record to connect with
  }
  s.port = v("port").toString();
  s.baud = v("baud").toInt();
  s.host = v("host").toString();
  s.tcp_port = static_cast<quint16>(v("tcp_port").toUInt());
  s.unit = v("unit").toInt();
  s.map = v("map").toString();
  s.profile = v("profile").toString();
  s.poll_hz = v("poll_hz").toDouble();
  s.rate_hz = v("rate_hz").toUInt();
  return s;
}

void remember_when_up(Source& source, const LinkSettings& s, QSettings& store) {
  QObject::connect(&source, &Source::stateChanged, &source, [s, &store](LinkState st, const QString&) {
    if (st == LinkState::streaming) save_last_working(s, store);
  });
}

}  // namespace hydrocast::io
