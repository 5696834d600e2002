// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the text-stream profile parser and line parser
// (core/io/text_profile.hpp, Qt-free). The input is tried as a profile (it
// parses and survives a JSON round trip, or is refused with TextProfileError)
// and each of its lines as a data line under three profiles (a
// microcontroller's CSV, a German logger with a decimal comma and a prefix,
// whitespace-separated raw counts). A line is a sample, ignored or malformed
// with a reason; a sample's readings are finite or NaN (missing); anything else
// is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "io/text_profile.hpp"

namespace {
using namespace hydrocast;
using namespace hydrocast::io;

const TextProfile& profile(int k) {
  static const TextProfile p[3] = {
      parse_text_profile(R"({"format": "hydrocast-text-profile", "columns": [{"channel": "t", "unit": "ms"},
        {"channel": "pn", "unit": "MPa"}, {"channel": "pr", "unit": "MPa"}, {"channel": "qs", "unit": "L/min"},
        {"channel": "temp", "unit": "degC"}, {"channel": "x", "unit": "mm"}]})"),
      parse_text_profile(R"({"format": "hydrocast-text-profile", "delimiter": ";", "decimal": ",",
        "prefix": "D;", "columns": ["seq", {"channel": "pn", "unit": "bar"}, {"channel": "x", "unit": "um"}, "skip"]})"),
      parse_text_profile(R"({"format": "hydrocast-text-profile", "delimiter": " ", "columns": [
        {"channel": "pn", "unit": "MPa", "scale": 0.0076313, "offset": -6.25}, {"channel": "x", "unit": "m"}]})")};
  return p[k];
}

void check(const TextLine& l) {
  if (l.kind == TextLine::Kind::malformed && l.reason.empty()) std::abort();
  if (l.kind != TextLine::Kind::sample) return;
  const Reading& r = l.sample.measured;
  for (double v : {r.pn, r.pr, r.qs, r.temp, r.x})
    if (std::isinf(v)) std::abort();
  if (std::isinf(l.sample.t)) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const TextProfile p = parse_text_profile(std::string(text));
    const std::string again = text_profile_to_json(p);
    if (text_profile_to_json(parse_text_profile(again)) != again) std::abort();
  } catch (const TextProfileError&) {
  }
  std::size_t b = 0;
  for (std::size_t i = 0; i <= text.size(); ++i)
    if (i == text.size() || text[i] == '\n') {
      const std::string_view line = text.substr(b, i - b);
      for (int k = 0; k < 3; ++k) check(parse_text_line(profile(k), line));
      b = i + 1;
    }
  return 0;
}
