// SPDX-License-Identifier: GPL-3.0-or-later
// Seal wear across campaigns of one cylinder (docs/acceptance.md, "Seal
// wear"): per campaign, in the order of the test dates, the internal leakage
// and the starting pressures its acceptance run measured, and the eq. 17
// leakage coefficients identified from its ordinary extension strokes, with a
// warning when a figure passes its plan's limit or moves by more than a set
// fraction from the campaign before.
#pragma once

#include <string>
#include <vector>

#include "accept/judge.hpp"

namespace hydrocast::accept {

/// One campaign's figures (NaN where the campaign has no such step or strokes).
struct TrendPoint {
  std::string campaign;  ///< file name
  std::string serial, date;
  double leakage = kNaN;        ///< mL/min, the internal-leakage step's value
  double leakage_coeff = kNaN;  ///< m^3/(s*Pa), the settle (else decay) method's coefficient
  double start_extend = kNaN;   ///< MPa
  double start_retract = kNaN;  ///< MPa
  double eq17_k1 = kNaN;        ///< m^3/(s*Pa), from the ordinary strokes
  double eq17_k2 = kNaN;        ///< m^3/(s*Pa)
  int eq17_strokes = 0;         ///< strokes the eq. 17 fit used
  // the limits of the campaign's plan, in the figures' units (NaN without an acceptance run)
  double leakage_limit = kNaN, start_extend_limit = kNaN, start_retract_limit = kNaN;
};

struct TrendWarning {
  std::string campaign, figure, message;
};

struct Trend {
  std::string serial;
  std::vector<TrendPoint> points;  ///< by date
  std::vector<TrendWarning> warnings;
};

struct TrendOptions {
  double max_change = 0.25;  ///< relative change between consecutive campaigns that is warned about
};

/// The figures of a campaign file (an acceptance run, prediction strokes, or both).
TrendPoint trend_point(const std::string& campaign_path);
/// Orders the points by date, checks one serial number (throws PlanError "serial" naming the odd
/// campaign), and warns on the limits of the newest campaign that has them and on changes.
Trend seal_trend(std::vector<TrendPoint> points, const TrendOptions& opt = {});
std::string trend_to_json(const Trend& t);

}  // namespace hydrocast::accept
