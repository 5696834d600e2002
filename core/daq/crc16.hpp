// SPDX-License-Identifier: GPL-3.0-or-later
// CRC-16/CCITT-FALSE, the checksum of every DAQ protocol frame
// (docs/daq-protocol.md): poly 0x1021, init 0xFFFF, no reflection, no final
// XOR; check value crc16("123456789") = 0x29B1.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace hydrocast::daq {

inline constexpr uint16_t kCrc16Init = 0xFFFF;
inline constexpr uint16_t kCrc16Poly = 0x1021;
inline constexpr uint16_t kCrc16Check = 0x29B1;  ///< published check value for "123456789"

/// Continues a CRC over more bytes: crc16_update(crc16_update(init, a), b) == crc16(a + b).
uint16_t crc16_update(uint16_t crc, const char* data, std::size_t size) noexcept;

inline uint16_t crc16(std::string_view bytes) noexcept {
  return crc16_update(kCrc16Init, bytes.data(), bytes.size());
}

/// Bitwise reference implementation (no table), for cross-checking the table.
uint16_t crc16_bitwise(std::string_view bytes) noexcept;

}  // namespace hydrocast::daq
