// SPDX-License-Identifier: GPL-3.0-or-later
#include "daq/crc16.hpp"

#include <array>

namespace hydrocast::daq {

namespace {

constexpr uint16_t step_bitwise(uint16_t crc, uint8_t byte) {
  crc = static_cast<uint16_t>(crc ^ (static_cast<uint16_t>(byte) << 8));
  for (int bit = 0; bit < 8; ++bit) {
    crc = (crc & 0x8000) ? static_cast<uint16_t>((crc << 1) ^ kCrc16Poly) : static_cast<uint16_t>(crc << 1);
  }
  return crc;
}

constexpr std::array<uint16_t, 256> make_table() {
  std::array<uint16_t, 256> t{};
  for (int i = 0; i < 256; ++i) t[static_cast<std::size_t>(i)] = step_bitwise(0, static_cast<uint8_t>(i));
  return t;
}

constexpr std::array<uint16_t, 256> kTable = make_table();

}  // namespace

uint16_t crc16_update(uint16_t crc, const char* data, std::size_t size) noexcept {
  for (std::size_t i = 0; i < size; ++i) {
    const auto byte = static_cast<uint8_t>(data[i]);
    crc = static_cast<uint16_t>((crc << 8) ^ kTable[static_cast<uint8_t>((crc >> 8) ^ byte)]);
  }
  return crc;
}

uint16_t crc16_bitwise(std::string_view bytes) noexcept {
  uint16_t crc = kCrc16Init;
  for (char c : bytes) crc = step_bitwise(crc, static_cast<uint8_t>(c));
  return crc;
}

}  // namespace hydrocast::daq
