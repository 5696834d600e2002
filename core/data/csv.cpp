// SPDX-License-Identifier: GPL-3.0-or-later
#include "data/csv.hpp"

#include "data/lvm.hpp"
#include "data/stroke_detector.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <deque>
#include <istream>
#include <iterator>
#include <limits>
#include <optional>
#include <ostream>
#include <unordered_map>

#include "data/campaign_store.hpp"
#include "numeric/text.hpp"

namespace hydrocast {

CsvError::CsvError(size_t row, std::string column, const std::string& message)
    : std::runtime_error("CSV row " + std::to_string(row) +
                         (column.empty() ? "" : ", column '" + column + "'") + ": " + message),
      row_(row),
      column_(std::move(column)) {}

namespace {

// --- units ------------------------------------------------------------------

enum class Kind { none, pressure, flow, length, temperature, time };

/// A unit suffix: SI value = file value * 10^pow10 / den.
struct UnitDef {
  std::string_view name;
  Kind kind;
  int pow10;
  uint64_t den;
};

constexpr std::array<UnitDef, 12> kUnits = {{
    {"MPa", Kind::pressure, 6, 1},
    {"bar", Kind::pressure, 5, 1},
    {"kPa", Kind::pressure, 3, 1},
    {"Pa", Kind::pressure, 0, 1},
    {"Lmin", Kind::flow, -4, 6},  // 1 L/min = 1e-3 m^3 / 60 s = 1e-4/6 m^3/s
    {"m3s", Kind::flow, 0, 1},
    {"mm", Kind::length, -3, 1},
    {"m", Kind::length, 0, 1},
    {"C", Kind::temperature, 0, 1},
    {"s", Kind::time, 0, 1},
    {"ms", Kind::time, -3, 1},
    {"us", Kind::time, -6, 1},  // µs, spelt in ASCII as every suffix
}};

const UnitDef* find_unit(std::string_view name) {
  for (const auto& u : kUnits) {
    if (u.name == name) return &u;
  }
  return nullptr;
}

std::string units_of(Kind k) {
  std::string out;
  for (const auto& u : kUnits) {
    if (u.kind != k) continue;
    if (!out.empty()) out += ", ";
    out += "_";
    out += u.name;
  }
  return out;
}

// --- exact decimals -----------------------------------------------------------

/// A decimal number neg * m * 10^e, exact when `exact` (at most 19
/// significant digits).
struct Decimal {
  bool neg = false;
  uint64_t m = 0;
  int64_t e = 0;
  bool exact = true;
};

/// Parses [+-]digits[.digits][(e|E)[+-]digits]; nullopt if not that syntax.
std::optional<Decimal> parse_decimal(std::string_view s) {
  Decimal d;
  size_t i = 0;
  const size_t n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) {
    d.neg = s[i] == '-';
    ++i;
  }
  int kept = 0;
  bool any = false;
  auto digit = [&](int v, bool frac) {
    any = true;
    if (d.m == 0 && v == 0) {
      if (frac) --d.e;
      return;
    }
    if (kept < 19) {
      d.m = d.m * 10 + static_cast<uint64_t>(v);
      ++kept;
      if (frac) --d.e;
    } else {
      if (v != 0) d.exact = false;
      if (!frac) ++d.e;
    }
  };
  while (i < n && s[i] >= '0' && s[i] <= '9') digit(s[i++] - '0', false);
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && s[i] >= '0' && s[i] <= '9') digit(s[i++] - '0', true);
  }
  if (!any) return std::nullopt;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < n && (s[i] == '+' || s[i] == '-')) {
      eneg = s[i] == '-';
      ++i;
    }
    if (i >= n || s[i] < '0' || s[i] > '9') return std::nullopt;
    int64_t x = 0;
    while (i < n && s[i] >= '0' && s[i] <= '9') {
      x = std::min<int64_t>(x * 10 + (s[i++] - '0'), 1000000);
    }
    d.e += eneg ? -x : x;
  }
  if (i != n) return std::nullopt;
  return d;
}

enum class NumStatus { ok, empty, nan, inf, bad, range };

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const char x = (a[i] >= 'A' && a[i] <= 'Z') ? static_cast<char>(a[i] - 'A' + 'a') : a[i];
    if (x != b[i]) return false;
  }
  return true;
}

/// Rounds the decimal neg * m * 10^e to the nearest double.
NumStatus decimal_to_double(bool neg, uint64_t m, int64_t e, double& out) {
  char buf[64];
  char* p = buf;
  char* const end = buf + sizeof buf;
  if (neg) *p++ = '-';
  const auto rm = std::to_chars(p, end - 1, m);
  if (rm.ec != std::errc()) return NumStatus::bad;
  p = rm.ptr;
  *p++ = 'e';
  const auto re = std::to_chars(p, end, e);
  if (re.ec != std::errc()) return NumStatus::bad;
  p = re.ptr;
  const auto r = std::from_chars(buf, p, out, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range) return NumStatus::range;
  if (r.ec != std::errc() || r.ptr != p) return NumStatus::bad;
  return NumStatus::ok;
}

/// Converts a (trimmed) cell in unit u to SI.
NumStatus cell_to_si(std::string_view cell, const UnitDef& u, double& out) {
  if (cell.empty()) return NumStatus::empty;
  {
    std::string_view body = cell;
    bool neg = false;
    if (body[0] == '+' || body[0] == '-') {
      neg = body[0] == '-';
      body.remove_prefix(1);
    }
    if (iequals(body, "nan")) {
      out = kNaN;
      return NumStatus::nan;
    }
    if (iequals(body, "inf") || iequals(body, "infinity")) {
      out = neg ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
      return NumStatus::inf;
    }
  }
  auto d = parse_decimal(cell);
  if (!d) return NumStatus::bad;
  int64_t e = d->e + u.pow10;
  uint64_t m = d->m;
  bool exact = d->exact;
  if (exact && u.den > 1) {
    for (int k = 0; k < 3 && m % u.den != 0 && m <= std::numeric_limits<uint64_t>::max() / 10; ++k) {
      m *= 10;
      --e;
    }
    if (m % u.den == 0) {
      m /= u.den;
    } else {
      exact = false;
    }
  }
  if (exact) return decimal_to_double(d->neg, m, e, out);
  // More than 19 significant digits (the rest is dropped: far below one
  // ulp), or a quotient that is not a finite decimal: round the decimal
  // times 10^pow10, then divide (two roundings, within one ulp).
  double v = 0.0;
  const NumStatus st = decimal_to_double(d->neg, d->m, d->e + u.pow10, v);
  if (st != NumStatus::ok) return st;
  out = v / static_cast<double>(u.den);
  return NumStatus::ok;
}

