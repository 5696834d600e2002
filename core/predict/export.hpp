// SPDX-License-Identifier: GPL-3.0-or-later
// Exports of a HydroCast model for use outside HydroCast:
//  - JSON: the model file itself (model_file.hpp);
//  - CSV: the weights and biases of every network, one row per number
//    (weights.csv), the scalers (scalers.csv) and the horizon, window, regime
//    rule and envelope (model.csv);
//  - C99: a dependency-free header and source (only <math.h>) for a
//    controller, computing the cascade with its scalers and the ensemble's
//    gating rule exactly as RealtimePredictor in exact mode does.
// Numbers are written with 17 significant digits, which round-trip.
// See docs/deployment.md.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "predict/model.hpp"

namespace hydrocast::predict {

/// Writes DIR/model.json. Returns the files written.
std::vector<std::filesystem::path> export_json(const Model& m, const std::filesystem::path& dir);
/// Writes DIR/weights.csv, DIR/scalers.csv, DIR/model.csv.
std::vector<std::filesystem::path> export_csv(const Model& m, const std::filesystem::path& dir);
/// Writes DIR/<name>.h and DIR/<name>.c; the C identifiers start with
/// `<name>_` (name must be a C identifier).
std::vector<std::filesystem::path> export_c(const Model& m, const std::filesystem::path& dir,
                                            const std::string& name = "hydrocast_model");

}  // namespace hydrocast::predict
