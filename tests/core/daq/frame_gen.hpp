// SPDX-License-Identifier: GPL-3.0-or-later
// Seeded random frames of every kind, for the DAQ codec tests.
#pragma once

#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <variant>

#include "daq/crc16.hpp"
#include "daq/frame.hpp"

namespace hydrocast::daq::test {

class FrameGen {
 public:
  explicit FrameGen(uint32_t seed) : rng_(seed) {}

  uint32_t u32() { return pick(4) == 0 ? edge_u32() : static_cast<uint32_t>(rng_()); }
  uint64_t u64() {
    if (pick(4) == 0) return pick(2) ? std::numeric_limits<uint64_t>::max() : 0;
    return (static_cast<uint64_t>(rng_()) << 32 | rng_()) >> pick(64);
  }
  /// Any count the wire carries (kMissing excluded), biased to edges and small values.
  int32_t counts() {
    switch (pick(5)) {
      case 0:
        return std::numeric_limits<int32_t>::min() + 1;
      case 1:
        return std::numeric_limits<int32_t>::max();
      case 2:
        return static_cast<int32_t>(pick(21)) - 10;
      default: {
        const auto v = static_cast<int32_t>(rng_());
        return v == std::numeric_limits<int32_t>::min() ? 0 : v >> pick(31);
      }
    }
  }
  std::string id() {
    static constexpr char kChars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-";
    std::string s(1 + pick(16), 'x');
    for (char& c : s) c = kChars[pick(sizeof kChars - 1)];
    return s;
  }
  std::string text() {
    std::string s(pick(3) == 0 ? 0 : pick(kMaxTextBytes + 1), ' ');
    for (char& c : s) {
      do c = static_cast<char>(0x20 + pick(0x5F));
      while (c == '$' || c == '*' || c == ',');
    }
    return s;
  }
  ValvePosition valve() { return static_cast<ValvePosition>(pick(3)); }

  /// A random instance of alternative `index` of Frame.
  Frame make(std::size_t index) {
    switch (index) {
      case 0: {
        DataFrame f{u32(), u32(), u64(), {}};
        for (auto& v : f.value) v = pick(6) == 0 ? kMissing : counts();
        return f;
      }
      case 1: {
        HelloFrame f;
        f.rig_id = id();
        f.firmware = id();
        f.rate_hz = u32();
        f.watchdog_ms = u32();
        f.epoch = u32();
        for (auto& r : f.range) r = {counts() >> 8, counts() >> 8};  // keeps the line within 254 bytes
        return f;
      }
      case 2:
        return AckFrame{u32(), static_cast<AckCode>(pick(5)), text()};
      case 3: {
        StatusFrame f;
        f.epoch = u32();
        f.t_us = u64();
        f.valve7 = valve();
        f.valve17 = valve();
        f.relief25_kpa = counts();
        f.throttle9_ml_min = counts();
        f.valve8_ml_min = counts();
        f.heater_on = pick(2);
        f.heater_setpoint_cdeg = counts();
        f.watchdog = static_cast<WatchdogState>(pick(3));
        f.safe = pick(2);
        f.streaming = pick(2);
        f.rate_hz = u32();
        f.rx_dropped = u32();
        return f;
      }
      case 4:
        return EventFrame{u32(), u64(), static_cast<EventKind>(pick(6)), text()};
      case 5:
        return StartStreaming{u32()};
      case 6:
        return StopStreaming{u32()};
      case 7:
        return SetRate{u32(), u32()};
      case 8:
        return Identify{u32()};
      case 9:
        return Heartbeat{u32()};
      case 10:
        return SetDirectionalValve{u32(), static_cast<uint8_t>(pick(2) ? 7 : 17), valve()};
      case 11:
        return SetRelief25{u32(), counts()};
      case 12:
        return SetThrottle9{u32(), counts()};
      case 13:
        return SetValve8{u32(), counts()};
      case 14:
        return SetHeater{u32(), pick(2) == 1};
      case 15:
        return SetHeaterSetpoint{u32(), counts()};
      case 16:
        return EmergencyStop{u32()};
      case 17:
        return ClearSafeState{u32()};
      case 18:
        return SetRelief23{u32(), counts()};
      case 19:
        return SetShutoff26{u32(), pick(2) == 1};
      default:
        return DataFrame{};
    }
  }
  Frame any() { return make(pick(std::variant_size_v<Frame>)); }

  std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  std::mt19937& rng() { return rng_; }

 private:
  uint32_t edge_u32() {
    static constexpr uint32_t kEdges[] = {0, 1, 9, 10, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFE, 0xFFFFFFFF};
    return kEdges[pick(8)];
  }
  std::mt19937 rng_;
};

/// `$body*XXXX\n` with the right CRC, for lines that must fail after the checksum.
inline std::string with_crc(const std::string& body) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  const uint16_t crc = crc16(body);
  std::string s = "$" + body + "*";
  for (int shift = 12; shift >= 0; shift -= 4) s += kHex[(crc >> shift) & 0xF];
  return s + "\n";
}

}  // namespace hydrocast::daq::test
