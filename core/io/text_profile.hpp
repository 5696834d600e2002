// SPDX-License-Identifier: GPL-3.0-or-later
// A device that prints one line of numbers per sample ("t,p1,p2,q,T,x" from a
// microcontroller over USB serial), described by a JSON profile like the
// Modbus register maps (docs/text-stream.md): delimiter, decimal separator,
// an optional line prefix that data lines carry, the columns in order with
// their channel, unit, scale and offset. The parser turns one line into a
// sample in SI units or says why it is not one.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "data/sample.hpp"

namespace hydrocast::io {

/// A profile that does not parse or does not make sense; what() names the field.
class TextProfileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TextColumn {
  /// t (device time), seq (sample counter), pn, pr, qs, temp, x, or skip.
  std::string channel = "skip";
  std::string unit;    ///< t: s, ms, us; pn/pr: Pa, kPa, MPa, bar, psi; qs: L/min, mL/min, m3/s;
                       ///< temp: degC; x: m, mm, um
  double scale = 1.0;  ///< value in `unit` = raw * scale + offset (raw counts to a unit, say)
  double offset = 0.0;
  double to_si = 1.0;  ///< from `unit` to SI (filled by parse_text_profile)
};

struct TextProfile {
  std::string name;
  char delimiter = ',';  ///< ' ' splits on runs of blanks
  char decimal = '.';    ///< '.' or ','
  std::string prefix;    ///< data lines start with it (others are not data); empty: every line
  int baud = 115200;
  std::vector<TextColumn> columns;

  int column_of(std::string_view channel) const;  ///< index, or -1
  bool has_time() const { return column_of("t") >= 0; }
  bool has_seq() const { return column_of("seq") >= 0; }
};

/// Reads a profile from JSON text; throws TextProfileError naming the field.
TextProfile parse_text_profile(const std::string& json);
TextProfile load_text_profile(const std::string& path);
std::string text_profile_to_json(const TextProfile& p);

/// One parsed line.
struct TextLine {
  enum class Kind { sample, ignored, malformed };
  Kind kind = Kind::ignored;
  Sample sample;  ///< kind sample: t (NaN without a time column), seq, readings (NaN if absent)
  bool has_seq = false;
  std::string reason;  ///< malformed: why ("field 3 'abc' is not a number")
};

/// Parses one line (without or with its CR/LF). Empty lines and lines without the prefix are ignored.
TextLine parse_text_line(const TextProfile& p, std::string_view line);

}  // namespace hydrocast::io
