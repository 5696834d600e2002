// SPDX-License-Identifier: GPL-3.0-or-later
// Frames and commands of the DAQ line protocol, version 1
// (docs/daq-protocol.md), with their encoder and decoder.
//
// A line is `$<body>*<CRC>` + line end, where <body> is comma-separated
// fields starting with the frame type and <CRC> is the CRC-16/CCITT-FALSE of
// <body> as four upper-case hex digits. Numbers are integer counts of the
// last decimal on the wire, so that encode/decode round trips are exact.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

#include "daq/channels.hpp"

namespace hydrocast::daq {

inline constexpr uint32_t kProtocolVersion = 1;
inline constexpr char kStartChar = '$';
inline constexpr char kChecksumChar = '*';
/// Longest line, from '$' through the line end (CR LF) inclusive.
inline constexpr std::size_t kMaxLineBytes = 256;
/// Longest frame, '$' through the four checksum digits (line end excluded).
inline constexpr std::size_t kMaxFrameBytes = kMaxLineBytes - 2;
/// Longest identifier (rig id, firmware) and free text (ack message, event detail).
inline constexpr std::size_t kMaxIdBytes = 32;
inline constexpr std::size_t kMaxTextBytes = 64;
/// The device goes to its safe state after this long without a valid command.
inline constexpr uint32_t kWatchdogTimeoutMs = 1000;

enum class ValvePosition : uint8_t { extend, centre, retract };  ///< wire: E C R
enum class WatchdogState : uint8_t { off, ok, tripped };         ///< wire: OFF OK TRIP
/// wire: OK BAD_FRAME UNKNOWN RANGE REFUSED
enum class AckCode : uint8_t { ok, bad_frame, unknown, range, refused };
/// wire: RESET SAFE CLEARED OVERRUN LIMIT INFO
enum class EventKind : uint8_t { reset, safe, cleared, overrun, limit, info };

// ---- device to host -------------------------------------------------------

/// `D`: one sample of the five channels.
struct DataFrame {
  uint32_t epoch = 0;     ///< device start/reset counter
  uint32_t seq = 0;       ///< data frame counter within the epoch, wraps at 2^32
  uint64_t t_us = 0;      ///< device time since the epoch began [us]
  ChannelCounts value{};  ///< counts per channel (see kChannels); kMissing = empty field
  bool operator==(const DataFrame&) const = default;
};

struct ChannelRange {
  int32_t lo = 0;  ///< counts of the channel's last decimal
  int32_t hi = 0;
  bool operator==(const ChannelRange&) const = default;
};

/// `H`: identity, sent at start and in answer to IDENT.
struct HelloFrame {
  uint32_t version = kProtocolVersion;
  std::string rig_id;    ///< 1..32 of [A-Za-z0-9._-]
  std::string firmware;  ///< 1..32 of [A-Za-z0-9._-]
  uint32_t rate_hz = 0;
  uint32_t watchdog_ms = kWatchdogTimeoutMs;
  uint32_t epoch = 0;
  std::array<ChannelRange, kChannelCount> range{};  ///< in data-frame order
  bool operator==(const HelloFrame&) const = default;
};

/// `A`: the answer to one command.
struct AckFrame {
  uint32_t id = 0;  ///< the command's id
  AckCode code = AckCode::ok;
  std::string message;  ///< 0..64 printable characters except $ * ,
  bool operator==(const AckFrame&) const = default;
};

/// `S`: the state of the device and the rig's actuators.
struct StatusFrame {
  uint32_t epoch = 0;
  uint64_t t_us = 0;
  ValvePosition valve7 = ValvePosition::centre;
  ValvePosition valve17 = ValvePosition::centre;
  int32_t relief25_kpa = 0;      ///< relief valve 25 set point, MPa with 3 decimals
  int32_t throttle9_ml_min = 0;  ///< throttle 9 flow, L/min with 3 decimals
  int32_t valve8_ml_min = 0;     ///< speed-control valve 8 flow, L/min with 3 decimals
  bool heater_on = false;
  int32_t heater_setpoint_cdeg = 0;  ///< degC with 2 decimals
  WatchdogState watchdog = WatchdogState::off;
  bool safe = false;
  bool streaming = false;
  uint32_t rate_hz = 0;
  uint32_t rx_dropped = 0;  ///< host lines the device dropped (bad checksum, malformed, over-long) this epoch
  bool operator==(const StatusFrame&) const = default;
};

/// `E`: something happened on the device.
struct EventFrame {
  uint32_t epoch = 0;
  uint64_t t_us = 0;
  EventKind kind = EventKind::info;
  std::string detail;  ///< 0..64 printable characters except $ * ,
  bool operator==(const EventFrame&) const = default;
};

// ---- host to device: `C,<id>,<VERB>[,<arg>]` -------------------------------

struct StartStreaming {  ///< START
  uint32_t id = 0;
  bool operator==(const StartStreaming&) const = default;
};
struct StopStreaming {  ///< STOP
  uint32_t id = 0;
  bool operator==(const StopStreaming&) const = default;
};
struct SetRate {  ///< RATE,<Hz>
  uint32_t id = 0;
  uint32_t rate_hz = 0;
  bool operator==(const SetRate&) const = default;
};
struct Identify {  ///< IDENT
  uint32_t id = 0;
  bool operator==(const Identify&) const = default;
};
struct Heartbeat {  ///< HB
  uint32_t id = 0;
  bool operator==(const Heartbeat&) const = default;
};
struct SetDirectionalValve {  ///< V7,<E|C|R> or V17,<E|C|R>
  uint32_t id = 0;
  uint8_t valve = 7;  ///< 7 (test cylinder 12) or 17 (load cylinder 16)
  ValvePosition position = ValvePosition::centre;
  bool operator==(const SetDirectionalValve&) const = default;
};
struct SetRelief25 {  ///< RV25,<MPa, 3 decimals>
  uint32_t id = 0;
  int32_t kpa = 0;
  bool operator==(const SetRelief25&) const = default;
};
struct SetRelief23 {  ///< RV23,<MPa, 3 decimals>: the system pressure (0: the rig's own setting)
  uint32_t id = 0;
  int32_t kpa = 0;
  bool operator==(const SetRelief23&) const = default;
};
struct SetShutoff26 {  ///< SV26,<0|1>: shut-off valve 26 in line A closed (1) or open (0)
  uint32_t id = 0;
  bool shut = false;
  bool operator==(const SetShutoff26&) const = default;
};
struct SetThrottle9 {  ///< TH9,<L/min, 3 decimals>
  uint32_t id = 0;
  int32_t ml_min = 0;
  bool operator==(const SetThrottle9&) const = default;
};
struct SetValve8 {  ///< SC8,<L/min, 3 decimals>
  uint32_t id = 0;
  int32_t ml_min = 0;
  bool operator==(const SetValve8&) const = default;
};
struct SetHeater {  ///< HEAT,<0|1>
  uint32_t id = 0;
  bool on = false;
  bool operator==(const SetHeater&) const = default;
};
struct SetHeaterSetpoint {  ///< HEATSP,<degC, 2 decimals>
  uint32_t id = 0;
  int32_t cdeg = 0;
  bool operator==(const SetHeaterSetpoint&) const = default;
};
struct EmergencyStop {  ///< ESTOP
  uint32_t id = 0;
  bool operator==(const EmergencyStop&) const = default;
};
struct ClearSafeState {  ///< CLEAR
  uint32_t id = 0;
  bool operator==(const ClearSafeState&) const = default;
};

using Frame =
    std::variant<DataFrame, HelloFrame, AckFrame, StatusFrame, EventFrame, StartStreaming, StopStreaming,
                 SetRate, Identify, Heartbeat, SetDirectionalValve, SetRelief25, SetThrottle9, SetValve8,
                 SetHeater, SetHeaterSetpoint, EmergencyStop, ClearSafeState, SetRelief23, SetShutoff26>;

/// True for the host-to-device alternatives (the `C` frames).
bool is_command(const Frame& f) noexcept;

/// A data frame as a HydroCast sample (SI units, t in s; truth unknown: NaN).
Sample to_sample(const DataFrame& f) noexcept;
/// A sample's measured values as a data frame: t rounded to 1 us (0 when
/// negative or NaN), values rounded to the wire's decimals (kMissing when NaN
/// or out of range).
DataFrame to_data_frame(const Sample& s) noexcept;

// ---- encoding --------------------------------------------------------------

/// Appends one complete line (`$...*XXXX\n`) to `out`; reuses its capacity.
/// Throws std::invalid_argument for a frame the protocol cannot carry (text
/// with forbidden characters or too long, valve other than 7/17, kMissing
/// outside a data frame's channel values).
void encode_to(const Frame& f, std::string& out);
/// Allocation-free data frame encoder: writes the line into `buf` and returns
/// its length (never more than kMaxLineBytes).
std::size_t encode_data(const DataFrame& f, char (&buf)[kMaxLineBytes]) noexcept;
/// One complete line, line end included.
std::string encode(const Frame& f);

// ---- decoding --------------------------------------------------------------

enum class DecodeError : uint8_t {
  empty,                ///< nothing but line end
  no_start,             ///< does not begin with '$'
  too_long,             ///< longer than kMaxFrameBytes
  bad_character,        ///< a byte outside 0x20..0x7E, or '$' inside the frame
  no_checksum,          ///< no '*' followed by four upper-case hex digits at the end
  bad_checksum,         ///< CRC mismatch
  unknown_type,         ///< first field is not a known frame type or command verb
  bad_field_count,      ///< too few or too many fields for the type
  bad_field,            ///< a field does not follow the grammar
  unsupported_version,  ///< hello of a protocol version other than 1
};

std::string_view to_string(DecodeError e) noexcept;

struct DecodeFailure {
  DecodeError code = DecodeError::empty;
  int field = -1;           ///< index of the offending field (0 = type), -1 if none
  uint32_t command_id = 0;  ///< for a `C` line with a good checksum: its id (for the ack), else 0
  bool operator==(const DecodeFailure&) const = default;
};

/// "bad field 3" style description.
std::string describe(const DecodeFailure& e);

/// A value or the reason there is none.
template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Result(DecodeFailure e) : v_(e) {}         // NOLINT(google-explicit-constructor)
  bool ok() const noexcept { return v_.index() == 0; }
  explicit operator bool() const noexcept { return ok(); }
  /// Throws std::bad_variant_access when !ok().
  const T& value() const& { return std::get<0>(v_); }
  T& value() & { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  /// Throws std::bad_variant_access when ok().
  const DecodeFailure& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, DecodeFailure> v_;
};

using DecodeResult = Result<Frame>;

/// Decodes one line: '$' through the checksum, optionally followed by CR
/// and/or LF. Strict: accepts exactly the canonical text encode() writes,
/// so encode(decode_line(l).value()) reproduces l up to the line end.
DecodeResult decode_line(std::string_view line);

}  // namespace hydrocast::daq