/// Renders neg * m * 10^q as a plain decimal (scientific for extreme q).
void render_decimal(std::string& out, bool neg, uint64_t m, int64_t q) {
  char digits[24];
  char* de = std::to_chars(digits, digits + sizeof digits, m).ptr;
  std::string_view s(digits, static_cast<size_t>(de - digits));
  if (neg) out += '-';
  if (m == 0) {
    out += '0';
    return;
  }
  const int64_t n = static_cast<int64_t>(s.size());
  if (q >= 0) {
    if (q <= 15) {
      out += s;
      out.append(static_cast<size_t>(q), '0');
      return;
    }
  } else {
    const int64_t p = n + q;  // digits before the decimal point
    if (p > 0) {
      out += s.substr(0, static_cast<size_t>(p));
      out += '.';
      out += s.substr(static_cast<size_t>(p));
      return;
    }
    if (-p <= 15) {
      out += "0.";
      out.append(static_cast<size_t>(-p), '0');
      out += s;
      return;
    }
  }
  out += s;
  out += 'e';
  char eb[24];
  out.append(eb, std::to_chars(eb, eb + sizeof eb, q).ptr);
}

void append_exact_value(std::string& out, double v, const UnitDef& u);

/// Appends the SI value v expressed in unit u, exactly (see csv.hpp).
void append_value(std::string& out, double v, const UnitDef& u) {
  if (std::isnan(v)) return;
  if (std::isinf(v)) {
    out += v < 0 ? "-inf" : "inf";
    return;
  }
  if (u.den > 1) {
    // The exact form of a factor like 6 carries all 17 digits of v (5.98
    // L/min would be written 5.98000000000000002). The value in the unit,
    // rounded to 15 significant digits (which removes the rounding of the
    // product), is used instead whenever it reads back to the same bits:
    // the common case for values that came from a decimal in that unit.
    const double scaled = v * static_cast<double>(u.den) * std::pow(10.0, -u.pow10);
    if (std::isfinite(scaled)) {
      char buf[40];
      const auto r = std::to_chars(buf, buf + sizeof buf, scaled, std::chars_format::general, 15);
      if (r.ec == std::errc()) {
        const std::string_view candidate(buf, static_cast<size_t>(r.ptr - buf));
        double back = 0.0;
        if (cell_to_si(candidate, u, back) == NumStatus::ok && std::memcmp(&back, &v, sizeof v) == 0) {
          out += candidate;
          return;
        }
      }
    }
  }
  append_exact_value(out, v, u);
}

/// The exact form: v's shortest decimal, scaled by decimal arithmetic.
void append_exact_value(std::string& out, double v, const UnitDef& u) {
  char buf[64];
  char* end = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific).ptr;
  // buf: [-]d[.ddd]e[+-]XX, the shortest representation that reads back as v.
  std::string_view s(buf, static_cast<size_t>(end - buf));
  bool neg = false;
  if (!s.empty() && s[0] == '-') {
    neg = true;
    s.remove_prefix(1);
  }
  const size_t epos = s.find('e');
  uint64_t m = 0;
  int64_t ndig = 0;
  for (size_t i = 0; i < epos; ++i) {
    if (s[i] == '.') continue;
    m = m * 10 + static_cast<uint64_t>(s[i] - '0');
    ++ndig;
  }
  int64_t x = 0;
  std::string_view es = s.substr(epos + 1);
  if (!es.empty() && es[0] == '+') es.remove_prefix(1);
  std::from_chars(es.data(), es.data() + es.size(), x);
  // v = m * 10^(x - (ndig - 1)); in unit u: v * den * 10^-pow10.
  render_decimal(out, neg, m * u.den, x - (ndig - 1) - u.pow10);
}

// --- columns ----------------------------------------------------------------

enum class Field : int {
  stroke_id,
  status,
  cond_index,
  load,
  flow,
  temp_set,
  valve8_only,
  t,
  epoch,
  seq,
  pn,
  pr,
  qs,
  T,
  x,
  pn_true,
  pr_true,
  qs_true,
  T_true,
  x_true,
  scenario,
  phase,
  count
};
constexpr size_t kFieldCount = static_cast<size_t>(Field::count);

struct FieldDef {
  std::string_view base;
  Kind kind;  // none: a column without unit
  bool required;
  std::string_view what;
};

constexpr std::array<FieldDef, kFieldCount> kFields = {{
    {"stroke_id", Kind::none, false, "stroke label"},
    {"status", Kind::none, false, "stroke status"},
    {"cond_index", Kind::none, false, "test-matrix index"},
    {"load", Kind::pressure, false, "load pressure set point"},
    {"flow", Kind::flow, false, "inlet flow set point"},
    {"temp_set", Kind::temperature, false, "oil temperature set point"},
    {"valve8_only", Kind::none, false, "speed-control valve 8 alone"},
    {"t", Kind::time, true, "device time"},
    {"epoch", Kind::none, false, "DAQ epoch"},
    {"seq", Kind::none, false, "DAQ sequence number"},
    {"pn", Kind::pressure, true, "cap-side pressure"},
    {"pr", Kind::pressure, true, "rod-side pressure"},
    {"qs", Kind::flow, false, "inlet flow"},  // a rig without a flow meter: missing_channels
    {"T", Kind::temperature, true, "oil temperature"},
    {"x", Kind::length, true, "piston displacement"},
    {"pn_true", Kind::pressure, false, "true cap-side pressure"},
    {"pr_true", Kind::pressure, false, "true rod-side pressure"},
    {"qs_true", Kind::flow, false, "true inlet flow"},
    {"T_true", Kind::temperature, false, "true oil temperature"},
    {"x_true", Kind::length, false, "true piston displacement"},
    {"scenario", Kind::none, false, "disturbance scenario"},
    {"phase", Kind::none, false, "stroke phase"},
}};

