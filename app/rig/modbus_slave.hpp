// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-rig --wire modbus: the rig twin as a Modbus RTU server (slave)
// serving the register map of docs/modbus.md. Frames are delimited by a
// silence of 3.5 characters at the chosen baud; since a pseudo-terminal
// carries bytes without the line's timing, each answer is held back until
// the moment its last byte would arrive on a real line at that baud, so poll
// rates over a pty are those of the wire. I/O-free like RigDevice: the
// caller feeds received bytes with the monotonic time and writes out.
#pragma once

#include <cstdint>
#include <cstdio>
#include <deque>
#include <optional>
#include <random>
#include <string>

#include "baud_mismatch.hpp"
#include "daq/modbus_rtu.hpp"
#include "rig_device.hpp"

namespace hydrocast::rigdev {

/// Input registers (FC 04) and holding registers (FC 03, 06, 16) of the
/// simulated rig; docs/modbus.md is the reference.
namespace reg {
inline constexpr uint16_t kEpoch = 0, kCounter = 2, kTimeMs = 4, kPn = 6, kPr = 8, kQs = 10, kTemp = 11,
                          kX = 12, kStatus = 14, kRate = 15, kIdentity = 16, kMapVersion = 17;
inline constexpr uint16_t kInputCount = 18;
inline constexpr uint16_t kIdentityValue = 0x4843;  ///< "HC"
inline constexpr uint16_t kMapVersionValue = 1;
inline constexpr uint16_t kHeartbeat = 0, kValve7 = 1, kValve17 = 2, kRelief25 = 3, kThrottle9 = 4,
                          kValve8 = 5, kHeater = 6, kHeaterSetpoint = 7, kCommand = 8, kSampleRate = 9,
                          kRelief23 = 10, kShutoff26 = 11;
inline constexpr uint16_t kHoldingCount = 12;
/// Status bits (input register 14).
inline constexpr uint16_t kSafe = 1u << 0, kWatchdogArmed = 1u << 1, kWatchdogTripped = 1u << 2,
                          kHeaterOn = 1u << 3;
}  // namespace reg

class ModbusSlave : public daq::modbus::RegisterBank {
 public:
  ModbusSlave(RigDevice& dev, uint8_t unit, uint32_t baud, const Faults& faults, std::FILE* log,
              uint64_t seed);

  /// Modbus TCP (modbus_tcp.hpp): one request's PDU for `unit` (0 and 255 count as this slave) at
  /// monotonic time now_s; the answer's PDU at once (no line timing), empty for another unit.
  std::string serve_tcp(uint8_t unit, std::string_view pdu, double now_s);
  /// Bytes from the host at monotonic time now_s.
  void receive(const char* data, std::size_t size, double now_s);
  /// Serves frames ended by silence and releases answers that are due.
  void poll(double now_s);
  /// Seconds until poll() has work (a frame's end, an answer due); negative: none.
  double next_deadline(double now_s) const;

  const char* pending_data() const { return out_.data() + sent_; }
  std::size_t pending_size() const { return out_.size() - sent_; }
  /// The link took n bytes of pending_data(): logs the answers completed.
  void consumed(std::size_t n);
  void discard_pending();

  uint64_t answered() const { return answered_; }

  // RegisterBank
  std::optional<daq::modbus::Exception> read_input(uint16_t address, uint16_t count, uint16_t* out) override;
  std::optional<daq::modbus::Exception> read_holding(uint16_t address, uint16_t count,
                                                     uint16_t* out) override;
  std::optional<daq::modbus::Exception> write_holding(uint16_t address, const uint16_t* values,
                                                      uint16_t count) override;

 private:
  void serve_frame(double now_s);

  RigDevice& dev_;
  uint8_t unit_;
  uint32_t baud_;
  double char_s_, t35_s_;
  Faults faults_;
  std::FILE* log_;
  std::mt19937_64 rng_;
  std::optional<BaudMismatch> tx_garble_, rx_garble_;

  std::string rx_;
  double rx_first_s_ = 0.0, rx_last_s_ = 0.0;
  double line_free_s_ = 0.0;  // when the emulated line has carried everything queued
  double now_s_ = 0.0;
  uint16_t heartbeat_ = 0;

  struct Answer {
    double due_s;
    std::string bytes;
    std::string log;  // the log line written once the answer is on the link
  };
  std::deque<Answer> waiting_;  // held back for the wire time
  std::string out_;
  std::size_t sent_ = 0;
  struct Mark {
    std::size_t end;
    std::string log;
  };
  std::deque<Mark> marks_;
  std::string poll_log_;  // set by read_input for the answer being built
  uint64_t answered_ = 0;
};

}  // namespace hydrocast::rigdev
