// SPDX-License-Identifier: GPL-3.0-or-later
#include "presenters/matrix_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "numeric/text.hpp"

namespace hydrocast::ui {

namespace {
std::optional<double> number(std::string_view s) {
  s = trim_blanks(s);
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}
}  // namespace

std::optional<std::vector<double>> parse_axis(std::string_view text, std::string* error) {
  std::vector<double> out;
  auto fail = [&](const std::string& why) -> std::optional<std::vector<double>> {
    if (error) *error = why;
    return std::nullopt;
  };
  while (!trim_blanks(text).empty()) {
    const size_t comma = text.find(',');
    const std::string_view item = trim_blanks(text.substr(0, comma));
    text = comma == std::string_view::npos ? std::string_view{} : text.substr(comma + 1);
    const size_t c1 = item.find(':');
    if (c1 == std::string_view::npos) {
      const auto v = number(item);
      if (!v) return fail("not a number: '" + std::string(item) + "'");
      out.push_back(*v);
      continue;
    }
    const size_t c2 = item.find(':', c1 + 1);
    if (c2 == std::string_view::npos) return fail("a range is start:step:end: '" + std::string(item) + "'");
    const auto a = number(item.substr(0, c1)), st = number(item.substr(c1 + 1, c2 - c1 - 1)),
               b = number(item.substr(c2 + 1));
    if (!a || !st || !b) return fail("not a range: '" + std::string(item) + "'");
    if (*st == 0.0 || (*b - *a) / *st < -1e-9)
      return fail("the step does not lead from start to end: '" + std::string(item) + "'");
    const long n = std::lround(std::floor((*b - *a) / *st + 1e-9));
    if (n > 10000) return fail("range too long: '" + std::string(item) + "'");
    for (long i = 0; i <= n; ++i) out.push_back(*a + static_cast<double>(i) * *st);
  }
  if (out.empty()) return fail("no values");
  return out;
}

std::string format_axis(const std::vector<double>& v) {
  std::string out;
  size_t i = 0;
  while (i < v.size()) {
    size_t j = i + 1;
    if (i + 2 < v.size()) {
      const double step = v[i + 1] - v[i];
      while (j + 1 < v.size() && step != 0 &&
             std::abs((v[j + 1] - v[j]) - step) < 1e-9 * std::max(1.0, std::abs(step)))
        ++j;
      if (j - i >= 2) {
        if (!out.empty()) out += ", ";
        out += num(v[i]) + ":" + num(step) + ":" + num(v[j]);
        i = j + 1;
        continue;
      }
    }
    if (!out.empty()) out += ", ";
    out += num(v[i]);
    i += 1;
  }
  return out;
}

}  // namespace hydrocast::ui