constexpr const char* kExampleUnit[] = {"", "MPa", "Lmin", "mm", "C", "s"};

std::optional<Field> field_by_base(std::string_view base) {
  for (size_t i = 0; i < kFieldCount; ++i) {
    if (kFields[i].base == base) return static_cast<Field>(i);
  }
  return std::nullopt;
}

struct Binding {
  Field field;
  const UnitDef* unit;  // null for unitless fields
};

/// Resolves a HydroCast column name; nullopt when it names no HydroCast
/// column; throws for a known quantity with a missing, unknown or unfitting
/// unit suffix.
std::optional<Binding> resolve_column(const std::string& target, size_t row, const std::string& file_name) {
  if (auto f = field_by_base(target)) {
    const FieldDef& fd = kFields[static_cast<size_t>(*f)];
    if (fd.kind == Kind::none) return Binding{*f, nullptr};
    throw CsvError(row, file_name,
                   "the " + std::string(fd.what) + " column needs a unit suffix (" + units_of(fd.kind) + ")");
  }
  const size_t us = target.rfind('_');
  if (us == std::string::npos) return std::nullopt;
  const std::string base = target.substr(0, us);
  const std::string unit = target.substr(us + 1);
  auto f = field_by_base(base);
  if (!f) return std::nullopt;
  const FieldDef& fd = kFields[static_cast<size_t>(*f)];
  if (fd.kind == Kind::none) return std::nullopt;
  const UnitDef* u = find_unit(unit);
  if (!u) {
    throw CsvError(row, file_name,
                   "unknown unit suffix '_" + unit + "' for the " + std::string(fd.what) + " (use " +
                       units_of(fd.kind) + ")");
  }
  if (u->kind != fd.kind) {
    throw CsvError(
        row, file_name,
        "unit '_" + unit + "' does not fit the " + std::string(fd.what) + " (use " + units_of(fd.kind) + ")");
  }
  return Binding{*f, u};
}

// --- records ----------------------------------------------------------------

/// RFC 4180 records: cells separated by the delimiter, "quoted" cells with
/// "" for a quote, LF or CRLF line ends; blank lines are skipped.
class RecordReader {
 public:
  RecordReader(std::string_view text, char delim, size_t first_line = 1)
      : text_(text), delim_(delim), line_(first_line), start_line_(first_line) {}
  size_t pos() const { return pos_; }

  /// Next non-blank record; false at the end. line() is its first line.
  bool next(std::vector<std::string_view>& cells) {
    while (pos_ < text_.size()) {
      read_record(cells);
      if (cells.size() == 1 && trim_blanks(cells[0]).empty() && !quoted_) continue;
      return true;
    }
    return false;
  }
  size_t line() const { return start_line_; }

 private:
  void read_record(std::vector<std::string_view>& cells) {
    cells.clear();
    scratch_.clear();
    quoted_ = false;
    start_line_ = line_;
    const size_t n = text_.size();
    while (true) {
      size_t p = pos_;
      while (p < n && (text_[p] == ' ' || text_[p] == '\t')) ++p;
      if (p < n && text_[p] == '"') {
        quoted_ = true;
        pos_ = p + 1;
        std::string buf;
        while (true) {
          if (pos_ >= n) throw CsvError(start_line_, "", "a quoted cell is not closed");
          const char c = text_[pos_];
          if (c == '"') {
            if (pos_ + 1 < n && text_[pos_ + 1] == '"') {
              buf += '"';
              pos_ += 2;
              continue;
            }
            ++pos_;
            break;
          }
          if (c == '\n') ++line_;
          buf += c;
          ++pos_;
        }
        while (pos_ < n && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\r')) ++pos_;
        if (pos_ < n && text_[pos_] != delim_ && text_[pos_] != '\n') {
          throw CsvError(line_, "", "text after the closing quote of a cell");
        }
        scratch_.push_back(std::move(buf));
        cells.emplace_back(scratch_.back());
      } else {
        const size_t start = pos_;
        while (pos_ < n && text_[pos_] != delim_ && text_[pos_] != '\n') ++pos_;
        cells.push_back(text_.substr(start, pos_ - start));
      }
      if (pos_ >= n) return;
      if (text_[pos_] == delim_) {
        ++pos_;
        if (pos_ >= n) {
          cells.emplace_back();
          return;
        }
        continue;
      }
      // newline
      ++pos_;
      ++line_;
      return;
    }
  }

  std::string_view text_;
  char delim_;
  size_t pos_ = 0;
  size_t line_;
  size_t start_line_;
  bool quoted_ = false;
  std::deque<std::string> scratch_;
};

std::optional<int64_t> parse_int(std::string_view s, int64_t lo, int64_t hi) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  int64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || v < lo || v > hi) return std::nullopt;
  return v;
}

