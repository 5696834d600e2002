// SPDX-License-Identifier: GPL-3.0-or-later
// Samples, strokes and their conditions: the data every part of HydroCast
// exchanges. SI units throughout (Pa gauge, m^3/s, degC, m, s).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace hydrocast {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The five sensor channels of the rig, in the order of every table.
enum class Channel : int { pn = 0, pr = 1, qs = 2, temp = 3, x = 4 };
inline constexpr int kChannelCount = 5;

/// One value per channel, SI units: pn, pr in Pa (gauge), qs in m^3/s,
/// temp in degC, x in m (piston displacement from the retracted end).
struct Reading {
  double pn = kNaN;
  double pr = kNaN;
  double qs = kNaN;
  double temp = kNaN;
  double x = kNaN;

 private:
  /// The member of a channel, for the const and the mutable operator[].
  template <class R>
  static auto& channel(R& r, Channel c) {
    switch (c) {
      case Channel::pn:
        return r.pn;
      case Channel::pr:
        return r.pr;
      case Channel::qs:
        return r.qs;
      case Channel::temp:
        return r.temp;
      case Channel::x:
        break;
    }
    return r.x;
  }

 public:
  double operator[](Channel c) const { return channel(*this, c); }
  double& operator[](Channel c) { return channel(*this, c); }
  bool operator==(const Reading&) const = default;
};

/// The phase of a stroke a sample belongs to (docs/file-formats.md, "Phases"):
/// from the valve command until the measured speed first comes within 5 % of
/// its steady value (startup), steady motion, a disturbance from its onset
/// until 200 ms after it settles (disturbed), from the close command to rest
/// (stopping). `unknown` where no phase was labelled (data of version 1).
enum class Phase : uint8_t { unknown = 0, startup, steady, disturbed, stopping };
inline constexpr int kPhaseCount = 5;

std::string_view to_string(Phase p);
/// Parses "unknown", "startup", "steady", "disturbed", "stopping" (and "" as
/// unknown); throws std::invalid_argument.
Phase phase_from_string(std::string_view s);

/// A sample as acquired: device time, the DAQ's epoch and sequence number,
/// the measured channels and, for simulated data, the true state beside them
/// (NaN where unknown, as for a real rig), and the phase of its stroke.
struct Sample {
  double t = 0.0;      ///< device time [s]
  uint32_t epoch = 0;  ///< device start/reset counter (DAQ)
  uint32_t seq = 0;    ///< frame sequence number (DAQ)
  Reading measured;
  Reading truth;
  Phase phase = Phase::unknown;
  bool operator==(const Sample&) const = default;
};

/// The operating condition of one stroke of the test matrix.
struct Condition {
  int index = -1;            ///< position in the test matrix (-1: manual)
  double load_pa = kNaN;     ///< relief valve 25 set point [Pa]
  double flow_m3s = kNaN;    ///< inlet flow set point [m^3/s]
  double temp_c = kNaN;      ///< oil temperature set point [degC]
  bool valve8_only = false;  ///< flow set on speed-control valve 8 alone
  bool operator==(const Condition&) const = default;
};

enum class StrokeStatus { recording, complete, aborted, rejected };

std::string_view to_string(StrokeStatus s);
/// Parses "recording", "complete", "aborted", "rejected"; throws std::invalid_argument.
StrokeStatus stroke_status_from_string(std::string_view s);

/// A stroke: one extension of cylinder 12 from start of motion to stop.
struct Stroke {
  int64_t id = 0;
  Condition condition;
  StrokeStatus status = StrokeStatus::recording;
  std::string reason;  ///< why rejected or aborted; empty otherwise
  std::vector<Sample> samples;
  double t_start = kNaN;  ///< device time at which the stroke began [s]
  /// The disturbance scenario the stroke ran under (rig/disturbance.hpp:
  /// "steady", "load_step_up", ...); empty when none was set (paper protocol, acquired data).
  std::string scenario;
};

/// A time-stamped entry of a campaign's event log.
struct Event {
  double device_time = kNaN;  ///< device time [s], NaN if none
  std::string wall_time;      ///< ISO 8601 time of day (UTC)
  std::string kind;           ///< setpoint, command, confirm, alarm, link, info
  std::string message;
  double ambient_c = kNaN;  ///< ambient temperature [degC]
};

/// Metadata of one sensor: range, identity, calibration.
struct SensorInfo {
  Channel channel = Channel::pn;
  std::string unit;       ///< engineering unit shown to people (MPa, L/min, degC, mm)
  double range_lo = 0.0;  ///< in the engineering unit
  double range_hi = 0.0;
  std::string serial;
  std::string calibration_date;  ///< ISO date
  double zero = 0.0;             ///< calibration offset, engineering unit
  double span = 1.0;             ///< calibration gain
};

}  // namespace hydrocast
