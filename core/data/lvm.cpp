// SPDX-License-Identifier: GPL-3.0-or-later
#include "data/lvm.hpp"

#include <charconv>
#include <string>

#include "data/csv.hpp"
#include "numeric/text.hpp"

namespace hydrocast {
namespace {

/// The line's first cell (its tag) and the cell after it, split at `sep`.
std::pair<std::string_view, std::string_view> tag_value(std::string_view line, char sep) {
  const size_t a = line.find(sep);
  if (a == std::string_view::npos) return {trim_blanks(line), {}};
  std::string_view rest = line.substr(a + 1);
  const size_t b = rest.find(sep);
  return {trim_blanks(line.substr(0, a)),
          trim_blanks(b == std::string_view::npos ? rest : rest.substr(0, b))};
}

bool is_segment_tag(std::string_view t) {
  for (const char* k :
       {"Channels", "Samples", "Date", "Time", "Y_Unit_Label", "X_Dimension", "X0", "Delta_X", "Notes",
        "Test_Name", "Test_Numbers", "Test_Series", "UUT_Part_Number", "UUT_Serial_Number", "UUT_Name"})
    if (t == k) return true;
  return false;
}

}  // namespace

bool is_lvm(std::string_view text) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return text.substr(0, 19) == "LabVIEW Measurement";
}

LvmLayout lvm_layout(std::string_view text) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::vector<std::string_view> lines;
  for (size_t at = 0; at < text.size();) {
    size_t nl = text.find('\n', at);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view l = text.substr(at, nl - at);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    lines.push_back(l);
    at = nl + 1;
  }
  if (lines.empty() || !is_lvm(lines[0])) throw CsvError(1, "", "not a LabVIEW measurement file");
  LvmLayout out;
  // the separator decides how tags split: find it first (tab by default, as NI writes)
  for (std::string_view l : lines) {
    if (trim_blanks(l).rfind("***End_of_Header***", 0) == 0) break;
    for (char sep : {'\t', ','}) {
      const auto [t, v] = tag_value(l, sep);
      if (t == "Separator") {
        if (v == "Tab")
          out.delimiter = '\t';
        else if (v == "Comma")
          out.delimiter = ',';
        else
          throw CsvError(static_cast<size_t>(&l - lines.data()) + 1, "Separator",
                         "a LabVIEW file's separator must be Tab or Comma, not '" + std::string(v) + "'");
      }
    }
  }
  size_t i = 1;
  for (; i < lines.size(); ++i) {
    const auto [t, v] = tag_value(lines[i], out.delimiter);
    if (t.rfind("***End_of_Header***", 0) == 0) break;
    if (t == "Decimal_Separator") out.decimal_comma = v == ",";
    if (t == "X_Columns") {
      if (v == "Multi")
        throw CsvError(i + 1, "X_Columns",
                       "X_Columns Multi (an x column for every channel) is not read: save the file with one "
                       "x column (X_Columns One) or none");
      out.x_column = v != "No";
    }
  }
  if (i >= lines.size())
    throw CsvError(lines.size(), "", "the LabVIEW file header has no ***End_of_Header***");
  if (out.decimal_comma && out.delimiter == ',')
    throw CsvError(i + 1, "Decimal_Separator", "a decimal comma with the comma separator cannot be read");
  ++i;
  std::string_view names;  // the first segment's column names
  while (i < lines.size()) {
    const std::string_view l = lines[i];
    const auto tv = tag_value(l, out.delimiter);
    const std::string_view t = tv.first;
    if (t.empty()) {
      ++i;
      continue;
    }
    if (t.rfind("***Start_Special***", 0) == 0) {
      const size_t from = i;
      while (i < lines.size() && trim_blanks(lines[i]).rfind("***End_Special***", 0) != 0) ++i;
      if (out.header_line) out.skipped.emplace_back(from + 1, i + 1);
      ++i;
      continue;
    }
    if (!is_segment_tag(t) && t.rfind("***End_of_Header***", 0) != 0) {
      ++i;  // a data row (the import checks it)
      continue;
    }
    // a segment header: its tags, ***End_of_Header***, then the column names
    const size_t from = i;
    double dx = 0;
    while (i < lines.size() && trim_blanks(lines[i]).rfind("***End_of_Header***", 0) != 0) {
      const auto [tag, v] = tag_value(lines[i], out.delimiter);
      if (tag == "Delta_X") {
        std::string s(v);
        if (out.decimal_comma)
          for (char& c : s)
            if (c == ',') c = '.';
        std::from_chars(s.data(), s.data() + s.size(), dx);
      }
      ++i;
    }
    if (i >= lines.size())
      throw CsvError(from + 1, "", "a LabVIEW segment header has no ***End_of_Header***");
    ++i;
    while (i < lines.size() && trim_blanks(lines[i]).empty()) ++i;
    if (i >= lines.size()) throw CsvError(lines.size(), "", "a LabVIEW segment without column names");
    ++out.segments;
    if (!out.header_line) {
      out.header_line = i + 1;
      names = lines[i];
      out.delta_x = dx;
      const std::string_view n = trim_blanks(names);
      out.comment_column = n.size() >= 7 && n.substr(n.size() - 7) == "Comment";
    } else {
      if (trim_blanks(lines[i]) != trim_blanks(names))
        throw CsvError(i + 1, "",
                       "segment " + std::to_string(out.segments) +
                           " has other column names than the first: HydroCast reads segments of the same "
                           "channels");
      out.skipped.emplace_back(from + 1, i + 1);
    }
    ++i;
  }
  if (!out.header_line) throw CsvError(i, "", "the LabVIEW file has no segment");
  return out;
}

}  // namespace hydrocast