bool same_value(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

/// Days from 1970-01-01 to the proleptic Gregorian date y-m-d.
int64_t days_from_civil(int64_t y, int64_t m, int64_t d) {
  y -= m <= 2;
  const int64_t era = (y >= 0 ? y : y - 399) / 400;
  const int64_t yoe = y - era * 400;
  const int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

/// The detected strokes of a record read as one (ImportOptions::detect_strokes).
void cut_into_strokes(ParsedCsv& out, size_t header_row, const std::string& x_column) {
  if (out.strokes.empty()) return;  // no data rows
  Stroke all = std::move(out.strokes.front());
  out.strokes.clear();
  StrokeDetector det;
  Stroke* cur = nullptr;
  int64_t next_id = 1;
  for (const Sample& s : all.samples) {
    const StrokeDetector::Step step = det.feed(s);
    if (step == StrokeDetector::Step::started) {
      Stroke k;
      k.id = next_id++;
      k.condition = all.condition;
      k.status = all.status;
      k.scenario = all.scenario;
      k.t_start = s.t;
      out.strokes.push_back(std::move(k));
      cur = &out.strokes.back();
    }
    if (cur) {
      cur->samples.push_back(s);
    } else {
      out.unassigned.push_back(s);
    }
    if (step == StrokeDetector::Step::finished) cur = nullptr;
  }
  if (cur) {
    cur->status = StrokeStatus::aborted;
    cur->reason = "the file ends during the stroke";
  }
  if (out.strokes.empty())
    throw CsvError(
        header_row, x_column,
        "no stroke found: the displacement never rises by 0.2 mm at more than 0.5 mm/s after 0.2 s "
        "at rest (strokes are detected as data/stroke_detector.hpp describes)");
}

}  // namespace

std::optional<std::pair<int64_t, double>> parse_iso_datetime(std::string_view s) {
  auto digits = [&](size_t at, size_t n, int64_t& v) {
    if (at + n > s.size()) return false;
    v = 0;
    for (size_t i = at; i < at + n; ++i) {
      if (s[i] < '0' || s[i] > '9') return false;
      v = v * 10 + (s[i] - '0');
    }
    return true;
  };
  int64_t y, mo, d, h, mi, se;
  if (!digits(0, 4, y) || s.size() < 19 || s[4] != '-' || !digits(5, 2, mo) || s[7] != '-' ||
      !digits(8, 2, d) || (s[10] != 'T' && s[10] != ' ') || !digits(11, 2, h) || s[13] != ':' ||
      !digits(14, 2, mi) || s[16] != ':' || !digits(17, 2, se))
    return std::nullopt;
  if (mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 || mi > 59 || se > 60) return std::nullopt;
  size_t at = 19;
  double frac = 0.0;
  if (at < s.size() && (s[at] == '.' || s[at] == ',')) {
    double scale = 0.1;
    size_t k = at + 1;
    for (; k < s.size() && s[k] >= '0' && s[k] <= '9'; ++k, scale *= 0.1) frac += (s[k] - '0') * scale;
    if (k == at + 1) return std::nullopt;
    at = k;
  }
  int64_t zone_s = 0;
  if (at < s.size() && s[at] == 'Z') {
    ++at;
  } else if (at < s.size() && (s[at] == '+' || s[at] == '-')) {
    int64_t zh = 0, zm = 0;
    if (!digits(at + 1, 2, zh)) return std::nullopt;
    size_t k = at + 3;
    if (k < s.size() && s[k] == ':') ++k;
    if (k < s.size() && !digits(k, 2, zm)) return std::nullopt;
    if (k < s.size()) k += 2;
    zone_s = (s[at] == '+' ? 1 : -1) * (zh * 3600 + zm * 60);
    at = k;
  }
  if (at != s.size()) return std::nullopt;
  return std::pair{days_from_civil(y, mo, d) * 86400 + h * 3600 + mi * 60 + se - zone_s, frac};
}

// --- parsing ------------------------------------------------------------------

ParsedCsv parse_campaign_csv(std::string_view text, const ImportOptions& given) {
  ImportOptions opt = given;
  // a LabVIEW measurement file says itself how it is to be read (data/lvm.hpp)
  LvmLayout lvm;
  const bool from_lvm = is_lvm(text);
  if (from_lvm) {
    lvm = lvm_layout(text);
    opt.delimiter = lvm.delimiter;
    opt.decimal_comma = lvm.decimal_comma;
    opt.header_line = lvm.header_line;
    if (!lvm.x_column && !(opt.rate > 0.0)) {
      if (!(lvm.delta_x > 0.0))
        throw CsvError(lvm.header_line, "Delta_X",
                       "no x column and no positive Delta_X: the sample times are unknown");
      opt.rate = 1.0 / lvm.delta_x;
    }
  }
  std::size_t next_skip = 0;  // the next of lvm.skipped
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
      static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF) {
    text.remove_prefix(3);
  }
  if (opt.delimiter == '"' || opt.delimiter == '\n' || opt.delimiter == '\r') {
    throw CsvError(1, "", "invalid delimiter");
  }
  if (opt.decimal_comma && opt.delimiter == ',')
    throw CsvError(1, "", "a decimal comma needs another delimiter (';' or a tab)");
  if (!(opt.rate >= 0.0) || !std::isfinite(opt.rate))
    throw CsvError(1, "", "the sample rate must be positive");
  if (opt.header_line < 1) throw CsvError(1, "", "the header line is counted from 1");
  // the lines before the header (an instrument's preamble) are skipped as they are
  const size_t total_size = text.size();
  size_t skipped = 0;
  for (size_t line = 1; line < opt.header_line; ++line) {
    const size_t nl = text.find('\n', skipped);
    if (nl == std::string_view::npos)
      throw CsvError(line, "",
                     "the header is to be on line " + std::to_string(opt.header_line) +
                         ", but the file has " + std::to_string(line) + " lines");
    skipped = nl + 1;
  }
  RecordReader reader(text.substr(skipped), opt.delimiter, opt.header_line);
  std::vector<std::string_view> cells;
  if (!reader.next(cells)) throw CsvError(opt.header_line, "", "the file is empty: a header row is required");
  const size_t header_row = reader.line();

  ParsedCsv out;
  const size_t ncols = cells.size();
  std::vector<std::string> names(ncols);
  for (size_t j = 0; j < ncols; ++j) names[j] = std::string(trim_blanks(cells[j]));

  for (const auto& [from, to] : opt.column_map) {
    if (std::find(names.begin(), names.end(), from) == names.end()) {
      throw CsvError(header_row, from,
                     "the column map names a column the header does not have (mapped to '" + to + "')");
    }
  }

  std::array<int, kFieldCount> col{};
  col.fill(-1);
  std::array<const UnitDef*, kFieldCount> unit{};
  for (size_t j = 0; j < ncols; ++j) {
    if (std::find(opt.skip_columns.begin(), opt.skip_columns.end(), names[j]) != opt.skip_columns.end()) {
      out.ignored_columns.push_back(names[j]);
      continue;
    }
    const auto m = opt.column_map.find(names[j]);
    const bool mapped = m != opt.column_map.end();
    const std::string& target = mapped ? m->second : names[j];
    const auto b = resolve_column(target, header_row, names[j]);
    if (!b) {
      if (mapped)
        throw CsvError(header_row, names[j],
                       "the column map target '" + target + "' is not a HydroCast column");
      out.ignored_columns.push_back(names[j]);
      continue;
    }
    const auto f = static_cast<size_t>(b->field);
    if (col[f] >= 0) {
      throw CsvError(header_row, names[j],
                     "a second column for the " + std::string(kFields[f].what) + " (first: '" +
                         names[static_cast<size_t>(col[f])] + "')");
    }
    col[f] = static_cast<int>(j);
    unit[f] = b->unit;
  }
  const bool time_from_rate = opt.rate > 0.0;
  if (time_from_rate && opt.iso_time)
    throw CsvError(header_row, "", "date-times in a time column and a sample rate: give one of them");
  if (opt.detect_strokes && col[static_cast<size_t>(Field::stroke_id)] >= 0)
    throw CsvError(header_row, names[static_cast<size_t>(col[static_cast<size_t>(Field::stroke_id)])],
                   "strokes from a stroke_id column and detected: give one of them");
  for (const auto& [v, what] : {std::pair{opt.set_load_pa, "load"}, std::pair{opt.set_flow_m3s, "flow"},
                                std::pair{opt.set_temp_c, "temperature"}})
    if (std::isinf(v))
      throw CsvError(header_row, "", std::string("the ") + what + " set point is not finite");
  // ISO date-times: seconds and their fraction apart, relative to the first row's (no rounding at 1e9 s)
  std::optional<std::pair<int64_t, double>> iso_first;
  if (time_from_rate && col[static_cast<size_t>(Field::t)] >= 0)
    throw CsvError(header_row, names[static_cast<size_t>(col[static_cast<size_t>(Field::t)])],
                   "a time column and a sample rate: give one of them");
  // scale and offset by file column
  std::vector<std::pair<double, double>> col_scale(ncols, {1.0, 0.0});
  for (const auto& [c, go] : opt.scale) {
    const auto it = std::find(names.begin(), names.end(), c);
    if (it == names.end()) throw CsvError(header_row, c, "a scale for a column the header does not have");
    if (!std::isfinite(go.first) || !std::isfinite(go.second) || go.first == 0.0)
      throw CsvError(header_row, c, "the scale needs a finite, non-zero gain and a finite offset");
    col_scale[static_cast<size_t>(it - names.begin())] = go;
  }
  if (col[static_cast<size_t>(Field::qs)] < 0) out.missing_channels.push_back("qs");
  for (size_t f = 0; f < kFieldCount; ++f) {
    if (time_from_rate && f == static_cast<size_t>(Field::t)) continue;
    if (kFields[f].required && col[f] < 0) {
      const FieldDef& fd = kFields[f];
      throw CsvError(header_row, std::string(fd.base),
                     "missing required column for the " + std::string(fd.what) + " (e.g. " +
                         std::string(fd.base) + "_" + kExampleUnit[static_cast<int>(fd.kind)] + ")");
    }
  }

  struct StrokeState {
    size_t index;
    double last_t;
  };
  std::unordered_map<int64_t, StrokeState> strokes;
  const bool has_label = col[static_cast<size_t>(Field::stroke_id)] >= 0;

  while (reader.next(cells)) {
    const size_t row = reader.line();
    if (from_lvm) {
      while (next_skip < lvm.skipped.size() && lvm.skipped[next_skip].second < row) ++next_skip;
      if (next_skip < lvm.skipped.size() && lvm.skipped[next_skip].first <= row)
        continue;                                                                 // a segment header
      if (lvm.comment_column && cells.size() + 1 == ncols) cells.emplace_back();  // no comment on this row
    }
    if (cells.size() != ncols) {
      if (cells.size() < ncols) {
        throw CsvError(row, names[cells.size()],
                       std::to_string(cells.size()) + " cells where the header has " + std::to_string(ncols) +
                           " (this column and those after it are missing)");
      }
      throw CsvError(row, names[ncols - 1],
                     std::to_string(cells.size()) + " cells where the header has " + std::to_string(ncols) +
                         " (extra cells after this last column)");
    }
    ++out.rows;
    if (opt.progress && out.rows % 4096 == 0 &&
        !opt.progress(static_cast<double>(skipped + reader.pos()) / static_cast<double>(total_size)))
      throw CsvCancelled();
    auto cell = [&](Field f) -> std::string_view {
      const int c = col[static_cast<size_t>(f)];
      return c < 0 ? std::string_view() : trim_blanks(cells[static_cast<size_t>(c)]);
    };
    auto name = [&](Field f) -> const std::string& {
      return names[static_cast<size_t>(col[static_cast<size_t>(f)])];
    };
    // A quantity with a unit; `measured` rejects NaN (unless allowed) and inf.
    std::string comma_cell;
    auto quantity = [&](Field f, bool measured, bool required) -> double {
      const size_t fi = static_cast<size_t>(f);
      if (col[fi] < 0) return kNaN;
      double v = kNaN;
      std::string_view s = cell(f);
      if (opt.decimal_comma && s.find(',') != std::string_view::npos) {
        if (s.find('.') != std::string_view::npos || std::count(s.begin(), s.end(), ',') > 1)
          throw CsvError(row, name(f), "not a number with a decimal comma: '" + std::string(s) + "'");
        comma_cell.assign(s);
        std::replace(comma_cell.begin(), comma_cell.end(), ',', '.');
        s = comma_cell;
      }
      switch (cell_to_si(s, *unit[fi], v)) {
        case NumStatus::ok: {
          const auto& [gain, offset] = col_scale[static_cast<size_t>(col[fi])];
          if (gain != 1.0 || offset != 0.0) {
            const double unit_si = std::pow(10.0, unit[fi]->pow10) / unit[fi]->den;
            v = v * gain + offset * unit_si;
          }
          return v;
        }
        case NumStatus::empty:
        case NumStatus::nan:
          if (required) throw CsvError(row, name(f), "the " + std::string(kFields[fi].what) + " is required");
          if (measured && !opt.allow_missing) {
            throw CsvError(row, name(f),
                           std::string(s.empty() ? "an empty cell" : "NaN") + " in a measured channel (the " +
                               std::string(kFields[fi].what) + ")");
          }
          return kNaN;
        case NumStatus::inf:
          throw CsvError(row, name(f), "an infinite value '" + std::string(s) + "'");
        case NumStatus::range:
          throw CsvError(row, name(f), "the number '" + std::string(s) + "' is out of range");
        case NumStatus::bad:
          break;
      }
      throw CsvError(row, name(f), "not a number: '" + std::string(s) + "'");
    };
    auto integer = [&](Field f, int64_t lo, int64_t hi, int64_t def) -> int64_t {
      if (col[static_cast<size_t>(f)] < 0) return def;
      const std::string_view s = cell(f);
      if (s.empty()) return def;
      const auto v = parse_int(s, lo, hi);
      if (!v) {
        throw CsvError(row, name(f),
                       "not an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]: '" +
                           std::string(s) + "'");
      }
      return *v;
    };

    Sample smp;
    if (time_from_rate) {
      smp.t = static_cast<double>(out.rows - 1) / opt.rate;
    } else if (opt.iso_time) {
      const std::string_view s = cell(Field::t);
      const auto when = parse_iso_datetime(s);
      if (!when)
        throw CsvError(row, name(Field::t),
                       "not a date-time (YYYY-MM-DDThh:mm:ss[.fff][Z|+hh:mm]): '" + std::string(s) + "'");
      if (!iso_first) iso_first = when;
      smp.t = static_cast<double>(when->first - iso_first->first) + (when->second - iso_first->second);
    } else {
      smp.t = quantity(Field::t, false, true);
    }
    smp.epoch = static_cast<uint32_t>(integer(Field::epoch, 0, 0xFFFFFFFFLL, 0));
    smp.seq = static_cast<uint32_t>(integer(Field::seq, 0, 0xFFFFFFFFLL, 0));
    smp.measured.pn = quantity(Field::pn, true, false);
    smp.measured.pr = quantity(Field::pr, true, false);
    smp.measured.qs = quantity(Field::qs, true, false);
    smp.measured.temp = quantity(Field::T, true, false);
    smp.measured.x = quantity(Field::x, true, false);
    smp.truth.pn = quantity(Field::pn_true, false, false);
    smp.truth.pr = quantity(Field::pr_true, false, false);
    smp.truth.qs = quantity(Field::qs_true, false, false);
    smp.truth.temp = quantity(Field::T_true, false, false);
    smp.truth.x = quantity(Field::x_true, false, false);
    if (col[static_cast<size_t>(Field::phase)] >= 0) {
      try {
        smp.phase = phase_from_string(cell(Field::phase));
      } catch (const std::invalid_argument&) {
        throw CsvError(row, name(Field::phase),
                       "unknown phase '" + std::string(cell(Field::phase)) +
                           "' (startup, steady, disturbed, stopping, unknown or empty)");
      }
    }

    std::optional<int64_t> label = 0;
    if (has_label) {
      if (cell(Field::stroke_id).empty()) {
        label.reset();
      } else {
        label = integer(Field::stroke_id, std::numeric_limits<int64_t>::min(),
                        std::numeric_limits<int64_t>::max(), 0);
      }
    }
    if (!label) {
      out.unassigned.push_back(smp);
      continue;
    }

    Condition cond;
    cond.index = static_cast<int>(integer(Field::cond_index, -1, std::numeric_limits<int32_t>::max(), -1));
    cond.load_pa = quantity(Field::load, false, false);
    cond.flow_m3s = quantity(Field::flow, false, false);
    cond.temp_c = quantity(Field::temp_set, false, false);
    // no column for a set point: the one given with the import, if any
    if (col[static_cast<size_t>(Field::load)] < 0) cond.load_pa = opt.set_load_pa;
    if (col[static_cast<size_t>(Field::flow)] < 0) cond.flow_m3s = opt.set_flow_m3s;
    if (col[static_cast<size_t>(Field::temp_set)] < 0) cond.temp_c = opt.set_temp_c;
    const std::string scenario(cell(Field::scenario));
    if (col[static_cast<size_t>(Field::valve8_only)] >= 0) {
      const std::string_view s = cell(Field::valve8_only);
      if (s.empty() || s == "0" || iequals(s, "false")) {
        cond.valve8_only = false;
      } else if (s == "1" || iequals(s, "true")) {
        cond.valve8_only = true;
      } else {
        throw CsvError(row, name(Field::valve8_only),
                       "expected 0, 1, true or false, got '" + std::string(s) + "'");
      }
    }
    StrokeStatus status = opt.default_status;
    if (col[static_cast<size_t>(Field::status)] >= 0 && !cell(Field::status).empty()) {
      try {
        status = stroke_status_from_string(cell(Field::status));
      } catch (const std::invalid_argument&) {
        throw CsvError(row, name(Field::status),
                       "unknown stroke status '" + std::string(cell(Field::status)) +
                           "' (recording, complete, aborted or rejected)");
      }
    }

    auto it = strokes.find(*label);
    if (it == strokes.end()) {
      Stroke k;
      k.id = *label;
      k.condition = cond;
      k.status = status;
      k.t_start = smp.t;
      k.scenario = scenario;
      out.strokes.push_back(std::move(k));
      it = strokes.emplace(*label, StrokeState{out.strokes.size() - 1, smp.t}).first;
    } else {
      Stroke& k = out.strokes[it->second.index];
      const std::string where = " within stroke " + std::to_string(*label);
      auto differs = [&](Field f) {
        throw CsvError(row, name(f),
                       "the " + std::string(kFields[static_cast<size_t>(f)].what) + " changes" + where);
      };
      if (cond.index != k.condition.index) differs(Field::cond_index);
      if (!same_value(cond.load_pa, k.condition.load_pa)) differs(Field::load);
      if (!same_value(cond.flow_m3s, k.condition.flow_m3s)) differs(Field::flow);
      if (!same_value(cond.temp_c, k.condition.temp_c)) differs(Field::temp_set);
      if (cond.valve8_only != k.condition.valve8_only) differs(Field::valve8_only);
      if (status != k.status) differs(Field::status);
      if (scenario != k.scenario) differs(Field::scenario);
      if (smp.t < it->second.last_t) {
        auto shortest = [](double v) {
          char b[32];
          return std::string(b, std::to_chars(b, b + sizeof b, v).ptr);
        };
        throw CsvError(row, name(Field::t),
                       "time goes backwards" + where + ": " + shortest(smp.t) + " s after " +
                           shortest(it->second.last_t) + " s");
      }
      it->second.last_t = smp.t;
    }
    out.strokes[it->second.index].samples.push_back(smp);
  }
  if (opt.detect_strokes)
    cut_into_strokes(out, header_row, names[static_cast<size_t>(col[static_cast<size_t>(Field::x)])]);
  return out;
}

