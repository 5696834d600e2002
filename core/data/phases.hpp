// SPDX-License-Identifier: GPL-3.0-or-later
// The phase of every sample of a stroke (docs/file-formats.md, "Phases"),
// from the commands the runner or the operator gave and the measured
// displacement: startup from the valve command until the measured speed first
// comes within 5 % of its steady value, disturbed from a disturbance's onset
// until 200 ms after it settles, stopping from the close command to the end,
// steady otherwise. Later phases in that list win where they overlap
// (stopping, then disturbed, then startup). Samples before the command are
// at rest before the stroke: unknown.
#pragma once

#include <vector>

#include "data/sample.hpp"

namespace hydrocast {

/// What was commanded during a stroke, in device time [s].
struct PhaseMarks {
  double t_command = kNaN;  ///< valve command to move (NaN: before the recording or unknown)
  double t_close = kNaN;    ///< close command (NaN: none in the recording)
  struct Interval {
    double onset = kNaN;    ///< disturbance onset
    double settled = kNaN;  ///< when it settled (infinity: it lasts to the end)
  };
  std::vector<Interval> disturbances;
};

struct PhaseRule {
  double speed_tolerance = 0.05;  ///< startup ends within this fraction of the steady speed
  double settle_margin = 0.2;     ///< s after a disturbance settles that still count as disturbed
  double speed_window = 0.05;     ///< s of measured displacement in each least-squares speed
};

/// Measured speed at each sample [m/s]: the least-squares slope of the
/// measured displacement over the samples of the last `window` seconds
/// (NaN where fewer than three finite samples).
std::vector<double> measured_speed(const std::vector<Sample>& samples, double window);

/// Marks of a stroke recorded without its commands (acquired by a DAQ that
/// does not report the valve): the command at the first sample (the stroke
/// detector starts a stroke when the piston leaves rest), and, when the
/// stroke ends at rest, the close at the first sample after the last one
/// whose measured speed is within the tolerance of the steady speed (so
/// `stopping` runs from where the piston begins to decelerate); no
/// disturbances (they are not known without the runner's schedule).
PhaseMarks marks_from_motion(const std::vector<Sample>& samples, const PhaseRule& rule = {});

/// Sets every sample's phase. Returns the steady speed the startup was judged
/// against [m/s]: the median measured speed from the command to the first
/// disturbance or the close command (NaN when there is no motion to judge).
double label_phases(std::vector<Sample>& samples, const PhaseMarks& marks, const PhaseRule& rule = {});

}  // namespace hydrocast
