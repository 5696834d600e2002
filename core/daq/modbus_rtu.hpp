// SPDX-License-Identifier: GPL-3.0-or-later
// Modbus RTU framing for a server (slave), Qt-free and I/O-free: the
// CRC-16/Modbus checksum, the character times and silent intervals of the
// RTU line at a baud rate, and the request/response handling of function
// codes 03, 04, 06 and 16 against a register bank (docs/modbus.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace hydrocast::daq::modbus {

/// CRC-16/Modbus: poly 0x8005 reflected (0xA001), init 0xFFFF, no final XOR;
/// sent low byte first. Check value for "123456789": 0x4B37.
uint16_t crc16(const char* data, std::size_t size) noexcept;
inline constexpr uint16_t kCrcCheck = 0x4B37;

/// Time of one character at `baud` with `bits` per character: start, 8 data,
/// parity or a second stop bit, stop = 11 as the RTU standard frames it; 10
/// for 8N1 [s].
double char_time_s(uint32_t baud, int bits = 11) noexcept;
/// The silent interval that ends a frame: 3.5 characters, and 1.75 ms at any
/// baud above 19200 (Modbus over serial line, 2.5.1.1) [s].
double t35_s(uint32_t baud, int bits = 11) noexcept;

enum class Exception : uint8_t {
  illegal_function = 0x01,
  illegal_data_address = 0x02,
  illegal_data_value = 0x03,
  server_device_failure = 0x04,
};
const char* describe(Exception e) noexcept;

inline constexpr uint16_t kMaxReadCount = 125;   ///< registers per read (FC 03, 04)
inline constexpr uint16_t kMaxWriteCount = 123;  ///< registers per write (FC 16)
inline constexpr std::size_t kMaxAdu = 256;      ///< bytes of the longest RTU frame

/// The registers a server serves. Each call covers [address, address + count)
/// and either fills/takes all of it or returns an exception.
class RegisterBank {
 public:
  virtual ~RegisterBank() = default;
  virtual std::optional<Exception> read_input(uint16_t address, uint16_t count, uint16_t* out) = 0;
  virtual std::optional<Exception> read_holding(uint16_t address, uint16_t count, uint16_t* out) = 0;
  virtual std::optional<Exception> write_holding(uint16_t address, const uint16_t* values,
                                                 uint16_t count) = 0;
};

/// What serve() made of one frame.
struct Served {
  enum class Kind : uint8_t {
    answered,    ///< a normal response
    exception,   ///< an exception response
    broadcast,   ///< unit 0: executed, no response
    other_unit,  ///< for another server: ignored
    bad_crc,     ///< checksum mismatch: ignored
    too_short,   ///< fewer than 4 bytes: ignored
  } kind = Kind::too_short;
  uint8_t function = 0;
  uint16_t address = 0, count = 0;
  Exception exception = Exception::illegal_function;
};

/// Handles one complete RTU frame (unit address, PDU, CRC) for server `unit`
/// and returns the response frame to send (empty when none is due).
std::string serve(uint8_t unit, std::string_view frame, RegisterBank& bank, Served* what = nullptr);

/// Appends the CRC (low byte first) to a frame body.
void append_crc(std::string& frame);

}  // namespace hydrocast::daq::modbus
