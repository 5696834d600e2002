// SPDX-License-Identifier: GPL-3.0-or-later
#include "data/cleaning.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <unordered_set>

namespace hydrocast {

namespace {

constexpr const char* kChannelLabel[kChannelCount] = {"pn", "pr", "qs", "T", "x"};

double median_of(std::vector<double>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

/// Flags the samples of one channel that break the rolling median/MAD rule.
void flag_outliers(const std::vector<Sample>& s, Channel ch, const CleaningOptions& opt,
                   std::vector<char>& flag) {
  const size_t n = s.size();
  int w = std::max(3, opt.outlier_window);
  if (w % 2 == 0) ++w;
  const size_t win = std::min(n, static_cast<size_t>(w));
  if (win < 3) return;
  const size_t half = win / 2;
  const double floor = opt.outlier_min_scale[ch];
  std::vector<double> buf(win), dev(win);
  for (size_t i = 0; i < n; ++i) {
    size_t lo = i >= half ? i - half : 0;
    if (lo + win > n) lo = n - win;
    for (size_t j = 0; j < win; ++j) buf[j] = s[lo + j].measured[ch];
    const double med = median_of(buf);
    for (size_t j = 0; j < win; ++j) dev[j] = std::fabs(s[lo + j].measured[ch] - med);
    const double mad = median_of(dev);
    const double scale = std::max(1.4826 * mad, std::isnan(floor) ? 0.0 : floor);
    if (std::fabs(s[i].measured[ch] - med) > opt.outlier_k * scale) flag[i] = 1;
  }
}

}  // namespace

Stroke clean_stroke_samples(const Stroke& stroke, const CleaningOptions& opt, CleaningReport& rep) {
  Stroke out = stroke;
  out.samples.clear();
  out.samples.reserve(stroke.samples.size());
  rep.samples_in += stroke.samples.size();

  std::unordered_set<uint64_t> seen_t;
  for (const Sample& s : stroke.samples) {
    if (opt.drop_missing) {
      bool missing = false;
      for (int c = 0; c < kChannelCount; ++c) {
        if (std::isnan(s.measured[static_cast<Channel>(c)])) {
          ++rep.missing_by_channel[static_cast<size_t>(c)];
          missing = true;
        }
      }
      if (missing) {
        ++rep.missing_samples;
        continue;
      }
    }
    if (opt.drop_duplicates) {
      const double t = s.t == 0.0 ? 0.0 : s.t;  // one key for +0 and -0
      uint64_t key = 0;
      std::memcpy(&key, &t, sizeof key);
      if (!seen_t.insert(key).second) {
        ++rep.duplicate_samples;
        continue;
      }
    }
    out.samples.push_back(s);
  }

  if (opt.drop_outliers && !out.samples.empty()) {
    std::vector<char> any(out.samples.size(), 0);
    for (int c = 0; c < kChannelCount; ++c) {
      if (!opt.outlier_channels[static_cast<size_t>(c)]) continue;
      std::vector<char> flag(out.samples.size(), 0);
      flag_outliers(out.samples, static_cast<Channel>(c), opt, flag);
      for (size_t i = 0; i < flag.size(); ++i) {
        if (flag[i]) {
          ++rep.outliers_by_channel[static_cast<size_t>(c)];
          any[i] = 1;
        }
      }
    }
    std::vector<Sample> kept;
    kept.reserve(out.samples.size());
    for (size_t i = 0; i < out.samples.size(); ++i) {
      if (any[i]) {
        ++rep.outlier_samples;
      } else {
        kept.push_back(out.samples[i]);
      }
    }
    out.samples = std::move(kept);
  }
  return out;
}

CleaningResult clean_strokes(std::span<const Stroke> strokes, const CleaningOptions& opt) {
  CleaningResult r;
  r.report.strokes_in = strokes.size();
  for (const Stroke& k : strokes) {
    Stroke c = clean_stroke_samples(k, opt, r.report);
    if (c.samples.size() < opt.min_samples) {
      ++r.report.short_strokes;
      r.report.short_stroke_samples += c.samples.size();
      r.report.dropped_strokes.emplace_back(
          k.id, "too short after cleaning: " + std::to_string(c.samples.size()) + " samples < " +
                    std::to_string(opt.min_samples));
      continue;
    }
    r.report.samples_out += c.samples.size();
    r.strokes.push_back(std::move(c));
  }
  r.report.strokes_out = r.strokes.size();
  return r;
}

std::string CleaningReport::summary() const {
  std::ostringstream o;
  auto per_channel = [&](const std::array<size_t, kChannelCount>& a) {
    bool first = true;
    for (int c = 0; c < kChannelCount; ++c) {
      if (a[static_cast<size_t>(c)] == 0) continue;
      o << (first ? " (" : ", ") << kChannelLabel[c] << ' ' << a[static_cast<size_t>(c)];
      first = false;
    }
    if (!first) o << ')';
  };
  o << "strokes: " << strokes_in << " in, " << strokes_out << " kept, " << short_strokes << " too short\n";
  o << "samples: " << samples_in << " in, " << samples_out << " kept\n";
  o << "  missing values: " << missing_samples << " samples";
  per_channel(missing_by_channel);
  o << "\n  duplicates: " << duplicate_samples << " samples\n";
  o << "  outliers: " << outlier_samples << " samples";
  per_channel(outliers_by_channel);
  o << "\n  in strokes dropped as too short: " << short_stroke_samples << " samples\n";
  return o.str();
}

}  // namespace hydrocast
