// SPDX-License-Identifier: GPL-3.0-or-later
// A Modbus register map template (resources/modbus/*.json, docs/modbus.md):
// where a device keeps each of the five channels, the sample counter, epoch,
// device time and status, how each value is encoded (int16, uint16, int32,
// uint32, float32; word order of 32-bit values) and scaled to engineering
// units, and which holding registers take the operator's commands.
// Qt-free; the Modbus client (modbus_rtu_source.hpp) reads it.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "data/sample.hpp"

namespace hydrocast::io {

enum class RegisterTable : uint8_t { input, holding };  ///< FC 04, FC 03
enum class RegisterType : uint8_t { int16, uint16, int32, uint32, float32 };
/// big: high word first (registers AB CD); little: low word first (CD AB).
/// Bytes within a register are always big-endian (the Modbus rule).
enum class WordOrder : uint8_t { big, little };

/// One value in the register space: engineering = raw * scale + offset.
struct RegisterField {
  RegisterTable table = RegisterTable::input;
  uint16_t address = 0;  ///< PDU address (0-based)
  RegisterType type = RegisterType::uint16;
  WordOrder order = WordOrder::big;
  double scale = 1.0;
  double offset = 0.0;
  std::optional<double> missing;  ///< a raw value that stands for "no value" (NaN)
  std::string unit;               ///< engineering unit (channels: MPa, bar, L/min, degC, mm, ...)
  int words() const { return type == RegisterType::int16 || type == RegisterType::uint16 ? 1 : 2; }
  /// The raw value (before scale and offset) from the field's registers.
  double raw(const uint16_t* regs) const;
  /// Raw to engineering units; `missing` and NaN give NaN.
  double engineering(const uint16_t* regs) const;
};

/// The registers of the field's type for a raw value (the encoder, for tests
/// and servers); integers are rounded and must be in range.
std::vector<uint16_t> encode_raw(RegisterType type, WordOrder order, double raw);

/// An engineering value of channel c in `unit` to SI (Pa, m^3/s, degC, m).
double to_si(Channel c, const std::string& unit, double value);
/// Whether `unit` is accepted for channel c.
bool unit_known(Channel c, const std::string& unit);

/// One read request of a poll.
struct ReadBlock {
  RegisterTable table;
  uint16_t address;
  uint16_t count;
};

struct ModbusMap {
  std::string name;
  int slave_id = 1;
  int32_t baud = 115200;
  char parity = 'N';  ///< N, E, O
  int data_bits = 8;
  int stop_bits = 1;
  std::array<std::optional<RegisterField>, kChannelCount> channels;
  std::optional<RegisterField> epoch, counter, time, status;
  struct Identity {
    RegisterField field;
    double value;
  };
  std::optional<Identity> identity;  ///< a register that must read this value
  /// Holding register per command: heartbeat, valve7, valve17, relief25_kpa,
  /// throttle9_ml_min, valve8_ml_min, heater, heater_setpoint_cdeg, command,
  /// rate_hz.
  std::map<std::string, uint16_t> commands;

  /// Parses a template; throws std::runtime_error naming the origin and field
  /// ("hydrocast-rig.json: channels.pn.type: must be one of ...").
  static ModbusMap parse(const std::string& json_text, const std::string& origin = "register map");
  /// Reads a template file, or a shipped one by name ("hydrocast-rig",
  /// "generic-daq"). Throws std::runtime_error.
  static ModbusMap load(const std::string& path_or_name);
  /// The text of a shipped template ("hydrocast-rig", "generic-daq"); empty if unknown.
  static std::string shipped(const std::string& name);

  /// The reads of one poll: every field, in as few requests as possible
  /// (contiguous per table, at most 125 registers, holes of up to 16 read through).
  std::vector<ReadBlock> plan() const;
};

}  // namespace hydrocast::io
