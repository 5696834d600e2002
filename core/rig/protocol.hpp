// SPDX-License-Identifier: GPL-3.0-or-later
// The experimental protocol as data (docs/rig.md, paper section 3.1): the steps the
// operator follows, the test matrix, and the recording and validation
// settings of the runner. Read from resources/protocols/*.json.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <optional>

#include "data/sample.hpp"
#include "rig/disturbance.hpp"

namespace hydrocast::rig {

struct ProtocolError : std::runtime_error {
  ProtocolError(std::string field_path, const std::string& reason)
      : std::runtime_error(field_path.empty() ? reason : field_path + ": " + reason),
        field(std::move(field_path)) {}
  std::string field;
};

struct ProtocolStep {
  int number = 0;
  std::string text;
};

struct FlowSetting {
  double flow = 0.0;         ///< m^3/s
  bool valve8_only = false;  ///< set on speed-control valve 8 alone (throttle 9 closed)
};

/// Thresholds that decide whether a recorded stroke is usable.
struct Validation {
  double max_flow_cv = 0.05;     ///< std/mean of measured flow over the stroke's middle 80 %
  double max_flow_error = 0.15;  ///< |mean measured flow - set point| / set point
  double max_temp_range = 0.5;   ///< degC, max - min of measured temperature over the stroke
  double max_missing = 0.02;     ///< fraction of samples with a missing channel
  int min_samples = 20;
};

struct Protocol {
  std::string id = "paper";
  std::string name;
  std::vector<ProtocolStep> steps;
  std::vector<double> loads;         ///< relief valve 25 set points [Pa], inner loop
  std::vector<FlowSetting> flows;    ///< middle loop
  std::vector<double> temperatures;  ///< degC, outer loop
  double sample_rate = 100.0;        ///< Hz stored
  double record_from = 0.006;        ///< m: stored part of a stroke (measured displacement)
  double record_to = 0.240;          ///< m
  double rest_time = 0.5;            ///< s with valves centred before each stroke
  double temp_tolerance = 0.2;       ///< degC around the set point before strokes start
  double stroke_timeout = 60.0;      ///< s
  /// Whole strokes: record from the valve command to rest, closing valve 7
  /// when the measured displacement reaches close_at (start-up and stopping
  /// included); otherwise only the part between record_from and record_to.
  bool whole_stroke = false;
  double close_at = 0.230;     ///< m
  double pre_command = 0.0;    ///< s of rest recorded before the valve command (whole strokes)
  /// The scenario mix each condition's disturbance is drawn from (none: every stroke steady, no scenario).
  std::optional<ScenarioMix> scenarios;
  Validation validation;

  /// The test matrix in run order: temperatures outer, flows, loads inner.
  std::vector<Condition> matrix() const;
};

Protocol parse_protocol_json(std::string_view text);
Protocol load_protocol_file(const std::string& path);
std::string protocol_to_json(const Protocol& p);
/// The paper's protocol (what resources/protocols/paper.json holds).
Protocol paper_protocol();

}  // namespace hydrocast::rig
