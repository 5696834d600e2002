// SPDX-License-Identifier: GPL-3.0-or-later
// Cleaning of recorded strokes before training (the paper's step: missing
// values, outliers, duplicates), configurable and reporting what it changed.
// Pure functions over strokes; the store is not touched.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "data/sample.hpp"

namespace hydrocast {

struct CleaningOptions {
  /// Drop samples with NaN in any measured channel (truth channels are not looked at).
  bool drop_missing = true;
  /// Drop a sample whose time equals that of an earlier sample of its stroke.
  bool drop_duplicates = true;
  /// Drop samples where a channel deviates from its rolling median by more
  /// than outlier_k robust standard deviations: |v - median| > k * s with
  /// s = max(1.4826 * MAD, outlier_min_scale), median and MAD over a window
  /// of outlier_window samples centred on the sample (shifted inside the
  /// stroke at its ends).
  bool drop_outliers = true;
  int outlier_window = 7;  ///< samples (made odd, at least 3)
  double outlier_k = 5.0;
  /// Floor of the robust scale per channel, SI units (Pa, Pa, m^3/s, degC, m),
  /// so that flat stretches (MAD 0) do not turn every small step into an outlier.
  Reading outlier_min_scale{2e4, 2e4, 1e-6, 0.05, 1e-4};
  /// Channels checked for outliers, in Channel order.
  std::array<bool, kChannelCount> outlier_channels{true, true, true, true, true};
  /// Strokes with fewer samples left than this are dropped.
  size_t min_samples = 10;
};

struct CleaningReport {
  size_t strokes_in = 0;
  size_t strokes_out = 0;
  size_t samples_in = 0;
  size_t samples_out = 0;
  size_t missing_samples = 0;                              ///< samples dropped for missing values
  std::array<size_t, kChannelCount> missing_by_channel{};  ///< NaN values among them, per channel
  size_t duplicate_samples = 0;
  size_t outlier_samples = 0;                                    ///< samples dropped as outliers
  std::array<size_t, kChannelCount> outliers_by_channel{};       ///< channels flagged among them
  size_t short_strokes = 0;                                      ///< strokes dropped as too short
  size_t short_stroke_samples = 0;                               ///< samples those strokes still had
  std::vector<std::pair<int64_t, std::string>> dropped_strokes;  ///< id and reason

  /// A few lines for people: counts per reason and channel.
  std::string summary() const;
};

struct CleaningResult {
  std::vector<Stroke> strokes;  ///< the strokes kept, in input order
  CleaningReport report;
};

/// Cleans every stroke and drops the strokes left too short.
CleaningResult clean_strokes(std::span<const Stroke> strokes, const CleaningOptions& options = {});

/// Cleans the samples of one stroke (missing, duplicates, outliers; not the
/// length rule), adding to report's sample counts.
Stroke clean_stroke_samples(const Stroke& stroke, const CleaningOptions& options, CleaningReport& report);

}  // namespace hydrocast
