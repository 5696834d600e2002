// SPDX-License-Identifier: GPL-3.0-or-later
// The numbers a report computes beside the evaluation: every model's
// predictions on rows (through the functions eval::evaluate_model uses) and
// the cylinder's characteristics per stroke. Plain numbers in SI units; the
// sections of report_builder.cpp turn them into tables and charts.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "eval/dataset.hpp"
#include "predict/model.hpp"

namespace hydrocast::report {

struct Predictions {
  std::vector<eval::Row> rows;
  std::map<std::string, std::vector<double>> by_model;  ///< m, one per row
};

/// Predictions of every model on rows, through the functions evaluate_model uses.
Predictions predict_rows(const eval::CampaignData& data, const predict::Model& m, std::vector<eval::Row> rows,
                         const eval::RowSettings& rs);

/// One complete stroke's characteristic point: over the middle 60 % of the
/// stroke (past the start transient, before the end), the speed from a
/// least-squares fit of the displacement, pressures and flow as medians.
struct StrokeCharacteristic {
  double pn = 0, dp = 0;  ///< cap-side pressure and pn - pr [Pa]
  double v = 0;           ///< piston speed [m/s]
  double leak = 0;        ///< inlet flow - piston area x speed [m^3/s]
  double flow = 0;        ///< the stroke's flow set point [m^3/s]
  double temp = 0;        ///< its temperature set point [degC]
};

/// The characteristic point of every stroke of at least 20 samples with a finite speed and flow.
std::vector<StrokeCharacteristic> stroke_characteristics(const eval::CampaignData& data);

}  // namespace hydrocast::report
