// SPDX-License-Identifier: GPL-3.0-or-later
// The simulated DAQ device behind hydrocast-rig: the digital twin stepped in
// real time, its samples encoded as protocol v1 data frames, the host's
// commands executed (docs/daq-protocol.md), the heartbeat watchdog and the
// safe state, and the fault injections of docs/acquisition.md. I/O-free: the
// caller feeds received bytes and the monotonic time, and writes out().
#pragma once

#include <cstdint>
#include <cstdio>
#include <deque>
#include <optional>
#include <random>
#include <string>

#include "baud_mismatch.hpp"
#include "daq/frame.hpp"
#include "daq/framer.hpp"
#include "rig/rig_config.hpp"
#include "rig/simulated_rig.hpp"

namespace hydrocast::rigdev {

struct Faults {
  double drop_pct = 0.0;         ///< data frames not sent (their seq is skipped)
  double corrupt_pct = 0.0;      ///< data frames sent with one byte changed (bad checksum)
  double garbage_every_s = 0.0;  ///< a burst of random bytes between frames every S seconds
  bool wrong_baud = false;       ///< every byte as a receiver at a mismatched baud rate sees it
};

/// The wire the device speaks: the line protocol v1 (frames and commands on
/// the link), Modbus RTU, where the device only holds the latest sample
/// for a register map (modbus_slave.hpp) and takes commands from it, or a
/// text stream as a microcontroller prints it: one line per sample,
/// "D,<seq>,<t ms>,<pn MPa>,<pr MPa>,<qs L/min>,<T degC>,<x mm>", no commands
/// (resources/text-profiles/hydrocast-rig.json describes it).
enum class Wire : uint8_t { line, modbus, text };

/// The latest sample (Wire::modbus): what the input registers serve.
struct LatestSample {
  bool valid = false;
  uint32_t epoch = 0, seq = 0;
  uint64_t t_us = 0;
  daq::ChannelCounts counts{};
};

/// One line of the device log (--log): what was written to the link and when.
enum class Mark : uint8_t { frame, corrupt, garbled, other };

class RigDevice {
 public:
  /// The twin at rest with its oil at oil_temp_c [degC] (and the heater set point there).
  RigDevice(const rig::RigConfig& cfg, uint64_t seed, uint32_t epoch, uint32_t rate_hz, Faults faults,
            std::FILE* log, Wire wire = Wire::line, double oil_temp_c = 24.0);

  /// Runs the model up to monotonic time now_s, producing the due frames.
  /// `can_send` false: the link is down or nobody listens; data frames are
  /// not produced for it (their seq numbers are skipped).
  void advance(double now_s, bool can_send);
  /// Bytes from the host.
  void receive(const char* data, std::size_t size, double now_s);
  /// Restarts the device: new epoch, seq and device time from 0, streaming off,
  /// actuators centred, watchdog off. Logs `event reset`.
  void reset(const std::string& cause);
  /// Executes an operator command that did not come as a line (a Modbus
  /// register write): feeds and arms the watchdog like any valid command.
  void apply(const daq::Frame& command, double now_s);
  /// Logs `event KIND DEVICE_TIME`.
  void log_event(const char* kind);

  /// Bytes waiting for the link.
  const char* pending_data() const { return out_.data() + sent_; }
  std::size_t pending_size() const { return out_.size() - sent_; }
  /// The link accepted n bytes of pending_data(): logs the frames completed.
  void consumed(std::size_t n);
  /// Drops what was not written yet (the link went away).
  void discard_pending();

  double device_time_s() const;
  bool streaming() const { return streaming_; }
  bool safe() const { return safe_; }
  uint32_t epoch() const { return epoch_; }
  uint64_t frames_logged() const { return frames_logged_; }
  uint32_t rate_hz() const { return rate_hz_; }
  daq::WatchdogState watchdog() const { return wd_; }
  const LatestSample& latest() const { return latest_; }
  uint64_t samples_taken() const { return samples_taken_; }
  daq::ValvePosition valve7() const { return v7_; }
  daq::ValvePosition valve17() const { return v17_; }
  int32_t relief25_kpa() const { return rv25_kpa_; }
  int32_t throttle9_ml_min() const { return th9_ml_; }
  int32_t valve8_ml_min() const { return sc8_ml_; }
  bool heater_on() const { return heater_; }
  int32_t heater_setpoint_cdeg() const { return heat_sp_cdeg_; }
  int32_t relief23_kpa() const { return rv23_kpa_; }
  bool shutoff26_closed() const { return sv26_; }

 private:
  void emit(const daq::Frame& f, Mark m = Mark::other, uint32_t seq = 0, uint64_t t_us = 0);
  /// Wire::text: one sample as a line (or a drop, by the fault settings).
  void emit_text_sample(const Sample& s, uint32_t seq);
  void emit_line(const std::string& line, Mark m, uint32_t seq, uint64_t t_us);
  void handle(const daq::Frame& f, double now_s);
  void ack(uint32_t id, daq::AckCode c, const std::string& msg = {});
  void send_status();
  void send_hello();
  void send_event(daq::EventKind k, const std::string& detail);
  void enter_safe(const std::string& cause);
  void apply_inputs();
  uint64_t t_us() const;

  rig::RigConfig cfg_;
  rig::SimulatedRig rig_;
  std::mt19937_64 rng_;
  Faults faults_;
  std::FILE* log_;
  Wire wire_;
  LatestSample latest_;
  uint32_t logged_seq_ = 0xFFFFFFFFu;  // the latest sample's log line is written
  uint64_t samples_taken_ = 0;
  std::optional<BaudMismatch> tx_garble_, rx_garble_;

  uint32_t epoch_;
  uint32_t rate_hz_;
  uint32_t seq_ = 0;
  uint64_t samples_in_epoch_ = 0;  // samples taken since the epoch began
  double epoch_t0_ = 0.0;          // rig time at the epoch's start
  double anchor_s_ = -1.0;         // monotonic time of sample `anchor_k_`
  uint64_t anchor_k_ = 0;
  double next_status_s_ = 0.0;
  double next_garbage_s_ = 0.0;

  bool streaming_ = false;
  bool next_junk_comment_ = true;  ///< Wire::text: junk lines alternate between a comment and an error
  bool safe_ = false;
  daq::WatchdogState wd_ = daq::WatchdogState::off;
  double last_cmd_s_ = 0.0;
  uint32_t rx_dropped_ = 0;
  uint64_t overrun_ = 0;  // samples that could not be sent, not reported yet

  // operator settings in wire units
  daq::ValvePosition v7_ = daq::ValvePosition::centre, v17_ = daq::ValvePosition::centre;
  int32_t rv25_kpa_ = 0, th9_ml_ = 0, sc8_ml_ = 0, heat_sp_cdeg_ = 2400;
  int32_t rv23_kpa_ = 0;  ///< 0: the rig file's system pressure
  bool heater_ = false, sv26_ = false;

  daq::LineFramer framer_;
  std::string out_;
  std::size_t sent_ = 0;
  struct Pending {
    std::size_t end;
    Mark mark;
    uint32_t epoch, seq;
    uint64_t t_us;
  };
  std::deque<Pending> marks_;
  uint64_t frames_logged_ = 0;
  std::string scratch_;
};

}  // namespace hydrocast::rigdev
