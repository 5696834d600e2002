// SPDX-License-Identifier: GPL-3.0-or-later
#include "daq/modbus_rtu.hpp"

#include <array>
#include <vector>

namespace hydrocast::daq::modbus {
namespace {

constexpr std::array<uint16_t, 256> make_table() {
  std::array<uint16_t, 256> t{};
  for (int i = 0; i < 256; ++i) {
    auto c = static_cast<uint16_t>(i);
    for (int b = 0; b < 8; ++b)
      c = (c & 1) ? static_cast<uint16_t>((c >> 1) ^ 0xA001) : static_cast<uint16_t>(c >> 1);
    t[static_cast<std::size_t>(i)] = c;
  }
  return t;
}
constexpr std::array<uint16_t, 256> kTable = make_table();

uint16_t be16(std::string_view f, std::size_t i) {
  return static_cast<uint16_t>((static_cast<uint8_t>(f[i]) << 8) | static_cast<uint8_t>(f[i + 1]));
}
void put16(std::string& s, uint16_t v) {
  s += static_cast<char>(v >> 8);
  s += static_cast<char>(v & 0xFF);
}

}  // namespace

uint16_t crc16(const char* data, std::size_t size) noexcept {
  uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < size; ++i)
    crc = static_cast<uint16_t>((crc >> 8) ^ kTable[(crc ^ static_cast<uint8_t>(data[i])) & 0xFF]);
  return crc;
}

double char_time_s(uint32_t baud, int bits) noexcept {
  return baud > 0 ? static_cast<double>(bits) / baud : 0.0;
}

double t35_s(uint32_t baud, int bits) noexcept {
  return baud > 19200 ? 1.75e-3 : 3.5 * char_time_s(baud, bits);
}

const char* describe(Exception e) noexcept {
  switch (e) {
    case Exception::illegal_function:
      return "illegal function";
    case Exception::illegal_data_address:
      return "illegal data address";
    case Exception::illegal_data_value:
      return "illegal data value";
    case Exception::server_device_failure:
      return "server device failure";
  }
  return "exception";
}

void append_crc(std::string& frame) {
  const uint16_t c = crc16(frame.data(), frame.size());
  frame += static_cast<char>(c & 0xFF);
  frame += static_cast<char>(c >> 8);
}

std::string serve(uint8_t unit, std::string_view f, RegisterBank& bank, Served* what) {
  Served local;
  Served& w = what ? *what : local;
  w = Served{};
  if (f.size() < 4) return {};
  const uint16_t crc = static_cast<uint16_t>(static_cast<uint8_t>(f[f.size() - 2]) |
                                             (static_cast<uint8_t>(f[f.size() - 1]) << 8));
  if (crc16(f.data(), f.size() - 2) != crc) {
    w.kind = Served::Kind::bad_crc;
    return {};
  }
  const auto addr = static_cast<uint8_t>(f[0]);
  w.function = static_cast<uint8_t>(f[1]);
  if (addr != unit && addr != 0) {
    w.kind = Served::Kind::other_unit;
    return {};
  }
  const bool broadcast = addr == 0;
  const std::string_view pdu = f.substr(1, f.size() - 3);
  std::string out;
  out += static_cast<char>(unit);
  const auto fail = [&](Exception e) {
    w.kind = Served::Kind::exception;
    w.exception = e;
    if (broadcast) {
      w.kind = Served::Kind::broadcast;
      return std::string();
    }
    std::string x;
    x += static_cast<char>(unit);
    x += static_cast<char>(w.function | 0x80);
    x += static_cast<char>(e);
    append_crc(x);
    return x;
  };
  std::optional<Exception> ex;
  switch (w.function) {
    case 0x03:
    case 0x04: {
      if (broadcast) {  // reads are never broadcast
        w.kind = Served::Kind::broadcast;
        return {};
      }
      if (pdu.size() != 5) return fail(Exception::illegal_data_value);
      w.address = be16(pdu, 1);
      w.count = be16(pdu, 3);
      if (w.count < 1 || w.count > kMaxReadCount) return fail(Exception::illegal_data_value);
      if (static_cast<uint32_t>(w.address) + w.count > 0x10000u) return fail(Exception::illegal_data_address);
      std::array<uint16_t, kMaxReadCount> regs{};
      ex = w.function == 0x03 ? bank.read_holding(w.address, w.count, regs.data())
                              : bank.read_input(w.address, w.count, regs.data());
      if (ex) return fail(*ex);
      out += static_cast<char>(w.function);
      out += static_cast<char>(2 * w.count);
      for (uint16_t i = 0; i < w.count; ++i) put16(out, regs[i]);
      break;
    }
    case 0x06: {
      if (pdu.size() != 5) return fail(Exception::illegal_data_value);
      w.address = be16(pdu, 1);
      w.count = 1;
      const uint16_t v = be16(pdu, 3);
      ex = bank.write_holding(w.address, &v, 1);
      if (ex) return fail(*ex);
      out.append(pdu.data(), pdu.size());  // the echo of the request
      break;
    }
    case 0x10: {
      if (pdu.size() < 6) return fail(Exception::illegal_data_value);
      w.address = be16(pdu, 1);
      w.count = be16(pdu, 3);
      const auto bytes = static_cast<uint8_t>(pdu[5]);
      if (w.count < 1 || w.count > kMaxWriteCount || bytes != 2 * w.count || pdu.size() != 6u + bytes)
        return fail(Exception::illegal_data_value);
      if (static_cast<uint32_t>(w.address) + w.count > 0x10000u) return fail(Exception::illegal_data_address);
      std::vector<uint16_t> v(w.count);
      for (uint16_t i = 0; i < w.count; ++i) v[i] = be16(pdu, 6 + 2u * i);
      ex = bank.write_holding(w.address, v.data(), w.count);
      if (ex) return fail(*ex);
      out.append(pdu.data(), 5);  // function, address, count
      break;
    }
    default:
      return fail(Exception::illegal_function);
  }
  if (broadcast) {
    w.kind = Served::Kind::broadcast;
    return {};
  }
  w.kind = Served::Kind::answered;
  append_crc(out);
  return out;
}

}  // namespace hydrocast::daq::modbus