// --- import -------------------------------------------------------------------

ImportReport store_parsed_csv(const ParsedCsv& parsed, CampaignStore& store) {
  ImportReport rep;
  rep.rows = parsed.rows;
  rep.ignored_columns = parsed.ignored_columns;
  rep.missing_channels = parsed.missing_channels;
  CampaignStore::Transaction tx(store);
  for (const Stroke& k : parsed.strokes) {
    const int64_t id = store.begin_stroke(k.condition, k.t_start, k.scenario);
    store.append_samples(id, k.samples);
    store.finish_stroke(id, k.status, k.reason);
    rep.stroke_ids.push_back(id);
  }
  store.append_samples(std::nullopt, parsed.unassigned);
  tx.commit();
  rep.strokes = parsed.strokes.size();
  rep.unassigned_samples = parsed.unassigned.size();
  return rep;
}

ImportReport import_csv(std::istream& in, CampaignStore& store, const ImportOptions& options) {
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("cannot read the CSV input");
  const ParsedCsv parsed = parse_campaign_csv(text, options);
  return store_parsed_csv(parsed, store);
}

// --- export -------------------------------------------------------------------

namespace {

const UnitDef& unit_ref(std::string_view name) { return *find_unit(name); }

void append_int(std::string& out, int64_t v) {
  char b[24];
  out.append(b, std::to_chars(b, b + sizeof b, v).ptr);
}

void append_row(std::string& out, const Stroke* k, const Sample& s) {
  static const UnitDef& mpa = unit_ref("MPa");
  static const UnitDef& lmin = unit_ref("Lmin");
  static const UnitDef& mm = unit_ref("mm");
  static const UnitDef& c = unit_ref("C");
  static const UnitDef& sec = unit_ref("s");
  if (k) {
    append_int(out, k->id);
    out += ',';
    out += to_string(k->status);
    out += ',';
    append_int(out, k->condition.index);
    out += ',';
    append_value(out, k->condition.load_pa, mpa);
    out += ',';
    append_value(out, k->condition.flow_m3s, lmin);
    out += ',';
    append_value(out, k->condition.temp_c, c);
    out += ',';
    out += k->condition.valve8_only ? '1' : '0';
    out += ',';
  } else {
    out += ",,,,,,,";
  }
  append_value(out, s.t, sec);
  out += ',';
  append_int(out, s.epoch);
  out += ',';
  append_int(out, s.seq);
  const Reading* rs[2] = {&s.measured, &s.truth};
  for (const Reading* r : rs) {
    out += ',';
    append_value(out, r->pn, mpa);
    out += ',';
    append_value(out, r->pr, mpa);
    out += ',';
    append_value(out, r->qs, lmin);
    out += ',';
    append_value(out, r->temp, c);
    out += ',';
    append_value(out, r->x, mm);
  }
  out += ',';
  if (k) out += k->scenario;
  out += ',';
  if (s.phase != Phase::unknown) out += to_string(s.phase);
  out += '\n';
}

}  // namespace

