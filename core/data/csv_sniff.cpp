// SPDX-License-Identifier: GPL-3.0-or-later
#include "data/csv_sniff.hpp"

#include "data/lvm.hpp"

#include <algorithm>
#include <array>
#include "numeric/text.hpp"

namespace hydrocast {
namespace {

constexpr size_t kSniffLines = 200;

/// The first lines of the text (a UTF-8 byte-order mark dropped), with their 1-based numbers.
std::vector<std::pair<size_t, std::string_view>> first_lines(std::string_view text, size_t max_lines) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::vector<std::pair<size_t, std::string_view>> out;
  size_t at = 0, line = 1;
  while (at < text.size() && out.size() < max_lines) {
    size_t nl = text.find('\n', at);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view l = text.substr(at, nl - at);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    out.emplace_back(line, l);
    at = nl + 1;
    ++line;
  }
  return out;
}

/// Cells of one line: quotes around a cell removed ("" inside it is one quote); no line breaks in cells.
std::vector<std::string> split(std::string_view line, char delim) {
  std::vector<std::string> cells;
  std::string cur;
  bool quoted = false, was_quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"' && trim_blanks(cur).empty()) {
      quoted = was_quoted = true;
      cur.clear();
    } else if (c == delim) {
      cells.push_back(was_quoted ? cur : std::string(trim_blanks(cur)));
      cur.clear();
      was_quoted = false;
    } else {
      cur += c;
    }
  }
  cells.push_back(was_quoted ? cur : std::string(trim_blanks(cur)));
  return cells;
}

size_t count_cells(std::string_view line, char delim) { return split(line, delim).size(); }

}  // namespace

bool looks_numeric(std::string_view s, bool comma) {
  s = trim_blanks(s);
  if (s.empty()) return false;
  size_t i = 0;
  if (s[i] == '+' || s[i] == '-') ++i;
  bool digit = false, sep = false;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (c >= '0' && c <= '9') {
      digit = true;
    } else if ((c == '.' && !comma) || (c == ',' && comma)) {
      if (sep) return false;
      sep = true;
    } else if ((c == 'e' || c == 'E') && digit && i + 1 < s.size()) {
      size_t k = i + 1;
      if (s[k] == '+' || s[k] == '-') ++k;
      if (k >= s.size()) return false;
      for (; k < s.size(); ++k)
        if (s[k] < '0' || s[k] > '9') return false;
      return true;
    } else {
      return false;
    }
  }
  return digit;
}

CsvSniff split_csv(std::string_view text, char delimiter, size_t header_line, size_t max_rows) {
  CsvSniff out;
  out.delimiter = delimiter;
  out.header_line = std::max<size_t>(header_line, 1);
  bool comma_numbers = false, point_numbers = false;
  for (const auto& [no, line] : first_lines(text, out.header_line + max_rows + 50)) {
    if (no < out.header_line) continue;
    if (no == out.header_line) {
      out.header = split(line, delimiter);
      continue;
    }
    if (trim_blanks(line).empty()) continue;
    if (out.rows.size() >= max_rows) break;
    out.rows.push_back(split(line, delimiter));
    out.row_lines.push_back(no);
    for (const std::string& c : out.rows.back()) {
      if (c.find(',') != std::string::npos && looks_numeric(c, true)) comma_numbers = true;
      if (c.find('.') != std::string::npos && looks_numeric(c, false)) point_numbers = true;
    }
  }
  out.decimal_comma = delimiter != ',' && comma_numbers && !point_numbers;
  return out;
}

CsvSniff sniff_csv(std::string_view text, size_t max_rows) {
  if (is_lvm(text)) {  // the file says how it is laid out
    try {
      const LvmLayout l = lvm_layout(text);
      CsvSniff s = split_csv(text, l.delimiter, l.header_line, max_rows);
      s.decimal_comma = l.decimal_comma;
      s.lvm = true;
      return s;
    } catch (const std::exception&) {
      // read as any text: the import names what is wrong
    }
  }
  const auto lines = first_lines(text, kSniffLines);
  // the delimiter: the one that gives the longest run of consecutive lines with the same number of
  // cells (two or more), scanning from the end (a preamble differs, the data agree)
  char best = ',';
  size_t best_run = 0, best_start = 0;
  for (const char d : std::array<char, 3>{'\t', ';', ','}) {
    size_t run = 0, start = 0, prev = 0;
    size_t best_here = 0, start_here = 0;
    for (size_t k = 0; k < lines.size(); ++k) {
      if (trim_blanks(lines[k].second).empty()) continue;
      const size_t n = count_cells(lines[k].second, d);
      if (n >= 2 && n == prev) {
        ++run;
      } else {
        run = n >= 2 ? 1 : 0;
        start = k;
      }
      prev = n;
      if (run > best_here) best_here = run, start_here = start;
    }
    if (best_here > best_run) best_run = best_here, best = d, best_start = start_here;
  }
  // the header: the first line with the data's cell count that is not numbers and is followed by a line
  // of numbers (a preamble and junk lines have other counts; a data row is numbers)
  size_t header = lines.empty() ? 1 : lines[best_start].first;
  if (!lines.empty()) {
    const size_t n = count_cells(lines[best_start].second, best);
    auto numbers = [&](std::string_view l) {
      const auto cells = split(l, best);
      return std::all_of(cells.begin(), cells.end(), [](const std::string& c) {
        return looks_numeric(c, false) || looks_numeric(c, true);
      });
    };
    for (size_t k = 0; k + 1 < lines.size(); ++k) {
      if (count_cells(lines[k].second, best) != n || numbers(lines[k].second)) continue;
      size_t j = k + 1;
      while (j < lines.size() && trim_blanks(lines[j].second).empty()) ++j;
      if (j < lines.size() && count_cells(lines[j].second, best) == n && numbers(lines[j].second)) {
        header = lines[k].first;
        break;
      }
    }
  }
  return split_csv(text, best, header, max_rows);
}

}  // namespace hydrocast
