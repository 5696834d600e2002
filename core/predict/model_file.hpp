// SPDX-License-Identifier: GPL-3.0-or-later
// The HydroCast model file: one JSON document holding everything in Model
// (model.hpp). Format described in docs/model-format.md.
//
// Numbers are written in shortest round-trip form, so a model saved and
// loaded has the same bits in every weight, scaler bound and threshold, and
// predicts bit for bit the same. Loading validates the whole document (format
// and version, shapes of every network against its stage, scaler columns,
// fixed inputs against the horizon and window, finite numbers, the regime
// rule, the envelope) and, when asked, the horizon and the rig's geometry;
// every problem is a ModelFileError whose message starts with the path of the
// offending field ("cascade.stage2.net.layers[1].bias[3]: not a finite number").
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "predict/model.hpp"

namespace hydrocast::predict {

/// Version of the model file this build writes. Version 2 marks the keys
/// that change what a model predicts and that builds reading version 1 did
/// not know (and would have ignored, predicting wrongly): a network's
/// residual_all and residual_slope_input / residual_slope_gain, a cascade's
/// stage3_residual_dx_gain, the model's slope_span (docs/model-format.md).
/// Such a build refuses a version-2 file instead.
inline constexpr int kModelFormatVersion = 2;
/// Oldest version this build reads (version-1 files are read as before,
/// with any of the version-2 keys they carry).
inline constexpr int kOldestModelFormatVersion = 1;

/// A model file cannot be written or read. what() is "<field>: <problem>";
/// field() is the path alone ("document" for the file as a whole).
class ModelFileError : public std::runtime_error {
 public:
  ModelFileError(std::string field, const std::string& problem)
      : std::runtime_error(field + ": " + problem), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// What the caller requires of the model it loads.
struct LoadExpectations {
  /// The prediction horizon t1 - t0 [s] the caller will use; a model trained
  /// for another horizon is rejected (relative tolerance 1e-9).
  std::optional<double> horizon;
  /// The rig the model will run on: bore, rod and stroke must match the
  /// model's (relative tolerance 1e-9). The id is compared only if non-empty.
  std::optional<RigIdentity> rig;
};

std::string model_to_json_text(const Model& m);
Model model_from_json_text(std::string_view text, const LoadExpectations& expect = {});

/// Writes the model file (to a temporary next to it, then renamed).
/// Throws ModelFileError on an invalid model or an I/O failure.
void save_model(const Model& m, const std::string& path);
Model load_model(const std::string& path, const LoadExpectations& expect = {});

}  // namespace hydrocast::predict