std::string campaign_csv_header() {
  return "stroke_id,status,cond_index,load_MPa,flow_Lmin,temp_set_C,valve8_only,t_s,epoch,seq,"
         "pn_MPa,pr_MPa,qs_Lmin,T_C,x_mm,pn_true_MPa,pr_true_MPa,qs_true_Lmin,T_true_C,x_true_mm,scenario,"
         "phase";
}

void write_stroke_csv_rows(const Stroke& stroke, std::ostream& out) {
  std::string buf;
  buf.reserve(stroke.samples.size() * 220);
  for (const Sample& s : stroke.samples) append_row(buf, &stroke, s);
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

size_t export_csv(const CampaignStore& store, std::ostream& out) {
  out << campaign_csv_header() << '\n';
  size_t rows = 0;
  store.for_each_stroke(
      [&](const Stroke& k) {
        write_stroke_csv_rows(k, out);
        rows += k.samples.size();
      },
      true);
  const std::vector<Sample> loose = store.unassigned_samples();
  std::string buf;
  for (const Sample& s : loose) {
    append_row(buf, nullptr, s);
    if (buf.size() > (1u << 20)) {
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  rows += loose.size();
  if (!out) throw std::runtime_error("cannot write the CSV output");
  return rows;
}

std::string format_csv_value(double si_value, std::string_view unit) {
  const UnitDef* u = find_unit(unit);
  if (!u) throw std::invalid_argument("unknown CSV unit '" + std::string(unit) + "'");
  std::string out;
  append_value(out, si_value, *u);
  return out;
}

double parse_csv_value(std::string_view cell, std::string_view unit) {
  const UnitDef* u = find_unit(unit);
  if (!u) throw std::invalid_argument("unknown CSV unit '" + std::string(unit) + "'");
  double v = kNaN;
  switch (cell_to_si(trim_blanks(cell), *u, v)) {
    case NumStatus::ok:
    case NumStatus::nan:
    case NumStatus::inf:
      return v;
    case NumStatus::empty:
      return kNaN;
    case NumStatus::range:
      throw std::invalid_argument("number out of range: '" + std::string(cell) + "'");
    case NumStatus::bad:
      break;
  }
  throw std::invalid_argument("not a number: '" + std::string(cell) + "'");
}

ImportOptions parse_import_profile(std::string_view text) {
  using nlohmann::json;
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // a syntax error, or a number out of range
    throw CsvError(0, "", std::string("the import profile is not valid JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("format", std::string()) != "hydrocast-import-profile")
    throw CsvError(0, "format", "an import profile needs \"format\": \"hydrocast-import-profile\"");
  ImportOptions o;
  auto bad = [](const std::string& key, const std::string& why) {
    return CsvError(0, key, "import profile: " + why);
  };
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const json& v = it.value();
    if (k == "format" || k == "name") continue;
    if (k == "header" || k == "skip") {  // header: the file columns the profile was made for
      if (!v.is_array()) throw bad(k, "expected a list of the file's column names");
      for (const json& c : v)
        if (!c.is_string()) throw bad(k, "expected a list of the file's column names");
      if (k == "skip") o.skip_columns = v.get<std::vector<std::string>>();
      continue;
    }
    if (k == "delimiter") {
      if (!v.is_string()) throw bad(k, "expected a one-character string (\"\\t\" for a tab)");
      const std::string d = v.get<std::string>();
      if (d.size() != 1) throw bad(k, "expected one character");
      o.delimiter = d[0];
    } else if (k == "decimal_comma" || k == "allow_missing" || k == "iso_time" || k == "detect_strokes") {
      if (!v.is_boolean()) throw bad(k, "expected true or false");
      (k == "decimal_comma"   ? o.decimal_comma
       : k == "allow_missing" ? o.allow_missing
       : k == "iso_time"      ? o.iso_time
                              : o.detect_strokes) = v.get<bool>();
    } else if (k == "header_line") {
      if (!v.is_number_integer() || v.get<int64_t>() < 1) throw bad(k, "expected a line number from 1");
      o.header_line = v.get<size_t>();
    } else if (k == "set_points") {
      if (!v.is_object()) throw bad(k, "expected {\"load_MPa\", \"flow_Lmin\", \"temp_C\"}");
      for (auto c = v.begin(); c != v.end(); ++c) {
        if (!c.value().is_number()) throw bad(k + "." + c.key(), "expected a number");
        const double x = c.value().get<double>();
        if (c.key() == "load_MPa")
          o.set_load_pa = x * 1e6;
        else if (c.key() == "flow_Lmin")
          o.set_flow_m3s = x / 6e4;
        else if (c.key() == "temp_C")
          o.set_temp_c = x;
        else
          throw bad(k + "." + c.key(), "unknown set point (load_MPa, flow_Lmin, temp_C)");
      }
    } else if (k == "rate_Hz") {
      if (!v.is_number() || !(v.get<double>() > 0.0)) throw bad(k, "expected a positive number");
      o.rate = v.get<double>();
    } else if (k == "columns") {
      if (!v.is_object()) throw bad(k, "expected an object of file column -> HydroCast column");
      for (auto c = v.begin(); c != v.end(); ++c) {
        if (!c.value().is_string()) throw bad(k + "." + c.key(), "expected a HydroCast column name");
        o.column_map[c.key()] = c.value().get<std::string>();
      }
    } else if (k == "scale") {
      if (!v.is_object()) throw bad(k, "expected an object of file column -> [gain, offset]");
      for (auto c = v.begin(); c != v.end(); ++c) {
        const json& g = c.value();
        if (!g.is_array() || g.size() != 2 || !g[0].is_number() || !g[1].is_number())
          throw bad(k + "." + c.key(), "expected [gain, offset]");
        o.scale[c.key()] = {g[0].get<double>(), g[1].get<double>()};
      }
    } else {
      throw bad(k,
                "unknown key (name, header, delimiter, decimal_comma, header_line, rate_Hz, iso_time, "
                "detect_strokes, set_points, columns, skip, scale, allow_missing)");
    }
  }
  return o;
}

std::string import_profile_to_json(const ImportOptions& o) {
  using nlohmann::json;
  json j = {{"format", "hydrocast-import-profile"},
            {"delimiter", std::string(1, o.delimiter)},
            {"decimal_comma", o.decimal_comma},
            {"allow_missing", o.allow_missing},
            {"columns", o.column_map}};
  if (o.rate > 0.0) j["rate_Hz"] = o.rate;
  if (o.header_line != 1) j["header_line"] = o.header_line;
  if (!o.skip_columns.empty()) j["skip"] = o.skip_columns;
  if (o.iso_time) j["iso_time"] = true;
  if (o.detect_strokes) j["detect_strokes"] = true;
  json sp = json::object();
  if (std::isfinite(o.set_load_pa)) sp["load_MPa"] = o.set_load_pa * 1e-6;
  if (std::isfinite(o.set_flow_m3s)) sp["flow_Lmin"] = o.set_flow_m3s * 6e4;
  if (std::isfinite(o.set_temp_c)) sp["temp_C"] = o.set_temp_c;
  if (!sp.empty()) j["set_points"] = sp;
  json sc = json::object();
  for (const auto& [c, go] : o.scale) sc[c] = {go.first, go.second};
  j["scale"] = sc;
  return j.dump(2) + "\n";
}

}  // namespace hydrocast
